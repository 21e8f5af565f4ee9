#include <surfin/remeshing/periodic_sides.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>

namespace surfin
{
  namespace remeshing
  {
    std::vector<std::array<unsigned int, 2>>
    periodic_pairs(const PointCloud  &cloud,
                   const std::uint8_t left_tag,
                   const std::uint8_t right_tag,
                   const double       tolerance)
    {
      // Per body the side points, sorted by height.
      std::map<unsigned int, std::array<std::vector<unsigned int>, 2>> sides;
      for (unsigned int p = 0; p < cloud.size(); ++p)
        {
          const bool left  = cloud.boundary_tags[p] & left_tag;
          const bool right = cloud.boundary_tags[p] & right_tag;
          if (left != right)
            sides[cloud.group[p]][right ? 1 : 0].push_back(p);
        }

      std::vector<std::array<unsigned int, 2>> pairs;
      for (auto &[body, points] : sides)
        {
          for (auto &side : points)
            std::sort(side.begin(),
                      side.end(),
                      [&](const unsigned int a, const unsigned int b) {
                        return cloud.X[a][1] < cloud.X[b][1];
                      });
          const auto &left  = points[0];
          const auto &right = points[1];
          const auto  describe_unmatched =
            [&](const unsigned int p, const char *side, const char *other) {
              std::ostringstream message;
              message << "the point at y = " << cloud.X[p][1] << " on the "
                      << side << " side edge of body " << body
                      << " has no partner at the same height on the " << other
                      << " side edge";
              return PeriodicPairingError(message.str());
            };
          // Walk both sorted lists together; every point needs a partner.
          std::size_t l = 0, r = 0;
          double      period = 0.0;
          while (l < left.size() || r < right.size())
            {
              if (r == right.size() ||
                  (l < left.size() &&
                   cloud.X[left[l]][1] < cloud.X[right[r]][1] - tolerance))
                throw describe_unmatched(left[l], "left", "right");
              if (l == left.size() ||
                  cloud.X[right[r]][1] < cloud.X[left[l]][1] - tolerance)
                throw describe_unmatched(right[r], "right", "left");
              const double this_period =
                cloud.X[right[r]][0] - cloud.X[left[l]][0];
              if (l == 0)
                period = this_period;
              else if (std::abs(this_period - period) > tolerance)
                {
                  std::ostringstream message;
                  message << "the side edges of body " << body
                          << " are no periodic images: the pair at y = "
                          << cloud.X[left[l]][1] << " is " << this_period
                          << " apart, the lowest pair " << period;
                  throw PeriodicPairingError(message.str());
                }
              pairs.push_back({{left[l], right[r]}});
              ++l;
              ++r;
            }
        }
      return pairs;
    }
  } // namespace remeshing
} // namespace surfin
