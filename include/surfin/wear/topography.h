#pragma once

#include <array>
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
      /// Made periodic by detrend_and_blend(): at each node the weight of
      /// the node's own (detrended) measurement in its height, 1 outside
      /// the blending strips; empty where the heights are the measurement.
      std::vector<double> measured_weight;
      /// The plane a + b x + c z that detrend_and_blend() removed, as
      /// {a, b, c} (mm, and slopes).
      std::array<double, 3> removed_plane = {{0.0, 0.0, 0.0}};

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

    /**
     * The "detrend and blend" rule, for a measurement that is tilted or not
     * periodic at the cut-out's lengths: a periodic cut-out of @p n_x x
     * @p n_z nodes.
     *  1. Detrend: the least-squares plane through all the file's heights
     *     is removed (the tilt and offset of the measurement).
     *  2. Blend: the cut-out is the measurement, except in a strip of
     *     @p blend_x nodes at its start in x, where node i takes
     *       s(t) h(i) + (1 - s(t)) h(i + n_x),  t = i / blend_x,
     *     s(t) = 3 t^2 - 2 t^3, from the node a period further on; then the
     *     same in z over @p blend_z nodes. Node 0 thus takes the height of
     *     node n_x, the first of the next period, and since s' = 0 at both
     *     ends of the strip, the periodic extension continues the
     *     measurement across the seam with its value and slope (C1 for a
     *     smooth measurement); the strip's far end joins the unchanged
     *     measurement the same way.
     * The file must hold at least n_x + blend_x by n_z + blend_z nodes;
     * blend_x and blend_z must be at least 2 and at most half the period.
     * Throws std::runtime_error otherwise.
     */
    Topography
    detrend_and_blend(const Topography  &topography,
                      const unsigned int n_x,
                      const unsigned int n_z,
                      const unsigned int blend_x,
                      const unsigned int blend_z);

    /**
     * Writes @p topography as a CSV, one node per line: x, z, height (mm)
     * and the weight of the measurement in the height (1 where the height
     * is the measurement, as after crop()); a comment line first gives the
     * plane detrend_and_blend() removed.
     */
    void
    write_topography(const Topography &topography, const std::string &file);
  } // namespace wear
} // namespace surfin
