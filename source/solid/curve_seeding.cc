#include <surfin/solid/curve_seeding.h>

#include <algorithm>
#include <cmath>

namespace surfin
{
  namespace solid
  {
    std::vector<remeshing::Point2>
    sample_curve(
      const std::function<remeshing::Point2(double)>         &curve,
      const std::function<double(const remeshing::Point2 &)> &spacing)
    {
      using remeshing::Point2;
      constexpr unsigned int fine = 4000;
      std::vector<double>    count(fine + 1, 0.0);
      for (unsigned int i = 0; i < fine; ++i)
        {
          const Point2 a = curve(double(i) / fine),
                       b = curve(double(i + 1) / fine);
          count[i + 1] = count[i] + (b - a).norm() / spacing(a + 0.5 * (b - a));
        }
      const unsigned int  n = std::max(1.0, std::round(count[fine]));
      std::vector<Point2> points;
      unsigned int        i = 0;
      for (unsigned int k = 0; k < n; ++k)
        {
          const double target = count[fine] * k / n;
          while (count[i + 1] < target)
            ++i;
          const double t =
            (target - count[i]) / std::max(count[i + 1] - count[i], 1e-300);
          points.push_back(curve((i + t) / fine));
        }
      return points;
    }


    std::vector<double>
    row_positions(const double length, const unsigned int n, const bool shifted)
    {
      // i length / n, not i (length / n): one rounding per position.
      std::vector<double> xs;
      if (shifted)
        {
          xs.push_back(0.0);
          for (unsigned int i = 0; i < n; ++i)
            xs.push_back((i + 0.5) * length / n);
          xs.push_back(length);
        }
      else
        for (unsigned int i = 0; i <= n; ++i)
          xs.push_back(i * length / n);
      return xs;
    }
  } // namespace solid
} // namespace surfin
