#include <surfin/base/input_error.h>

#include <sstream>
#include <vector>

namespace surfin
{
  InputError::InputError(const std::string &parameter,
                         const std::string &problem)
      : std::runtime_error(problem)
      , parameter_(parameter)
      , problem_(problem)
  {
    update_message();
  }


  void
  InputError::add_subsection(const std::string &subsection)
  {
    parameter_ =
      parameter_.empty() ? subsection : subsection + "/" + parameter_;
    update_message();
  }


  void
  InputError::set_file(const std::string &file)
  {
    file_ = file;
    update_message();
  }


  const char *
  InputError::what() const noexcept
  {
    return message_.c_str();
  }


  void
  InputError::update_message()
  {
    message_ =
      (file_.empty() ? std::string("Input error")
                     : "Error in parameter file '" + file_ + "'") +
      ": " +
      (parameter_.empty() ? problem_
                          : "parameter '" + parameter_ + "' " + problem_);
  }


  void
  in_subsection(dealii::ParameterHandler    &prm,
                const std::string           &name,
                const std::function<void()> &action)
  {
    std::vector<std::string> parts;
    std::stringstream        stream(name);
    for (std::string part; std::getline(stream, part, '/');)
      parts.push_back(part);
    for (const auto &part : parts)
      prm.enter_subsection(part);
    try
      {
        action();
      }
    catch (InputError &error)
      {
        for (std::size_t i = 0; i < parts.size(); ++i)
          prm.leave_subsection();
        error.add_subsection(name);
        throw;
      }
    catch (...)
      {
        for (std::size_t i = 0; i < parts.size(); ++i)
          prm.leave_subsection();
        throw;
      }
    for (std::size_t i = 0; i < parts.size(); ++i)
      prm.leave_subsection();
  }


  double
  get_positive_double(dealii::ParameterHandler &prm, const std::string &name)
  {
    const double value = prm.get_double(name);
    require_parameter(value > 0., name, "= " + prm.get(name) + ": must be > 0");
    return value;
  }
} // namespace surfin
