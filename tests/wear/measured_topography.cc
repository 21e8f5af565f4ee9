// A measured tool surface (issue 15): the 0 deg honeycomb written as a
// confocal microscope would export it, in um, over two periods in x and one in
// z with the repeated end nodes (a height grid, and the same points as an XYZ
// list in shuffled order), read with the crop rule, gives the tool surface of
// the honeycomb sampled on the same nodes to the file's precision; bad files
// and periods are refused with the file, the line and what is wrong.
#include <surfin/base/input_error.h>
#include <surfin/wear/tool_surface.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <random>

using namespace surfin;
using namespace surfin::wear;

namespace
{
  /// The tool parameters of @p settings (inside subsection tool), parsed
  /// for 3d; an InputError is printed to @p out as "parameter: problem".
  std::unique_ptr<ToolSurfaceParameters>
  parse(const std::string &settings, std::ostream &out)
  {
    dealii::ParameterHandler prm;
    prm.enter_subsection("tool");
    ToolSurfaceParameters::declare_parameters(prm);
    prm.leave_subsection();
    prm.parse_input_from_string("subsection tool\n" + settings + "end\n");
    auto parameters = std::make_unique<ToolSurfaceParameters>();
    try
      {
        in_subsection(prm, "tool", [&]() {
          parameters->parse_parameters(prm, 3);
        });
      }
    catch (const InputError &error)
      {
        out << "refused: " << error.what() << '\n';
        return nullptr;
      }
    return parameters;
  }

  std::string
  measured(const std::string &file,
           const std::string &format,
           const double       period_x,
           const double       period_z,
           const double       dx,
           const double       dz)
  {
    std::ostringstream s;
    s << std::setprecision(17) << "  set shape = measured\n"
      << "  subsection measured surface\n    set file = " << file
      << "\n    set format = " << format << "\n    set spacing x = " << dx
      << "\n    set spacing z = " << dz << "\n    set period x = " << period_x
      << "\n    set period z = " << period_z << "\n  end\n";
    return s.str();
  }
} // namespace


int
main()
{
  std::ofstream out("output");

  ToolSurfaceParameters honeycomb;
  honeycomb.shape         = "honeycomb";
  honeycomb.sliding_angle = 0.0;
  const ToolSurface<3> reference(honeycomb, 0.01, 0.005);
  // The nodes the tool samples the honeycomb on (in um): 28 x 49 over one
  // period (0.14 / 0.005 and 0.2425 / 0.005, rounded up).
  const unsigned int n_x = 28, n_z = 49;
  const double       dx = 1e3 * honeycomb.period_x() / n_x,
               dz       = 1e3 * honeycomb.period_z() / n_z;

  {
    std::ofstream grid("grid.csv"), points("points.xyz");
    grid << "# honeycomb, heights in um\n" << std::setprecision(17);
    std::vector<std::string> lines;
    for (unsigned int k = 0; k <= n_z; ++k)
      {
        for (unsigned int i = 0; i <= 2 * n_x; ++i)
          {
            const double h =
              1e3 * honeycomb_height(honeycomb, 1e-3 * i * dx, 1e-3 * k * dz);
            grid << (i > 0 ? ", " : "") << h;
            std::ostringstream point;
            point << std::setprecision(17) << i * dx << ' ' << k * dz << ' '
                  << h;
            lines.push_back(point.str());
          }
        grid << '\n';
      }
    std::shuffle(lines.begin(), lines.end(), std::mt19937(3));
    for (const auto &line : lines)
      points << line << '\n';
  }

  std::mt19937                           random(5);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (const std::string format : {"height grid", "point list"})
    {
      const auto parameters =
        parse(measured(format == "height grid" ? "grid.csv" : "points.xyz",
                       format,
                       n_x * dx,
                       n_z * dz,
                       dx,
                       dz),
              out);
      const ToolSurface<3> tool(*parameters, 0.01, 0.005);
      double               difference = 0.0;
      for (unsigned int k = 0; k < 1000; ++k)
        {
          const dealii::Point<2> xi(0.3 * unit(random), 0.3 * unit(random));
          difference =
            std::max(difference,
                     std::abs(tool.height(xi) - reference.height(xi)));
        }
      out << format << ": cut-out " << parameters->period_x() << " x "
          << parameters->period_z()
          << " mm, the honeycomb's tool surface within 1e-9 mm: "
          << (difference < 1e-9 ? "yes" : "no") << '\n';
      std::cout << format << ": largest difference " << difference << " mm"
                << std::endl;
    }

  // Bad files and periods.
  auto bad_file = [&](const std::string &name,
                      const std::string &content,
                      const std::string &format) {
    std::ofstream(name) << content;
    parse(measured(name, format, 4, 4, 1, 1), out);
  };
  const std::string row = "0, 1, 2, 3\n";
  bad_file("missing.csv", row + "0, , 2, 3\n" + row + row, "height grid");
  bad_file("nan.csv", row + row + "0, 1, NaN, 3\n" + row, "height grid");
  bad_file("text.csv", row + "0, 1, 2, 3\n0, 1, two, 3\n" + row, "height grid");
  bad_file("ragged.csv", row + row + "0, 1, 2\n" + row, "height grid");
  std::string uneven, missing;
  for (unsigned int k = 0; k < 4; ++k)
    for (unsigned int i = 0; i < 4; ++i)
      {
        uneven +=
          std::to_string(i == 3 ? 3.5 : i) + " " + std::to_string(k) + " 0\n";
        if (i != 2 || k != 1)
          missing += std::to_string(i) + " " + std::to_string(k) + " 0\n";
      }
  bad_file("uneven.xyz", uneven, "point list");
  bad_file("missing.xyz", missing, "point list");
  bad_file("repeated.xyz", missing + "0 0 1\n", "point list");
  // Periods the file does not hold whole.
  parse(measured("grid.csv", "height grid", 20 * dx, n_z * dz, dx, dz), out);
  parse(measured("grid.csv", "height grid", 28.5 * dx, n_z * dz, dx, dz), out);
}
