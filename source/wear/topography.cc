#include <surfin/wear/topography.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <map>
#include <stdexcept>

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
  } // namespace wear
} // namespace surfin
