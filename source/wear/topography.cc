#include <surfin/wear/topography.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iomanip>
#include <map>
#include <stdexcept>
#include <string>

namespace surfin
{
  namespace wear
  {
    namespace
    {
      std::string
      trim(const std::string &s)
      {
        const auto first = s.find_first_not_of(" \t\r");
        if (first == std::string::npos)
          return "";
        return s.substr(first, s.find_last_not_of(" \t\r") - first + 1);
      }

      /// The fields of a line: split at commas or semicolons where it has
      /// them (empty fields kept: a missing value), else at white space.
      std::vector<std::string>
      fields(const std::string &line)
      {
        std::vector<std::string> result;
        if (line.find_first_of(",;") != std::string::npos)
          {
            std::size_t start = 0;
            while (true)
              {
                const auto end = line.find_first_of(",;", start);
                result.push_back(trim(line.substr(start, end - start)));
                if (end == std::string::npos)
                  break;
                start = end + 1;
              }
            return result;
          }
        std::size_t start = line.find_first_not_of(" \t\r");
        while (start != std::string::npos)
          {
            const auto end = line.find_first_of(" \t\r", start);
            result.push_back(line.substr(start, end - start));
            start = line.find_first_not_of(" \t\r", end);
          }
        return result;
      }

      /// Calls @p row(line number, fields) for every line with data.
      template <typename Row>
      void
      for_each_row(const std::string &file, const Row &row)
      {
        std::ifstream in(file);
        if (!in)
          throw std::runtime_error("cannot open the topography file " + file);
        std::string  line;
        unsigned int number = 0;
        while (std::getline(in, line))
          {
            ++number;
            const std::string content = trim(line);
            if (content.empty() || content[0] == '#')
              continue;
            row(number, fields(content));
          }
      }

      double
      number(const std::string &file,
             const unsigned int line,
             const unsigned int column,
             const std::string &field)
      {
        const std::string where = file + ", line " + std::to_string(line) +
                                  ", value " + std::to_string(column + 1);
        if (field.empty())
          throw std::runtime_error(where + ": missing value");
        char        *end   = nullptr;
        const double value = std::strtod(field.c_str(), &end);
        if (end != field.c_str() + field.size())
          throw std::runtime_error(where + ": \"" + field +
                                   "\" is not a number");
        if (!std::isfinite(value))
          throw std::runtime_error(where + ": missing value (" + field + ")");
        return value;
      }

      /// The uniform spacing of the sorted distinct @p values (keys:
      /// coordinate, value: the line that first gave it); throws naming the
      /// line of the first value out of step.
      double
      uniform_spacing(const std::string                    &file,
                      const std::map<double, unsigned int> &values,
                      const std::string                    &name)
      {
        if (values.size() < 2)
          throw std::runtime_error(file + ": fewer than two distinct " + name +
                                   " values");
        const double first = values.begin()->first;
        const double spacing =
          (values.rbegin()->first - first) / (values.size() - 1);
        unsigned int k = 0;
        for (const auto &[value, line] : values)
          {
            if (std::abs(value - (first + k * spacing)) > 1e-6 * spacing)
              throw std::runtime_error(
                file + ", line " + std::to_string(line) + ": " + name + " = " +
                std::to_string(value) + " is off the uniform spacing (" +
                std::to_string(spacing) + ", from the first and the last " +
                name + ")");
            ++k;
          }
        return spacing;
      }
    } // namespace


    Topography
    read_height_grid(const std::string &file,
                     const double       dx,
                     const double       dz,
                     const double       unit)
    {
      Topography   t;
      unsigned int first_line = 0;
      for_each_row(
        file,
        [&](const unsigned int line, const std::vector<std::string> &row) {
          if (t.n_z == 0)
            {
              t.n_x      = row.size();
              first_line = line;
            }
          else if (row.size() != t.n_x)
            throw std::runtime_error(
              file + ", line " + std::to_string(line) + ": " +
              std::to_string(row.size()) + " values, where line " +
              std::to_string(first_line) + " has " + std::to_string(t.n_x));
          for (unsigned int c = 0; c < row.size(); ++c)
            t.heights.push_back(unit * number(file, line, c, row[c]));
          ++t.n_z;
        });
      if (t.n_z == 0)
        throw std::runtime_error(file + ": no heights in the file");
      t.dx = unit * dx;
      t.dz = unit * dz;
      return t;
    }


