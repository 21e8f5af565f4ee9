// The scene of the wear runover tests: the sheet and load of thesis 3.4.1
// (E = 210 GPa, nu = 0.3, perfectly plastic with sigma_y0 = 400 MPa, the
// (3.24) energy, Coulomb mu = 0.15, t_ext = 250 MPa) on a flat tool or the
// sinusoid (lambda = 200 um, amplitude 10 um) at 0 deg, coarser than the
// scenes in parameter_files/ so that the tests fit their budget.
#pragma once

#include <deal.II/base/parameter_handler.h>

#include <surfin/wear/wear_runover.h>

#include <string>

namespace wear_test
{
  /// A drag over @p periods lambda, averaged over its second half (the
  /// steady window of the scenes, [1, 2] lambda, needs the full drag).
  inline std::string
  short_drag(const double periods)
  {
    return "subsection load\n set drag periods = " + std::to_string(periods) +
           "\n set average from = " + std::to_string(periods / 2) +
           "\n set average to = " + std::to_string(periods) + "\nend\n";
  }

  /// Parameters of the runover on @p shape ("flat" or "sinusoid") with
  /// element size @p element_size (mm), writing into @p directory; @p extra
  /// is parsed last.
  template <int dim = 2>
  void
  parameters(dealii::ParameterHandler &prm,
             const std::string        &shape,
             const double              element_size,
             const std::string        &directory,
             const std::string        &extra = "")
  {
    surfin::wear::WearRunover<dim>::declare_parameters(prm);
    prm.parse_input_from_string(R"(
subsection tool
  set wavelength = 0.2
  set amplitude  = 0.01
end
subsection sheet
  subsection material
    set model          = J2 plasticity
    set bulk modulus   = 175000
    set shear modulus  = 80769.2307692308
    set elastic energy = (3.24)
    subsection hardening
      set initial yield stress = 400
    end
  end
end
subsection contact
  set coefficient = 0.15
end
subsection load
  set contact pressure = 250
end
subsection wear
  set target cycles = 1000000
  set max passovers = 1
end
)");
    prm.set("dimension", std::to_string(dim));
    prm.enter_subsection("tool");
    prm.set("shape", shape);
    prm.leave_subsection();
    prm.enter_subsection("sheet");
    prm.set("element size", element_size);
    prm.leave_subsection();
    prm.enter_subsection("output");
    prm.set("directory", directory);
    prm.leave_subsection();
    if (!extra.empty())
      prm.parse_input_from_string(extra);
  }
} // namespace wear_test
