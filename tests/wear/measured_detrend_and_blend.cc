// The detrend-and-blend rule for a measured surface (issue 15) on a made
// measurement: a plane (a tilt of 1.1 deg in x and 0.6 deg in z, an offset)
// plus a smooth structure whose wavelengths (230 um, 170 um) do not fit the
// cut-out (200 x 100 um). Checked:
//  - a plane alone is removed to round-off, and its coefficients found;
//  - a tilted structure periodic at the cut-out's lengths, measured over
//    whole periods, comes back as it is (up to a constant);
//  - outside the blending strips the cut-out is the detrended measurement
//    exactly, with weight 1;
//  - at the periodic seam the cut-out continues the measurement: the first
//    node of each row takes the height of the first node of the next period,
//    so the step across the seam is the measurement's own step there, and
//    its kink (second difference) is far below that of the crop rule;
//  - the blending strip, the periods and the file's extent are checked as
//    parameters, with the file and the parameter named.
#include <surfin/base/input_error.h>
#include <surfin/wear/tool_surface.h>

#include <cmath>
#include <fstream>
#include <iomanip>
#include <iostream>

using namespace surfin;
using namespace surfin::wear;

namespace
{
  const double       spacing = 0.005; // mm
  const unsigned int file_x = 53, file_z = 27, n_x = 40, n_z = 20, blend_x = 6,
                     blend_z = 6;
  const double plane_a = 0.003, plane_b = 0.02, plane_c = -0.01;

  double
  structure(const double x, const double z)
  {
    return 0.01 * std::cos(2.0 * M_PI * x / 0.23) +
           0.002 * std::sin(2.0 * M_PI * z / 0.17);
  }

  Topography
  measurement(const bool with_structure)
  {
    Topography t;
    t.n_x = file_x;
    t.n_z = file_z;
    t.dx = t.dz = spacing;
    for (unsigned int k = 0; k < file_z; ++k)
      for (unsigned int i = 0; i < file_x; ++i)
        {
          const double x = i * spacing, z = k * spacing;
          t.heights.push_back(plane_a + plane_b * x + plane_c * z +
                              (with_structure ? structure(x, z) : 0.0));
        }
    return t;
  }

  /// The tool parameters of a measured surface in @p file, parsed for 3d;
  /// an InputError is printed to @p out as "refused: parameter: problem".
  void
  parse(const std::string &file,
        const double       period_x,
        const double       period_z,
        const double       blend_width,
        std::ostream      &out)
  {
    dealii::ParameterHandler prm;
    prm.enter_subsection("tool");
    ToolSurfaceParameters::declare_parameters(prm);
    prm.leave_subsection();
    std::ostringstream s;
    s << "subsection tool\n  set shape = measured\n"
      << "  subsection measured surface\n    set file = " << file
      << "\n    set spacing x = 5\n    set spacing z = 5"
      << "\n    set period x = " << period_x
      << "\n    set period z = " << period_z
      << "\n    set periodic rule = detrend and blend"
      << "\n    set blend width = " << blend_width << "\n  end\nend\n";
    prm.parse_input_from_string(s.str());
    ToolSurfaceParameters parameters;
    try
      {
        in_subsection(prm, "tool", [&]() {
          parameters.parse_parameters(prm, 3);
        });
        out << "accepted: cut-out " << parameters.period_x() << " x "
            << parameters.period_z() << " mm\n";
      }
    catch (const InputError &error)
      {
        out << "refused: " << error.what() << '\n';
      }
  }
} // namespace


