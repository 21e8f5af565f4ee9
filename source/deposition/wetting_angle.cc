#include <surfin/deposition/wetting_angle.h>

#include <cmath>

namespace surfin
{
  namespace deposition
  {
    double
    wetting_angle(const std::vector<dealii::Point<2>> &surface,
                  const double                         flank_length)
    {
      if (surface.empty())
        return -1.0;
      const dealii::Point<2> &a = surface[0];
      unsigned int            n = 1;
      while (n < surface.size() && surface[n].distance(a) < flank_length)
        ++n;
      if (n == surface.size())
        return -1.0;
      ++n;

      // The principal axis of the points' scatter.
      dealii::Point<2> centre;
      for (unsigned int k = 0; k < n; ++k)
        centre += surface[k] / n;
      double sxx = 0, sxy = 0, syy = 0;
      for (unsigned int k = 0; k < n; ++k)
        {
          const dealii::Tensor<1, 2> d = surface[k] - centre;
          sxx += d[0] * d[0];
          sxy += d[0] * d[1];
          syy += d[1] * d[1];
        }
      const double         axis_angle = 0.5 * std::atan2(2 * sxy, sxx - syy);
      dealii::Tensor<1, 2> direction;
      direction[0] = std::cos(axis_angle);
      direction[1] = std::sin(axis_angle);
      if (direction * (surface[n - 1] - a) < 0)
        direction *= -1.0;
      return std::atan2(direction[1], -direction[0]) * 180.0 / M_PI;
    }
  } // namespace deposition
} // namespace surfin
