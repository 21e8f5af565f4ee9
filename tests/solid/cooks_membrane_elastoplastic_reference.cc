// Elastoplastic Cook's membrane against the finite-strain reference of
// Simo & Armero (1992), Int. J. Numer. Meth. Engng. 33, 1413-1449
// (E = 206.9, nu = 0.29, saturation hardening, total load 5): tip
// displacement about 6.93-7.00 on fine meshes (code_aster validation test
// ssnp179a: 7.00031; FinEALE with 16-32 elements per side: 6.92-6.93).
// TRI6 and P1P1 must come within 3 % of that interval on meshes that fit the
// test budget; TRI3 locks under the incompressible plastic flow and must be
// clearly stiffer (below 90 % of the reference).
#include "solid_test_tools.h"

int
main()
{
  return test_tools::check_cooks_membrane_reference(
    "cooks_membrane_elastoplastic", 16, 24, 6.93, 7.00);
}