    Topography
    read_point_list(const std::string &file, const double unit)
    {
      struct Point
      {
        double       x, y, h;
        unsigned int line;
      };
      std::vector<Point>             points;
      std::map<double, unsigned int> xs, ys;
      for_each_row(file,
                   [&](const unsigned int              line,
                       const std::vector<std::string> &row) {
                     if (row.size() != 3)
                       throw std::runtime_error(
                         file + ", line " + std::to_string(line) + ": " +
                         std::to_string(row.size()) +
                         " values, where a point has three (x y height)");
                     Point p{number(file, line, 0, row[0]),
                             number(file, line, 1, row[1]),
                             number(file, line, 2, row[2]),
                             line};
                     xs.emplace(p.x, line);
                     ys.emplace(p.y, line);
                     points.push_back(p);
                   });
      Topography   t;
      const double spacing_x = uniform_spacing(file, xs, "x");
      const double spacing_y =
        ys.size() == 1 ? 1.0 : uniform_spacing(file, ys, "y");
      t.n_x = xs.size();
      t.n_z = ys.size();
      t.dx  = unit * spacing_x;
      t.dz  = unit * spacing_y;
      t.heights.assign(t.n_x * t.n_z, std::nan(""));
      std::vector<unsigned int> given(t.heights.size(), 0);
      const double              x0 = xs.begin()->first, y0 = ys.begin()->first;
      for (const auto &p : points)
        {
          const auto i =
            static_cast<unsigned int>(std::lround((p.x - x0) / spacing_x));
          const auto k =
            static_cast<unsigned int>(std::lround((p.y - y0) / spacing_y));
          if (given[k * t.n_x + i] != 0)
            throw std::runtime_error(file + ", line " + std::to_string(p.line) +
                                     ": the point repeats line " +
                                     std::to_string(given[k * t.n_x + i]));
          given[k * t.n_x + i]     = p.line;
          t.heights[k * t.n_x + i] = unit * p.h;
        }
      for (unsigned int k = 0; k < t.n_z; ++k)
        for (unsigned int i = 0; i < t.n_x; ++i)
          if (given[k * t.n_x + i] == 0)
            throw std::runtime_error(
              file + ": no point at x = " + std::to_string(x0 + i * spacing_x) +
              ", y = " + std::to_string(y0 + k * spacing_y) +
              " (a missing value of the grid)");
      return t;
    }


    Topography
    crop(const Topography  &topography,
         const unsigned int n_x,
         const unsigned int n_z)
    {
      if (n_x > topography.n_x || n_z > topography.n_z)
        throw std::runtime_error(
          "the topography holds fewer nodes than the period asks");
      Topography t;
      t.n_x = n_x;
      t.n_z = n_z;
      t.dx  = topography.dx;
      t.dz  = topography.dz;
      for (unsigned int k = 0; k < n_z; ++k)
        for (unsigned int i = 0; i < n_x; ++i)
          t.heights.push_back(topography.height(i, k));
      return t;
    }


    void
    write_topography(const Topography &topography, const std::string &file)
    {
      std::ofstream out(file);
      out << std::setprecision(12)
          << "# removed plane h = " << topography.removed_plane[0] << " + "
          << topography.removed_plane[1] << " x + "
          << topography.removed_plane[2]
          << " z (mm); measured_weight: the weight of the node's own "
             "measurement in its height\nx,z,height,measured_weight\n";
      for (unsigned int k = 0; k < topography.n_z; ++k)
        for (unsigned int i = 0; i < topography.n_x; ++i)
          out << i * topography.dx << ',' << k * topography.dz << ','
              << topography.height(i, k) << ','
              << (topography.measured_weight.empty()
                    ? 1.0
                    : topography.measured_weight[k * topography.n_x + i])
              << '\n';
    }


