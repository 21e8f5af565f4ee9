#pragma once

#include <deal.II/base/parameter_handler.h>

#include <functional>
#include <string>
#include <vector>

namespace surfin
{
  /// What an application was asked to do on its command line.
  struct CommandLine
  {
    std::string parameter_file;
    /// "subsection/.../name=value" overrides, applied after the file.
    std::vector<std::string> overrides;
    bool                     print_parameters = false;
  };

  /**
   * Parse `APP scene.prm [--output DIR] [--set "a/b=value" ...]` and
   * `APP --print-parameters`. --output DIR is the override
   * "output/directory=DIR". Throws std::invalid_argument on bad usage.
   */
  CommandLine
  parse_command_line(const int argc, char **argv);

  /**
   * Read the parameter file and apply the overrides. Any error (missing
   * file, unknown parameter, value out of its pattern, bad override) becomes
   * an InputError naming the file and the parameter.
   */
  void
  read_parameters(dealii::ParameterHandler &prm,
                  const CommandLine        &command_line);

  /**
   * Create @p directory (with parents). An InputError on "output/directory"
   * when it cannot be created or written.
   */
  void
  prepare_output_directory(const std::string &directory);

  /// Write the parameters in use as parameters.prm and parameters.json.
  void
  write_used_parameters(const dealii::ParameterHandler &prm,
                        const std::string              &directory);

  /// A duration in seconds as h:mm:ss (for ETAs).
  std::string
  format_duration(const double seconds);

  /**
   * The whole life of an application: parse the command line, declare the
   * parameters (@p declare), print them for --print-parameters, read and
   * validate the file, then @p run. Errors are reported in one clear message
   * on stderr with a non-zero exit code (1; 2 for bad usage; 128 + the
   * signal for a run stopped by base::Interrupted). Returns the exit code
   * for main().
   */
  int
  run_application(
    const int                                              argc,
    char                                                 **argv,
    const std::string                                     &name,
    const std::function<void(dealii::ParameterHandler &)> &declare,
    const std::function<void(dealii::ParameterHandler &)> &run);
} // namespace surfin
