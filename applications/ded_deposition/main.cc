// ded_deposition: the thermo-mechanical PFEM of molten metal deposited on a
// cold plate (thesis chapter 5). Usage:
//   ded_deposition scene.prm [--output DIR] [--set "subsection/name=value" ...]
//   ded_deposition --print-parameters
#include <surfin/base/application.h>
#include <surfin/deposition/deposition_pfem.h>

int
main(int argc, char **argv)
{
  return surfin::run_application(
    argc,
    argv,
    "ded_deposition",
    [](dealii::ParameterHandler &prm) {
      surfin::deposition::DepositionPFEM::declare_parameters(prm);
    },
    [](dealii::ParameterHandler &prm) {
      surfin::deposition::DepositionPFEM deposition(prm);
      deposition.run();
    });
}
