// The plastic F_p of the J2 plasticity travels as TensorKind::
// isochoric_deformation: interpolated with ISO2 whatever treatment the run
// chose for the deformation gradients, so det F_p = 1 survives a BTM-ISO0
// transfer, while the same data as TensorKind::deformation does not.
#include <surfin/transfer/state_transfer.h>

#include <iostream>

#include "transfer_test_tools.h"

using namespace surfin::transfer;
using transfer_tests::diagonal;
using transfer_tests::rotation_z;
using transfer_tests::yes_no;

int
main()
{
  QuadratureStates old_states;
  old_states.tensor_kinds = {TensorKind::deformation,
                             TensorKind::isochoric_deformation};
  old_states.scalar_kinds = {ScalarKind::plain};
  old_states.positions    = transfer_tests::perturbed_grid(8, 0.3);
  old_states.allocate();
  for (std::size_t q = 0; q < old_states.n_points(); ++q)
    {
      const auto                &x = old_states.positions[q];
      const double               l = std::exp(0.6 - x[0] + 0.4 * x[1]);
      const dealii::Tensor<2, 3> F_p =
        rotation_z(-1.2 + 1.5 * x[0] + 0.9 * x[1]) * diagonal(l, 1. / l, 1.);
      old_states.tensors[2 * q]     = F_p;
      old_states.tensors[2 * q + 1] = F_p;
      old_states.scalars[q]         = 0.1 + x[0] - 0.3 * x[1];
    }

  QuadratureStates new_states;
  new_states.tensor_kinds = old_states.tensor_kinds;
  new_states.scalar_kinds = old_states.scalar_kinds;
  new_states.positions    = transfer_tests::inner_grid(10, 0.05);
  TransferParameters parameters;
  parameters.method              = Method::background_triangle;
  parameters.isochoric_treatment = IsochoricTreatment::iso0;
  const auto statistics = transfer_states(parameters, old_states, new_states);

  double worst_deformation = 0, worst_isochoric = 0, worst_scalar = 0;
  for (std::size_t q = 0; q < new_states.n_points(); ++q)
    {
      const auto &x = new_states.positions[q];
      worst_deformation =
        std::max(worst_deformation,
                 std::abs(determinant(new_states.tensors[2 * q]) - 1));
      worst_isochoric =
        std::max(worst_isochoric,
                 std::abs(determinant(new_states.tensors[2 * q + 1]) - 1));
      worst_scalar =
        std::max(worst_scalar,
                 std::abs(new_states.scalars[q] - (0.1 + x[0] - 0.3 * x[1])));
    }
  std::cout << "interpolated points: " << statistics.n_interpolated << std::endl
            << "deformation kind with ISO0: |det - 1| above 1e-3: "
            << yes_no(worst_deformation > 1e-3) << std::endl
            << "isochoric kind: |det F_p - 1| < 1e-12: "
            << yes_no(worst_isochoric < 1e-12) << std::endl
            << "plastic strain (linear field) exact to 1e-12: "
            << yes_no(worst_scalar < 1e-12) << std::endl;
}