int
main()
{
  std::ofstream out("output");
  out << std::setprecision(4);

  // A plane alone.
  {
    const Topography t =
      detrend_and_blend(measurement(false), n_x, n_z, blend_x, blend_z);
    double largest = 0.0;
    for (const double h : t.heights)
      largest = std::max(largest, std::abs(h));
    const bool found = std::abs(t.removed_plane[0] - plane_a) < 1e-15 &&
                       std::abs(t.removed_plane[1] - plane_b) < 1e-13 &&
                       std::abs(t.removed_plane[2] - plane_c) < 1e-13;
    out << "a plane is removed to round-off (1e-15 mm): "
        << (largest < 1e-15 ? "yes" : "no")
        << ", its coefficients found: " << (found ? "yes" : "no") << '\n';
  }

  // A tilted structure that is periodic at the cut-out's lengths (the 0 deg
  // sinusoid, lambda_0 = 200 um, 10 um), measured over two whole periods
  // with both end nodes: the plane is orthogonal to the structure over that
  // window (it is symmetric about the centre), so the slopes come back
  // exactly, the blend joins equal heights, and the cut-out is the
  // sinusoid up to a constant.
  {
    Topography periodic;
    periodic.n_x = 2 * n_x + 1;
    periodic.n_z = 2 * n_z + 1;
    periodic.dx = periodic.dz = spacing;
    for (unsigned int k = 0; k < periodic.n_z; ++k)
      for (unsigned int i = 0; i < periodic.n_x; ++i)
        periodic.heights.push_back(plane_a + plane_b * i * spacing +
                                   plane_c * k * spacing +
                                   0.01 * std::cos(2.0 * M_PI * i / n_x));
    const Topography t =
      detrend_and_blend(periodic, n_x, n_z, blend_x, blend_z);
    const double offset  = t.height(0, 0) - 0.01;
    double       largest = 0.0;
    for (unsigned int k = 0; k < n_z; ++k)
      for (unsigned int i = 0; i < n_x; ++i)
        largest = std::max(largest,
                           std::abs(t.height(i, k) - offset -
                                    0.01 * std::cos(2.0 * M_PI * i / n_x)));
    out << "a tilted periodic sinusoid over whole periods: slopes found "
           "(1e-13): "
        << (std::abs(t.removed_plane[1] - plane_b) < 1e-13 &&
                std::abs(t.removed_plane[2] - plane_c) < 1e-13
              ? "yes"
              : "no")
        << ", the cut-out is the sinusoid up to a constant (1e-15 mm): "
        << (largest < 1e-15 ? "yes" : "no") << '\n';
  }

  // The plane and a structure that is not periodic at the cut-out's
  // lengths.
  const Topography measured = measurement(true);
  const Topography t = detrend_and_blend(measured, n_x, n_z, blend_x, blend_z);
  // The detrended measurement at file node (i, k).
  auto detrended = [&](const unsigned int i, const unsigned int k) {
    return measured.height(i, k) - t.removed_plane[0] -
           t.removed_plane[1] * i * spacing - t.removed_plane[2] * k * spacing;
  };
  out << "cut-out " << t.n_x << " x " << t.n_z << " nodes, removed slopes "
      << t.removed_plane[1] << " in x, " << t.removed_plane[2] << " in z\n";

  double outside = 0.0, weight_outside = 0.0, seam_x = 0.0, seam_z = 0.0;
  double lowest_weight = 1.0, highest_weight = 0.0;
  for (unsigned int k = 0; k < n_z; ++k)
    for (unsigned int i = 0; i < n_x; ++i)
      {
        const double w = t.measured_weight[k * n_x + i];
        lowest_weight  = std::min(lowest_weight, w);
        highest_weight = std::max(highest_weight, w);
        if (i >= blend_x && k >= blend_z)
          {
            outside =
              std::max(outside, std::abs(t.height(i, k) - detrended(i, k)));
            weight_outside = std::max(weight_outside, std::abs(w - 1.0));
          }
        // The seam in x (rows outside the strip in z) and in z.
        if (i == 0 && k >= blend_z)
          seam_x =
            std::max(seam_x, std::abs(t.height(0, k) - detrended(n_x, k)));
        if (k == 0 && i >= blend_x)
          seam_z =
            std::max(seam_z, std::abs(t.height(i, 0) - detrended(i, n_z)));
      }
  out << "outside the strips the cut-out is the detrended measurement "
         "(1e-15 mm): "
      << (outside < 1e-15 ? "yes" : "no")
      << ", weight 1: " << (weight_outside == 0.0 ? "yes" : "no") << '\n';
  out << "weights in [" << lowest_weight << ", " << highest_weight << "]\n";
  out << "the first node of a row / column is the next period's first "
         "(1e-15 mm): "
      << (seam_x < 1e-15 && seam_z < 1e-15 ? "yes" : "no") << '\n';

  // The kink across the x seam of the periodic extension, against the crop
  // rule's (the detrended measurement cut at n_x), and the measurement's
  // own largest second difference, on the rows outside the z strip.
  double kink_blend = 0.0, kink_crop = 0.0, kink_measured = 0.0;
  for (unsigned int k = blend_z; k < n_z; ++k)
    {
      kink_blend = std::max(kink_blend,
                            std::abs(t.height(1, k) - 2.0 * t.height(0, k) +
                                     t.height(n_x - 1, k)));
      kink_crop  = std::max(kink_crop,
                           std::abs(detrended(1, k) - 2.0 * detrended(0, k) +
                                    detrended(n_x - 1, k)));
      for (unsigned int i = 1; i + 1 < file_x; ++i)
        kink_measured =
          std::max(kink_measured,
                   std::abs(detrended(i + 1, k) - 2.0 * detrended(i, k) +
                            detrended(i - 1, k)));
    }
  out << "second difference across the x seam (mm): blend " << kink_blend
      << ", crop " << kink_crop << ", largest of the measurement "
      << kink_measured << '\n';
  out << "the blended seam kinks less than 3 times the measurement's largest "
         "second difference: "
      << (kink_blend < 3.0 * kink_measured ? "yes" : "no")
      << ", the cropped one: "
      << (kink_crop < 3.0 * kink_measured ? "yes" : "no") << '\n';

  // The file as a confocal microscope's height grid (um), and the checks of
  // the parameters.
  {
    std::ofstream grid("grid.csv");
    grid << std::setprecision(17);
    for (unsigned int k = 0; k < file_z; ++k)
      for (unsigned int i = 0; i < file_x; ++i)
        grid << 1e3 * measured.height(i, k) << (i + 1 < file_x ? ", " : "\n");
  }
  parse("grid.csv", 200, 100, 30, out);
  parse("grid.csv", 200, 100, 5, out);  // one spacing
  parse("grid.csv", 200, 100, 55, out); // more than half of period z
  parse(
    "grid.csv", 240, 100, 30, out); // 48 + 6 nodes needed, the file holds 53
  parse("grid.csv",
        200,
        110,
        30,
        out); // 22 + 6 nodes needed in z, the file holds 27

  write_topography(t, "measured_surface.csv");
  std::ifstream written("measured_surface.csv");
  std::string   line;
  unsigned int  lines = 0;
  while (std::getline(written, line))
    ++lines;
  out << "measured_surface.csv: " << lines
      << " lines (a comment, the header and a line a node)\n";
}
