// Helpers for tests that run the PFEM solid through the library.
#pragma once

#include "../file_tools.h"

#include <deal.II/base/parameter_handler.h>

#include <surfin/base/application.h>
#include <surfin/solid/pfem_solid.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <functional>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

namespace test_tools
{
  /// The scene file @p name of parameter_files/asperity_shearing, or the
  /// file @p name itself if it ends in ".prm".
  inline std::string
  scene_file(const std::string &name)
  {
    if (name.size() > 4 && name.compare(name.size() - 4, 4, ".prm") == 0)
      return name;
    return std::string(SOURCE_DIR) +
           "/../../parameter_files/asperity_shearing/" + name + ".prm";
  }

  /// Run a scene with overrides, progress output swallowed (into @p log if
  /// given); the final point cloud into @p final_cloud if given.
  inline surfin::solid::RunSummary
  run_scene(const std::string              &scene,
            const std::vector<std::string> &overrides,
            surfin::remeshing::PointCloud  *final_cloud = nullptr,
            std::string                    *log         = nullptr)
  {
    dealii::ParameterHandler prm;
    surfin::solid::PFEMSolid::declare_parameters(prm);
    surfin::CommandLine command_line;
    command_line.parameter_file = scene_file(scene);
    command_line.overrides      = overrides;
    command_line.overrides.push_back("output/print timing=false");
    surfin::read_parameters(prm, command_line);

    std::ostringstream swallowed;
    auto *const        old_buffer = std::cout.rdbuf(swallowed.rdbuf());
    try
      {
        surfin::solid::PFEMSolid solid(prm);
        const auto               summary = solid.run();
        std::cout.rdbuf(old_buffer);
        if (log)
          *log = swallowed.str();
        if (final_cloud)
          *final_cloud = solid.point_cloud();
        return summary;
      }
    catch (...)
      {
        std::cout.rdbuf(old_buffer);
        throw;
      }
  }

  /// One row of a contact-nodes-NNNNN.csv file.
  struct ContactNode
  {
    double x, y, force_x, force_y, pressure, shear;
    int    body;
  };

  /// The rows of the contact-nodes file @p file.
  inline std::vector<ContactNode>
  read_contact_nodes(const std::string &file)
  {
    std::ifstream            in(file);
    std::string              line;
    std::vector<ContactNode> nodes;
    std::getline(in, line);
    while (std::getline(in, line))
      {
        std::replace(line.begin(), line.end(), ',', ' ');
        std::istringstream row(line);
        ContactNode        node;
        row >> node.x >> node.y >> node.force_x >> node.force_y >>
          node.pressure >> node.shear >> node.body;
        nodes.push_back(node);
      }
    return nodes;
  }

  /**
   * Run @p scene with @p overrides for each element, as FEM and as PFEM,
   * and print whether @p quantity of each run matches @p expected to 1e-9
   * relative (a closed-form reference).
   */
  inline void
  check_every_element(
    const std::string                                              &scene,
    const std::vector<std::string>                                 &overrides,
    const std::string                                              &name,
    const std::function<double(const surfin::solid::RunSummary &)> &quantity,
    const double                                                    expected)
  {
    for (const std::string element : {"TRI3", "TRI6", "P1P1"})
      for (const std::string method : {"FEM", "PFEM"})
        {
          std::vector<std::string> settings = {
            "output/directory=" + element + "-" + method,
            "output/vtu every=0",
            "discretisation/element=" + element,
            "discretisation/method=" + method};
          settings.insert(settings.end(), overrides.begin(), overrides.end());
          const auto   summary = run_scene(scene, settings);
          const double error =
            std::abs(quantity(summary) - expected) / std::abs(expected);
          std::cout << element << " " << method << ": steps " << summary.n_steps
                    << ", |" << name << " - closed form| / |" << name
                    << "| < 1e-9: " << (error < 1e-9 ? "yes" : "no")
                    << std::endl;
        }
  }

