#pragma once

#include <deal.II/base/parameter_handler.h>

#include <functional>
#include <stdexcept>
#include <string>

namespace surfin
{
  /**
   * Bad input: names the parameter (with its subsection path) and what is
   * wrong with it. The file is added where the parameter file is read. An
   * empty parameter name stands for the file as a whole (e.g. a syntax error
   * whose message names the line).
   */
  class InputError : public std::runtime_error
  {
  public:
    InputError(const std::string &parameter, const std::string &problem);

    /// Prefix the parameter path with the subsection it was read in.
    void
    add_subsection(const std::string &subsection);

    /// Record the file the parameter came from.
    void
    set_file(const std::string &file);

    const char *
    what() const noexcept override;

    const std::string &
    parameter() const
    {
      return parameter_;
    }

  private:
    std::string file_;
    std::string parameter_;
    std::string problem_;
    std::string message_;

    void
    update_message();
  };

  /// Throw an InputError for @p parameter unless @p condition holds.
  inline void
  require_parameter(const bool         condition,
                    const std::string &parameter,
                    const std::string &problem)
  {
    if (!condition)
      throw InputError(parameter, problem);
  }

  /**
   * prm.get_double(@p name) of the current subsection; an InputError unless
   * it is > 0 (Patterns::Double has no strict lower bound, so 0 passes the
   * pattern and is caught here).
   */
  double
  get_positive_double(dealii::ParameterHandler &prm, const std::string &name);

  /**
   * Run @p action inside subsection @p name of @p prm (nested names
   * separated by '/'); an InputError thrown by it gets the subsection path
   * prepended to its parameter name.
   */
  void
  in_subsection(dealii::ParameterHandler    &prm,
                const std::string           &name,
                const std::function<void()> &action);
} // namespace surfin