    Topography
    detrend_and_blend(const Topography  &topography,
                      const unsigned int n_x,
                      const unsigned int n_z,
                      const unsigned int blend_x,
                      const unsigned int blend_z)
    {
      const std::array<unsigned int, 2> period = {{n_x, n_z}},
                                        blend  = {{blend_x, blend_z}},
                                        held   = {
                                            {topography.n_x, topography.n_z}};
      const char *const name[2] = {"x", "z"};
      for (unsigned int d = 0; d < 2; ++d)
        {
          if (blend[d] < 2 || 2 * blend[d] > period[d])
            throw std::runtime_error(
              std::string("the blending strip in ") + name[d] + " spans " +
              std::to_string(blend[d]) +
              " grid spacings; it must span at least 2 and at most half the "
              "period (" +
              std::to_string(period[d]) + " spacings)");
          if (held[d] < period[d] + blend[d])
            throw std::runtime_error(
              std::string("detrend and blend takes the strip's other side "
                          "from beyond the period: in ") +
              name[d] + " it needs " + std::to_string(period[d] + blend[d]) +
              " nodes (the period and the strip), the topography holds " +
              std::to_string(held[d]));
        }

      // 1. The least-squares plane a + b x + c z: the normal equations in
      // coordinates about the centroid of the nodes (so that they decouple
      // into the mean and a 2 x 2 system for the slopes).
      const double x_mean = 0.5 * (topography.n_x - 1) * topography.dx,
                   z_mean = 0.5 * (topography.n_z - 1) * topography.dz;
      double h_mean = 0.0, s_xx = 0.0, s_xz = 0.0, s_zz = 0.0, s_xh = 0.0,
             s_zh = 0.0;
      for (unsigned int k = 0; k < topography.n_z; ++k)
        for (unsigned int i = 0; i < topography.n_x; ++i)
          h_mean += topography.height(i, k);
      h_mean /= topography.heights.size();
      for (unsigned int k = 0; k < topography.n_z; ++k)
        for (unsigned int i = 0; i < topography.n_x; ++i)
          {
            const double x = i * topography.dx - x_mean,
                         z = k * topography.dz - z_mean,
                         h = topography.height(i, k) - h_mean;
            s_xx += x * x;
            s_xz += x * z;
            s_zz += z * z;
            s_xh += x * h;
            s_zh += z * h;
          }
      // A single row (or column) of nodes has no slope across it.
      const double determinant = s_xx * s_zz - s_xz * s_xz;
      double       b = 0.0, c = 0.0;
      if (determinant > 0.0)
        {
          b = (s_zz * s_xh - s_xz * s_zh) / determinant;
          c = (s_xx * s_zh - s_xz * s_xh) / determinant;
        }
      else if (s_xx > 0.0)
        b = s_xh / s_xx;
      const double a         = h_mean - b * x_mean - c * z_mean;
      Topography   detrended = topography;
      for (unsigned int k = 0; k < topography.n_z; ++k)
        for (unsigned int i = 0; i < topography.n_x; ++i)
          detrended.heights[k * topography.n_x + i] -=
            a + b * i * topography.dx + c * k * topography.dz;

      // 2. The blend in x over the rows the blend in z needs, then in z.
      auto own_weight = [](const unsigned int i, const unsigned int strip) {
        if (i >= strip)
          return 1.0;
        const double t = static_cast<double>(i) / strip;
        return t * t * (3.0 - 2.0 * t);
      };
      Topography along_x;
      along_x.n_x = n_x;
      along_x.n_z = n_z + blend_z;
      along_x.dx  = topography.dx;
      along_x.dz  = topography.dz;
      for (unsigned int k = 0; k < along_x.n_z; ++k)
        for (unsigned int i = 0; i < n_x; ++i)
          {
            const double w = own_weight(i, blend_x);
            along_x.heights.push_back(w * detrended.height(i, k) +
                                      (1.0 - w) * detrended.height(i + n_x, k));
          }
      Topography t;
      t.n_x           = n_x;
      t.n_z           = n_z;
      t.dx            = topography.dx;
      t.dz            = topography.dz;
      t.removed_plane = {{a, b, c}};
      for (unsigned int k = 0; k < n_z; ++k)
        for (unsigned int i = 0; i < n_x; ++i)
          {
            const double w = own_weight(k, blend_z);
            t.heights.push_back(w * along_x.height(i, k) +
                                (1.0 - w) * along_x.height(i, k + n_z));
            t.measured_weight.push_back(w * own_weight(i, blend_x));
          }
      return t;
    }
  } // namespace wear
} // namespace surfin