  /**
   * Tip displacement of a Cook's membrane scene run as FEM with @p element
   * on an n x n grid; prints it (3 digits) and whether it lies within 3 %
   * of the reference interval [reference_low, reference_high].
   */
  inline double
  cooks_membrane_tip(const std::string &scene,
                     const std::string &element,
                     const unsigned int n,
                     const double       reference_low,
                     const double       reference_high)
  {
    const auto summary =
      run_scene(scene,
                {"output/directory=" + element + "-" + std::to_string(n),
                 "output/vtu every=0",
                 "discretisation/element=" + element,
                 "discretisation/method=FEM",
                 "Cook's membrane/elements per side=" + std::to_string(n)});
    const double u = summary.final_monitor_uy;
    std::cout << element << " FEM, " << n << " elements per side: "
              << (summary.completed ? "completed" : "stopped")
              << ", tip u_y = " << std::round(u * 100) / 100
              << ", within 3 % of the reference: "
              << (u >= 0.97 * reference_low && u <= 1.03 * reference_high
                    ? "yes"
                    : "no")
              << std::endl;
    return u;
  }

  /**
   * A Cook's membrane reference check: TRI6 and P1P1 (on n x n grids) within
   * 3 % of the reference interval, TRI3 on a 16 x 16 grid below 90 % of it.
   */
  inline int
  check_cooks_membrane_reference(const std::string &scene,
                                 const unsigned int n_tri6,
                                 const unsigned int n_p1p1,
                                 const double       reference_low,
                                 const double       reference_high)
  {
    try
      {
        cooks_membrane_tip(
          scene, "TRI6", n_tri6, reference_low, reference_high);
        cooks_membrane_tip(
          scene, "P1P1", n_p1p1, reference_low, reference_high);
        const double u_tri3 =
          cooks_membrane_tip(scene, "TRI3", 16, reference_low, reference_high);
        std::cout << "TRI3 clearly stiffer (below 90 % of the reference): "
                  << (u_tri3 < 0.9 * reference_low ? "yes" : "no") << std::endl;
      }
    catch (const std::exception &exception)
      {
        std::cerr << exception.what() << std::endl;
        return 1;
      }
    return 0;
  }

  /// Column @p name (from the header line) of the CSV file @p file.
  inline std::vector<double>
  csv_column(const std::string &file, const std::string &name)
  {
    std::ifstream in(file);
    std::string   line;
    std::getline(in, line);
    std::vector<std::string> header;
    {
      std::stringstream s(line);
      for (std::string cell; std::getline(s, cell, ',');)
        header.push_back(cell);
    }
    const auto column =
      std::find(header.begin(), header.end(), name) - header.begin();
    std::vector<double> values;
    while (std::getline(in, line))
      {
        std::stringstream s(line);
        std::string       cell;
        for (long c = 0; c <= column; ++c)
          std::getline(s, cell, ',');
        values.push_back(std::stod(cell));
      }
    return values;
  }

  /// Column @p name of history.csv in @p folder.
  inline std::vector<double>
  history_column(const std::string &folder, const std::string &name)
  {
    return csv_column(folder + "/history.csv", name);
  }

  /**
   * asperity_shearing's main() on @p arguments (without the program name).
   * With @p captured its standard output goes there; with @p solve false it
   * stops after the parameters are read and checked.
   */
  inline int
  run_application(std::vector<std::string> arguments,
                  std::string             *captured = nullptr,
                  const bool               solve    = true)
  {
    arguments.insert(arguments.begin(), "asperity_shearing");
    std::vector<char *> argv;
    for (auto &a : arguments)
      argv.push_back(a.data());
    std::ostringstream out;
    auto *const        old_buffer =
      captured ? std::cout.rdbuf(out.rdbuf()) : std::cout.rdbuf();
    const int code = surfin::run_application(
      argv.size(),
      argv.data(),
      "asperity_shearing",
      [](dealii::ParameterHandler &prm) {
        surfin::solid::PFEMSolid::declare_parameters(prm);
      },
      [&](dealii::ParameterHandler &prm) {
        surfin::solid::PFEMSolid solid(prm);
        if (solve)
          solid.run();
        else
          std::cout << "(the run would start here)" << std::endl;
      });
    std::cout.rdbuf(old_buffer);
    if (captured)
      *captured = out.str();
    return code;
  }

} // namespace test_tools
