#pragma once

#include <string>
#include <vector>

namespace surfin
{
  namespace wear
  {
    /**
     * A measured tool surface on a uniform grid: heights h(i dx, k dz),
     * node (i, k) at heights[k * n_x + i], lengths in mm.
     */
    struct Topography
    {
      unsigned int        n_x = 0, n_z = 0;
      double              dx = 0.0, dz = 0.0;
      std::vector<double> heights;

      double
      height(const unsigned int i, const unsigned int k) const
      {
        return heights[k * n_x + i];
      }
    };

    /**
     * Reads a height grid as confocal microscopes export it: one line per
     * row of constant z, its values the heights at x = 0, dx, 2 dx, ...;
     * values separated by commas, semicolons, tabs or spaces; lines that
     * start with '#' and empty lines are skipped. @p dx and @p dz are the
     * spacings and @p unit (mm per unit of the file) scales spacings and
     * heights. Throws std::runtime_error naming the file and the line (and
     * the value) for a missing value (an empty field or NaN), text where a
     * number belongs and rows of different lengths.
     */
    Topography
    read_height_grid(const std::string &file,
                     const double       dx,
                     const double       dz,
                     const double       unit);

    /**
     * Reads an XYZ point list: one point per line, "x y h" (y the lateral
     * coordinate, h the height, as microscopes write X Y Z), separated as
     * read_height_grid() does; the spacings come from the points. Throws
     * std::runtime_error naming the file and the line for text where a
     * number belongs, a line without three values, x or y values that are
     * not uniformly spaced, a point given twice and a missing grid point.
     */
    Topography
    read_point_list(const std::string &file, const double unit);

    /**
     * The first @p n_x x @p n_z nodes of @p topography: a periodic cut-out
     * of whole periods of the measured structure (the "crop" rule: the last
     * node of a period is the first of the next one, so it is left out).
     */
    Topography
    crop(const Topography  &topography,
         const unsigned int n_x,
         const unsigned int n_z);
  } // namespace wear
} // namespace surfin
