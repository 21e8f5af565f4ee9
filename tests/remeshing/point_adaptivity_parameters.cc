// PointAdaptivityParameters: the defaults, a valid input, the derived
// thresholds, and the messages for bad input (each names the parameter
// with its subsection and the problem).
//
// Defaults: r_c^max = 2 l_seed / sqrt(3) = 1.1547 l_seed (2.61), l_ed^min =
// 0.4 l_seed (2.62), r_c^min = 0.7 l_seed / sqrt(3) = 0.404145 l_seed
// (2.63); alpha_ins = 2/sqrt(3) up to eps_p = 0.2, 0.5 from eps_p = 1 on,
// in between linear: alpha_ins(0.6) = (1.1547 + 0.5) / 2 = 0.827350.

#include <deal.II/base/parameter_handler.h>

#include <surfin/base/input_error.h>
#include <surfin/remeshing/point_adaptivity.h>

#include <iostream>
#include <string>

using namespace surfin::remeshing;

namespace
{
  void
  print(const PointAdaptivityParameters &p)
  {
    std::cout << "  enable " << p.enable << ", l_seed " << p.l_seed
              << ", insertion radius "
              << (p.insertion_radius_mode ==
                      PointAdaptivityParameters::InsertionRadius::constant
                    ? "constant"
                    : "plastic strain")
              << ", a " << p.insertion_factor << ", b " << p.removal_factor
              << ", c " << p.termination_factor << ", boundary factor "
              << p.boundary_insertion_length_factor << std::endl
              << "  alpha_ins breakpoints:";
    for (unsigned int i = 0; i < p.alpha_ins_plastic_strains.size(); ++i)
      std::cout << " (" << p.alpha_ins_plastic_strains[i] << ", "
                << p.alpha_ins_values[i] << ")";
    std::cout << std::endl
              << "  region x " << p.x_range[0] << " .. " << p.x_range[1]
              << ", y " << p.y_range[0] << " .. " << p.y_range[1] << ", groups";
    if (p.groups.empty())
      std::cout << " all";
    for (const unsigned int g : p.groups)
      std::cout << ' ' << g;
    std::cout << std::endl
              << "  r_c^max " << p.insertion_radius() << ", l_ed^min "
              << p.removal_length() << ", r_c^min " << p.termination_radius()
              << std::endl
              << "  alpha_ins at eps_p = -1, 0, 0.2, 0.6, 1, 5:";
    for (const double eps : {-1., 0., 0.2, 0.6, 1., 5.})
      std::cout << ' ' << p.alpha_ins(eps);
    std::cout << std::endl;
  }

  // Parse @p input (lines inside subsection "remeshing/point adaptivity")
  // in a fresh handler; print the result or the error.
  void
  parse(const std::string &input)
  {
    std::cout << (input.empty() ? std::string("(defaults)") : input)
              << std::endl;
    dealii::ParameterHandler prm;
    prm.enter_subsection("remeshing");
    prm.enter_subsection("point adaptivity");
    PointAdaptivityParameters::declare_parameters(prm);
    prm.leave_subsection();
    prm.leave_subsection();
    try
      {
        prm.parse_input_from_string(
          "subsection remeshing\n subsection point adaptivity\n" + input +
          "\n end\nend\n");
      }
    catch (const dealii::ExceptionBase &)
      {
        std::cout << "  rejected by the pattern" << std::endl;
        return;
      }

    PointAdaptivityParameters parameters;
    try
      {
        surfin::in_subsection(prm, "remeshing/point adaptivity", [&]() {
          parameters.parse_parameters(prm);
        });
        print(parameters);
      }
    catch (const surfin::InputError &exc)
      {
        std::cout << "  " << exc.what() << std::endl;
      }
  }
} // namespace

int
main()
{
  try
    {
      parse("");
      parse("set enable = true\nset l_seed = 0.5\n"
            "set insertion radius = plastic strain\n"
            "set alpha_ins plastic strains = 0, 0.5, 1.5\n"
            "set alpha_ins values = 1.2, 0.9, 0.4\n"
            "set region y range = 3, inf\nset groups = 1, 2\n"
            "set boundary insertion length factor = 2");
      // Bad input.
      parse("set l_seed = 0");
      parse("set insertion factor a = 0");
      parse("set removal factor b = -0.4");
      parse("set termination factor c = 0");
      parse("set boundary insertion length factor = 0.5");
      parse("set alpha_ins plastic strains = 0.2, 0.2");
      parse("set alpha_ins plastic strains = 1, 0.2");
      parse("set alpha_ins plastic strains = 0, 0.5, 1");
      parse("set alpha_ins values = 1, 0");
      parse("set alpha_ins plastic strains =\nset alpha_ins values =");
      parse("set region x range = 1, 1");
      parse("set region y range = inf, -inf");
      parse("set region x range = 0, 1mm");
      parse("set region x range = 0");
      parse("set alpha_ins values = 1, one");
    }
  catch (const std::exception &exc)
    {
      std::cerr << "Exception: " << exc.what() << std::endl;
      return 1;
    }
  return 0;
}
