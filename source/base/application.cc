#include <deal.II/base/exceptions.h>
#include <deal.II/base/mpi.h>

#include <surfin/base/application.h>
#include <surfin/base/input_error.h>
#include <surfin/base/interrupt.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <sstream>

namespace surfin
{
  namespace
  {
    /// The short message of a deal.II exception, without its stack trace.
    std::string
    deal_ii_message(const dealii::ExceptionBase &exception)
    {
      std::ostringstream out;
      exception.print_info(out);
      std::string text = out.str();
      while (!text.empty() && (text.back() == '\n' || text.back() == ' '))
        text.pop_back();
      const auto start = text.find_first_not_of(" \n");
      return start == std::string::npos ? text : text.substr(start);
    }


    void
    apply_override(dealii::ParameterHandler &prm, const std::string &entry)
    {
      const auto equal = entry.find('=');
      if (equal == std::string::npos)
        throw InputError(entry,
                         "given with --set has no '=': write "
                         "\"subsection/name=value\"");
      const std::string path  = entry.substr(0, equal);
      const std::string value = entry.substr(equal + 1);
      const auto        slash = path.rfind('/');
      const std::string name =
        slash == std::string::npos ? path : path.substr(slash + 1);
      std::vector<std::string> subsections;
      if (slash != std::string::npos)
        {
          std::stringstream stream(path.substr(0, slash));
          for (std::string part; std::getline(stream, part, '/');)
            subsections.push_back(part);
        }
      for (const auto &s : subsections)
        prm.enter_subsection(s);
      try
        {
          prm.set(name, value);
        }
      catch (const dealii::ExceptionBase &exception)
        {
          for (std::size_t i = 0; i < subsections.size(); ++i)
            prm.leave_subsection();
          throw InputError(path,
                           "given with --set cannot take the value '" + value +
                             "': " + deal_ii_message(exception));
        }
      for (std::size_t i = 0; i < subsections.size(); ++i)
        prm.leave_subsection();
    }
  } // namespace


  CommandLine
  parse_command_line(const int argc, char **argv)
  {
    CommandLine command_line;
    for (int i = 1; i < argc; ++i)
      {
        const std::string argument = argv[i];
        if (argument == "--print-parameters")
          command_line.print_parameters = true;
        else if (argument == "--output" || argument == "--set")
          {
            if (i + 1 >= argc)
              throw std::invalid_argument(argument + " needs a value");
            const std::string value = argv[++i];
            command_line.overrides.push_back(
              argument == "--output" ? "output/directory=" + value : value);
          }
        else if (!argument.empty() && argument[0] == '-')
          throw std::invalid_argument("unknown option " + argument);
        else if (command_line.parameter_file.empty())
          command_line.parameter_file = argument;
        else
          throw std::invalid_argument("more than one parameter file given");
      }
    if (command_line.parameter_file.empty() && !command_line.print_parameters)
      throw std::invalid_argument("no parameter file given");
    return command_line;
  }


  void
  read_parameters(dealii::ParameterHandler &prm,
                  const CommandLine        &command_line)
  {
    const std::string &file = command_line.parameter_file;
    try
      {
        if (!std::ifstream(file))
          throw InputError("", "the file does not exist or is not readable");
        try
          {
            prm.parse_input(file);
          }
        catch (const dealii::ExceptionBase &exception)
          {
            throw InputError("", deal_ii_message(exception));
          }
        for (const auto &entry : command_line.overrides)
          apply_override(prm, entry);
      }
    catch (InputError &error)
      {
        error.set_file(file);
        throw;
      }
  }


  void
  prepare_output_directory(const std::string &directory)
  {
    require_parameter(!directory.empty(), "output/directory", "is empty");
    std::error_code error;
    std::filesystem::create_directories(directory, error);
    if (error || !std::filesystem::is_directory(directory))
      throw InputError("output/directory",
                       "= '" + directory + "': the folder cannot be created (" +
                         error.message() + ")");
    const std::string probe = directory + "/.write_test";
    if (!std::ofstream(probe))
      throw InputError("output/directory",
                       "= '" + directory + "': the folder is not writable");
    std::filesystem::remove(probe);
  }


  void
  write_used_parameters(const dealii::ParameterHandler &prm,
                        const std::string              &directory)
  {
    prm.print_parameters(directory + "/parameters.prm",
                         dealii::ParameterHandler::ShortPRM);
    prm.print_parameters(directory + "/parameters.json",
                         dealii::ParameterHandler::JSON);
  }


  int
  run_application(
    const int                                              argc,
    char                                                 **argv,
    const std::string                                     &name,
    const std::function<void(dealii::ParameterHandler &)> &declare,
    const std::function<void(dealii::ParameterHandler &)> &run)
  {
    // In an MPI run the first process speaks for all: the drivers that run
    // on several processes take every decision, failures included, alike
    // on each of them.
    if (dealii::Utilities::MPI::job_supports_mpi() &&
        dealii::Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) != 0)
      {
        std::cout.rdbuf(nullptr);
        std::cerr.rdbuf(nullptr);
      }

    CommandLine command_line;
    try
      {
        command_line = parse_command_line(argc, argv);
      }
    catch (const std::exception &exception)
      {
        std::cerr
          << name << ": " << exception.what() << "\n"
          << "Usage: " << name
          << " scene.prm [--output DIR] [--set \"subsection/name=value\" ...]\n"
          << "       " << name << " --print-parameters" << std::endl;
        return 2;
      }

    try
      {
        dealii::ParameterHandler prm;
        declare(prm);
        if (command_line.print_parameters)
          {
            prm.print_parameters(std::cout, dealii::ParameterHandler::PRM);
            return 0;
          }
        read_parameters(prm, command_line);
        try
          {
            run(prm);
          }
        catch (InputError &error)
          {
            error.set_file(command_line.parameter_file);
            throw;
          }
      }
    catch (const InputError &error)
      {
        std::cerr << name << ": " << error.what() << std::endl;
        return 1;
      }
    catch (const base::Interrupted &interrupted)
      {
        std::cerr << name << ": " << interrupted.what() << std::endl;
        return 128 + interrupted.signal;
      }
    catch (const dealii::ExceptionBase &exception)
      {
        std::cerr << name << ": error: " << deal_ii_message(exception)
                  << std::endl;
        return 1;
      }
    catch (const std::exception &exception)
      {
        std::cerr << name << ": error: " << exception.what() << std::endl;
        return 1;
      }
    return 0;
  }


  std::string
  format_duration(const double seconds)
  {
    const long         s = std::lround(seconds);
    std::ostringstream out;
    out << s / 3600 << ':' << std::setw(2) << std::setfill('0') << (s / 60) % 60
        << ':' << std::setw(2) << s % 60;
    return out.str();
  }
} // namespace surfin
