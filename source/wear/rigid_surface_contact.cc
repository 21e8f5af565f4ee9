#include <surfin/wear/rigid_surface_contact.h>

#include <Sacado.hpp>

#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace surfin
{
  namespace wear
  {
    namespace
    {
      /// Tangent vectors dp/dxi_a of the surface point p(xi) = (xi_0,
      /// h(xi), xi_1).
      template <int dim>
      std::array<dealii::Tensor<1, dim>, dim - 1>
      surface_tangents(const dealii::Tensor<1, dim - 1> &grad_h)
      {
        std::array<dealii::Tensor<1, dim>, dim - 1> T;
        for (unsigned int a = 0; a < dim - 1; ++a)
          {
            T[a][a == 0 ? 0 : dim - 1] = 1.0;
            T[a][1]                    = grad_h[a];
          }
        return T;
      }

      /// Solves the (dim-1) x (dim-1) system H y = r.
      template <typename Number, int n>
      std::array<Number, n>
      solve_small(const dealii::Tensor<2, n> &H, const std::array<Number, n> &r)
      {
        std::array<Number, n> y;
        if constexpr (n == 1)
          y[0] = r[0] / H[0][0];
        else
          {
            const double det = H[0][0] * H[1][1] - H[0][1] * H[1][0];
            y[0]             = (H[1][1] * r[0] - H[0][1] * r[1]) / det;
            y[1]             = (H[0][0] * r[1] - H[1][0] * r[0]) / det;
          }
        return y;
      }
    } // namespace


    template <int dim>
    RigidSurfaceContact<dim>::RigidSurfaceContact(
      const ToolSurface<dim>       &surface,
      const materials::FrictionLaw &friction,
      const double                  normal_penalty,
      const double                  tangential_penalty)
        : surface(surface)
        , friction(friction)
        , eps_N(normal_penalty)
        , eps_T(tangential_penalty)
    {
    }


    template <int dim>
    typename ToolSurface<dim>::SurfacePoint
    RigidSurfaceContact<dim>::closest_point(const dealii::Point<dim> &x) const
    {
      auto         xi    = ToolSurface<dim>::surface_coordinates(x);
      const double scale = surface.parameters().period_x();
      for (unsigned int iteration = 0; iteration < 50; ++iteration)
        {
          const dealii::Tensor<1, dim> d = x - surface.point(xi);
          const auto T  = surface_tangents<dim>(surface.gradient(xi));
          const auto h2 = surface.hessian(xi);
          dealii::Tensor<2, dim - 1>  H;
          std::array<double, dim - 1> minus_G;
          for (unsigned int a = 0; a < dim - 1; ++a)
            {
              minus_G[a] = d * T[a];
              for (unsigned int b = 0; b < dim - 1; ++b)
                H[a][b] = T[a] * T[b] - d[1] * h2[a][b];
            }
          const auto step = solve_small<double, dim - 1>(H, minus_G);
          double     size = 0.0;
          for (unsigned int a = 0; a < dim - 1; ++a)
            {
              xi[a] += step[a];
              size += step[a] * step[a];
            }
          if (std::sqrt(size) < 1e-14 * scale)
            return xi;
        }
      throw std::runtime_error("closest point on the tool surface: the "
                               "projection did not converge");
    }


    template <int dim>
    ContactPointResponse<dim>
    RigidSurfaceContact<dim>::evaluate(
      const dealii::Point<dim>       &x,
      const ContactPointHistory<dim> &old) const
    {
      using AD = Sacado::Fad::SFad<double, dim>;
      ContactPointResponse<dim> response;

      const auto xi0         = closest_point(x);
      const auto grad_h      = surface.gradient(xi0);
      const auto hess_h      = surface.hessian(xi0);
      const auto p0          = surface.point(xi0);
      const auto T           = surface_tangents<dim>(grad_h);
      response.surface_point = xi0;

      std::array<AD, dim> xa;
      for (unsigned int d = 0; d < dim; ++d)
        xa[d] = AD(dim, d, x[d]);

      // The closest point to first order around x: (x - p(xi)) . T_a = 0
      // gives H dxi = T . dx (implicit function theorem).
      dealii::Tensor<2, dim - 1> H;
      std::array<AD, dim - 1>    rhs;
      for (unsigned int a = 0; a < dim - 1; ++a)
        {
          rhs[a] = 0.0;
          for (unsigned int d = 0; d < dim; ++d)
            rhs[a] += (xa[d] - p0[d]) * T[a][d];
          for (unsigned int b = 0; b < dim - 1; ++b)
            H[a][b] = T[a] * T[b] - (x[1] - p0[1]) * hess_h[a][b];
        }
      const auto dxi = solve_small<AD, dim - 1>(H, rhs);

      std::array<AD, dim> p, n;
      for (unsigned int d = 0; d < dim; ++d)
        {
          p[d] = p0[d];
          for (unsigned int a = 0; a < dim - 1; ++a)
            p[d] += T[a][d] * dxi[a];
        }
      // Upward normal (-h_x, 1, -h_z) / |.| with h's gradient at xi.
      AD norm_sq = 1.0;
      n[1]       = 1.0;
      for (unsigned int a = 0; a < dim - 1; ++a)
        {
          AD g = grad_h[a];
          for (unsigned int b = 0; b < dim - 1; ++b)
            g += hess_h[a][b] * dxi[b];
          n[a == 0 ? 0 : dim - 1] = -g;
          norm_sq += g * g;
        }
      const AD length = std::sqrt(norm_sq);
      for (unsigned int d = 0; d < dim; ++d)
        n[d] /= length;

      AD gap = 0.0;
      for (unsigned int d = 0; d < dim; ++d)
        gap += (xa[d] - p[d]) * n[d];
      for (unsigned int d = 0; d < dim; ++d)
        response.normal[d] = n[d].val();
      response.gap = gap.val();

      // The tangential slip since the last accepted increment.
      dealii::Tensor<1, dim> dx = x - old.position;
      response.slip             = dx - (dx * response.normal) * response.normal;

      const AD pressure = old.multiplier - eps_N * gap;
      if (pressure.val() <= 0.0)
        return response;
      response.active   = true;
      response.pressure = pressure.val();

      std::array<AD, dim> trial;
      AD                  v_n = 0.0;
      for (unsigned int d = 0; d < dim; ++d)
        {
          trial[d] =
            old.tangential_traction[d] - eps_T * (xa[d] - old.position[d]);
          v_n += trial[d] * n[d];
        }
      AD trial_sq = 0.0;
      for (unsigned int d = 0; d < dim; ++d)
        {
          trial[d] -= v_n * n[d];
          trial_sq += trial[d] * trial[d];
        }
      const AD limit =
        friction.slip_limit(pressure.val()) +
        friction.slip_limit_slope(pressure.val()) * (pressure - pressure.val());
      std::array<AD, dim> t_T = trial;
      if (trial_sq.val() > 0.0 && std::sqrt(trial_sq.val()) > limit.val())
        {
          response.slipping   = true;
          const AD trial_norm = std::sqrt(trial_sq);
          for (unsigned int d = 0; d < dim; ++d)
            t_T[d] = limit * trial[d] / trial_norm;
        }
      for (unsigned int i = 0; i < dim; ++i)
        {
          const AD t_i                    = pressure * n[i] + t_T[i];
          response.traction[i]            = t_i.val();
          response.tangential_traction[i] = t_T[i].val();
          for (unsigned int j = 0; j < dim; ++j)
            response.traction_derivative[i][j] = t_i.dx(j);
        }
      return response;
    }


    template <int dim>
    double
    RigidSurfaceContact<dim>::stick_step(
      const ContactPointResponse<dim> &response,
      const ContactPointHistory<dim>  &old,
      const dealii::Point<dim>        &x,
      const dealii::Tensor<1, dim>    &dx) const
    {
      const dealii::Tensor<1, dim> &n = response.normal;
      dealii::Tensor<1, dim>        trial =
        old.tangential_traction - eps_T * (x - old.position);
      trial -= (trial * n) * n;
      dealii::Tensor<1, dim> rate = -eps_T * dx;
      rate -= (rate * n) * n;
      const double rate_sq = rate * rate;
      if (rate_sq == 0.0)
        return std::numeric_limits<double>::infinity();
      const double s = -(trial * rate) / rate_sq;
      if (s > 0.0 &&
          (trial + s * rate).norm() < friction.slip_limit(response.pressure))
        return s;
      return std::numeric_limits<double>::infinity();
    }


    template class RigidSurfaceContact<2>;
    template class RigidSurfaceContact<3>;
  } // namespace wear
} // namespace surfin
