// Helpers of the deposition tests: run the solver on a parameter text with
// its progress lines captured, and read a history.csv back by column.
#pragma once

#include <deal.II/base/parameter_handler.h>

#include <surfin/base/application.h>
#include <surfin/deposition/deposition_pfem.h>

#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace deposition_test
{
  /// The shipped scene parameter_files/ded_deposition/@p name.prm.
  inline std::string
  scene_file(const std::string &name)
  {
    return (std::filesystem::path(__FILE__).parent_path() /
            "../../parameter_files/ded_deposition" / (name + ".prm"))
      .string();
  }

  /// Runs the deposition solver on the parameters @p text; its progress
  /// lines go to @p log.
  inline surfin::deposition::DepositionSummary
  run(const std::string &text, std::ostream &log)
  {
    dealii::ParameterHandler prm;
    surfin::deposition::DepositionPFEM::declare_parameters(prm);
    prm.parse_input_from_string(text);
    std::streambuf *const console = std::cout.rdbuf(log.rdbuf());
    try
      {
        surfin::deposition::DepositionPFEM solver(prm);
        const auto                         summary = solver.run();
        std::cout.rdbuf(console);
        return summary;
      }
    catch (...)
      {
        std::cout.rdbuf(console);
        throw;
      }
  }

  /// The ded_deposition program (its main) on the command-line
  /// @p arguments, without the program name; returns the exit code.
  inline int
  run_program(std::vector<std::string> arguments)
  {
    arguments.insert(arguments.begin(), "ded_deposition");
    std::vector<char *> argv;
    for (auto &a : arguments)
      argv.push_back(a.data());
    return surfin::run_application(
      argv.size(),
      argv.data(),
      "ded_deposition",
      [](dealii::ParameterHandler &prm) {
        surfin::deposition::DepositionPFEM::declare_parameters(prm);
      },
      [](dealii::ParameterHandler &prm) {
        surfin::deposition::DepositionPFEM(prm).run();
      });
  }

  /// The columns of the history.csv in @p directory, by name.
  inline std::map<std::string, std::vector<double>>
  read_history(const std::string &directory)
  {
    std::ifstream            history(directory + "/history.csv");
    std::string              line;
    std::vector<std::string> names;
    std::getline(history, line);
    std::stringstream header(line);
    for (std::string name; std::getline(header, name, ',');)
      names.push_back(name);
    std::map<std::string, std::vector<double>> columns;
    while (std::getline(history, line))
      {
        std::stringstream row(line);
        std::string       entry;
        for (unsigned int c = 0; std::getline(row, entry, ','); ++c)
          columns[names[c]].push_back(std::stod(entry));
      }
    return columns;
  }
} // namespace deposition_test
