// Point sets and small helpers shared by the transfer tests.
#pragma once

#include <deal.II/base/point.h>
#include <deal.II/base/tensor.h>

#include <surfin/transfer/state_transfer.h>

#include <cmath>
#include <vector>

namespace transfer_tests
{
  /// The (n+1)^2 vertices of a uniform n x n grid on the unit square, the
  /// interior ones moved by up to @p amplitude times the spacing by a
  /// deterministic, irregular (sin-based) offset. Boundary points stay on
  /// the boundary lines so that the convex hull is the unit square and the
  /// Delaunay triangulation has no slivers there.
  inline std::vector<dealii::Point<2>>
  perturbed_grid(const unsigned int n, const double amplitude)
  {
    const double                  h = 1. / n;
    std::vector<dealii::Point<2>> points;
    for (unsigned int j = 0; j <= n; ++j)
      for (unsigned int i = 0; i <= n; ++i)
        {
          dealii::Point<2> x(i * h, j * h);
          if (i > 0 && i < n && j > 0 && j < n)
            {
              x[0] += amplitude * h * std::sin(12.9898 * i + 78.233 * j);
              x[1] += amplitude * h * std::sin(39.346 * i + 11.135 * j);
            }
          points.push_back(x);
        }
    return points;
  }

  /// An m x m grid of cell centres of [margin, 1 - margin]^2: new points
  /// strictly inside the unit square.
  inline std::vector<dealii::Point<2>>
  inner_grid(const unsigned int m, const double margin)
  {
    const double                  h = (1. - 2. * margin) / m;
    std::vector<dealii::Point<2>> points;
    for (unsigned int j = 0; j < m; ++j)
      for (unsigned int i = 0; i < m; ++i)
        points.emplace_back(margin + (i + 0.5) * h, margin + (j + 0.5) * h);
    return points;
  }

  /// States of the kinds of @p old at @p positions, without data: what
  /// transfer_states() fills.
  inline surfin::transfer::QuadratureStates
  states_at(const surfin::transfer::QuadratureStates &old,
            const std::vector<dealii::Point<2>>      &positions)
  {
    surfin::transfer::QuadratureStates states;
    states.tensor_kinds = old.tensor_kinds;
    states.scalar_kinds = old.scalar_kinds;
    states.positions    = positions;
    return states;
  }

  /// The rotation by @p theta about the z axis.
  inline dealii::Tensor<2, 3>
  rotation_z(const double theta)
  {
    dealii::Tensor<2, 3> R;
    R[0][0] = std::cos(theta);
    R[0][1] = -std::sin(theta);
    R[1][0] = std::sin(theta);
    R[1][1] = std::cos(theta);
    R[2][2] = 1.;
    return R;
  }

  inline dealii::Tensor<2, 3>
  diagonal(const double a, const double b, const double c)
  {
    dealii::Tensor<2, 3> D;
    D[0][0] = a;
    D[1][1] = b;
    D[2][2] = c;
    return D;
  }

  inline const char *
  yes_no(const bool condition)
  {
    return condition ? "yes" : "no";
  }
} // namespace transfer_tests
