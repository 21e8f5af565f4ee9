#include <surfin/base/input_error.h>
#include <surfin/wear/tool_surface.h>

#include <algorithm>
#include <array>
#include <cmath>

namespace surfin
{
  namespace wear
  {
    namespace
    {
      constexpr double pi = 3.14159265358979323846;

      /// One node's weights in a 1d interpolation: the value and its first
      /// and second derivatives in the grid coordinate.
      struct StencilEntry
      {
        unsigned int node;
        double       w0, w1, w2;
      };

      /// At most six entries (two values, two slopes of two entries each),
      /// on the stack: the contact evaluates stencils at every contact point
      /// in every assembly.
      struct Stencil
      {
        std::array<StencilEntry, 6> entries;
        unsigned int                size = 0;

        const StencilEntry *
        begin() const
        {
          return entries.data();
        }
        const StencilEntry *
        end() const
        {
          return entries.data() + size;
        }
      };

      /**
       * Catmull-Rom stencil at grid coordinate @p s on @p n_nodes nodes:
       * non-periodic (central slopes inside, one-sided at the ends, the end
       * cells extrapolated outside) or periodic with wrap-around.
       */
      Stencil
      hermite_stencil(const double       s,
                      const unsigned int n_nodes,
                      const bool         periodic)
      {
        Stencil entries;
        if (n_nodes == 1)
          {
            entries.entries[entries.size++] = {0, 1.0, 0.0, 0.0};
            return entries;
          }
        int cell = static_cast<int>(std::floor(s));
        if (!periodic)
          cell = std::clamp(cell, 0, static_cast<int>(n_nodes) - 2);
        const double t = s - cell;
        // Basis: H00 f_i + H10 M_i + H01 f_i+1 + H11 M_i+1 and derivatives.
        const std::array<double, 4> H   = {{2 * t * t * t - 3 * t * t + 1,
                                            t * t * t - 2 * t * t + t,
                                            -2 * t * t * t + 3 * t * t,
                                            t * t * t - t * t}};
        const std::array<double, 4> dH  = {{6 * t * t - 6 * t,
                                            3 * t * t - 4 * t + 1,
                                            -6 * t * t + 6 * t,
                                            3 * t * t - 2 * t}};
        const std::array<double, 4> ddH = {
          {12 * t - 6, 6 * t - 4, -12 * t + 6, 6 * t - 2}};
        const int n    = static_cast<int>(n_nodes);
        auto      wrap = [&](const int k) {
          return static_cast<unsigned int>(((k % n) + n) % n);
        };
        auto add = [&](const int k, const double c, const unsigned int basis) {
          entries.entries[entries.size++] = {wrap(k),
                                             c * H[basis],
                                             c * dH[basis],
                                             c * ddH[basis]};
        };
        // The slope M_k (in grid units) of node k as a combination of
        // values.
        auto add_slope = [&](const int k, const unsigned int basis) {
          if (periodic || (k > 0 && k < n - 1))
            {
              add(k + 1, 0.5, basis);
              add(k - 1, -0.5, basis);
            }
          else if (k == 0)
            {
              add(1, 1.0, basis);
              add(0, -1.0, basis);
            }
          else
            {
              add(n - 1, 1.0, basis);
              add(n - 2, -1.0, basis);
            }
        };
        add(cell, 1.0, 0);
        add_slope(cell, 1);
        add(cell + 1, 1.0, 2);
        add_slope(cell + 1, 3);
        return entries;
      }
    } // namespace


    void
    ToolSurfaceParameters::declare_parameters(dealii::ParameterHandler &prm)
    {
      prm.declare_entry("shape",
                        "sinusoid",
                        dealii::Patterns::Selection("sinusoid|flat"),
                        "The tool's microstructure: sinusoidal grooves "
                        "(3.4.1) or a flat tool (the reference without "
                        "structure).");
      prm.declare_entry("wavelength",
                        "0.2",
                        dealii::Patterns::Double(),
                        "lambda_0 of the grooves in mm. The cut-out length is "
                        "lambda = lambda_0 / cos(alpha) (lambda_0 at 90 deg "
                        "and for the flat tool).");
      prm.declare_entry("amplitude",
                        "0.01",
                        dealii::Patterns::Double(),
                        "Amplitude A of h = A cos(2 pi (x cos(alpha) + z "
                        "sin(alpha)) / lambda_0) in mm.");
      prm.declare_entry("sliding angle",
                        "0",
                        dealii::Patterns::Double(),
                        "alpha in degrees, in [0, 90]: 0 slides across the "
                        "grooves (z-invariant, runs in 2d), 90 along them. "
                        "The lateral period is lambda_lat = lambda_0 / "
                        "sin(alpha).");
      prm.declare_entry("invariant width",
                        "0.02",
                        dealii::Patterns::Double(),
                        "Width lambda_lat of a 3d cut-out (mm) where the "
                        "surface does not vary in z (0 deg, flat tool).");
    }


    void
    ToolSurfaceParameters::parse_parameters(dealii::ParameterHandler &prm,
                                            const int                 dim)
    {
      shape           = prm.get("shape");
      wavelength      = get_positive_double(prm, "wavelength");
      amplitude       = prm.get_double("amplitude");
      sliding_angle   = prm.get_double("sliding angle");
      invariant_width = get_positive_double(prm, "invariant width");
      require_parameter(amplitude >= 0.0,
                        "amplitude",
                        "must not be negative (is " + prm.get("amplitude") +
                          ")");
      require_parameter(sliding_angle >= 0.0 && sliding_angle <= 90.0,
                        "sliding angle",
                        "must lie in [0, 90] degrees (is " +
                          prm.get("sliding angle") + ")");
      require_parameter(dim == 3 || shape == "flat" || sliding_angle == 0.0,
                        "sliding angle",
                        "must be 0 in 2d: only the 0 deg cut-out is "
                        "z-invariant (is " +
                          prm.get("sliding angle") + "); set dimension = 3");
    }


    double
    ToolSurfaceParameters::period_x() const
    {
      if (shape == "flat" || sliding_angle >= 90.0)
        return wavelength;
      return wavelength / std::cos(sliding_angle * pi / 180.0);
    }


    double
    ToolSurfaceParameters::period_z() const
    {
      if (shape == "flat" || sliding_angle <= 0.0)
        return invariant_width;
      return wavelength / std::sin(sliding_angle * pi / 180.0);
    }


    template <int dim>
    ToolSurface<dim>::ToolSurface(const ToolSurfaceParameters &parameters,
                                  const double                 grid_spacing)
        : prm(parameters)
        , length(3.0 * parameters.period_x())
    {
      n_x = static_cast<unsigned int>(std::ceil(length / grid_spacing));
      h_x = length / n_x;
      if (dim == 3)
        {
          n_z = std::max(3u,
                         static_cast<unsigned int>(
                           std::ceil(parameters.period_z() / grid_spacing)));
          h_z = parameters.period_z() / n_z;
        }
      else
        {
          n_z = 1;
          h_z = 1.0;
        }
      wear_depth_values.assign((n_x + 1) * n_z, 0.0);
    }


    template <int dim>
    double
    ToolSurface<dim>::initial_height(const SurfacePoint &xi,
                                     const unsigned int  derivative,
                                     const unsigned int  a,
                                     const unsigned int  b) const
    {
      if (prm.shape == "flat")
        return 0.0;
      const double                angle = prm.sliding_angle * pi / 180.0;
      const double                k     = 2.0 * pi / prm.wavelength;
      const std::array<double, 2> wave  = {
         {k * std::cos(angle), k * std::sin(angle)}};
      double phase = wave[0] * xi[0];
      if (dim == 3)
        phase += wave[1] * xi[dim - 2];
      const double A = prm.amplitude;
      switch (derivative)
        {
          case 0:
            return A * std::cos(phase);
          case 1:
            return -A * std::sin(phase) * wave[a];
          default:
            return -A * std::cos(phase) * wave[a] * wave[b];
        }
    }


    template <int dim>
    double
    ToolSurface<dim>::interpolated_lowering(const SurfacePoint &xi,
                                            const unsigned int  order,
                                            const unsigned int  a,
                                            const unsigned int  b) const
    {
      const auto sx = hermite_stencil(xi[0] / h_x, n_x + 1, false);
      const auto sz = dim == 3 ? hermite_stencil(xi[dim - 2] / h_z, n_z, true)
                               : hermite_stencil(0.0, 1, true);
      // Derivative orders in x and z.
      unsigned int ox = 0, oz = 0;
      if (order >= 1)
        (a == 0 ? ox : oz) += 1;
      if (order >= 2)
        (b == 0 ? ox : oz) += 1;
      auto weight = [](const StencilEntry &e, const unsigned int o) {
        return o == 0 ? e.w0 : (o == 1 ? e.w1 : e.w2);
      };
      double value = 0.0;
      for (const auto &ex : sx)
        for (const auto &ez : sz)
          {
            const unsigned int node = ex.node * n_z + ez.node;
            value += weight(ex, ox) * weight(ez, oz) *
                     (deflection_values.empty()
                        ? wear_depth_values[node]
                        : wear_depth_values[node] - deflection_values[node]);
          }
      return value / std::pow(h_x, ox) / std::pow(h_z, oz);
    }


    template <int dim>
    double
    ToolSurface<dim>::height(const SurfacePoint &xi) const
    {
      return initial_height(xi, 0) - interpolated_lowering(xi, 0);
    }


    template <int dim>
    dealii::Tensor<1, dim - 1>
    ToolSurface<dim>::gradient(const SurfacePoint &xi) const
    {
      dealii::Tensor<1, dim - 1> g;
      for (unsigned int a = 0; a < dim - 1; ++a)
        g[a] = initial_height(xi, 1, a) - interpolated_lowering(xi, 1, a);
      return g;
    }


    template <int dim>
    dealii::Tensor<2, dim - 1>
    ToolSurface<dim>::hessian(const SurfacePoint &xi) const
    {
      dealii::Tensor<2, dim - 1> H;
      for (unsigned int a = 0; a < dim - 1; ++a)
        for (unsigned int b = 0; b < dim - 1; ++b)
          H[a][b] =
            initial_height(xi, 2, a, b) - interpolated_lowering(xi, 2, a, b);
      return H;
    }


    template <int dim>
    double
    ToolSurface<dim>::top() const
    {
      return prm.shape == "flat" ? 0.0 : prm.amplitude;
    }


    template <int dim>
    typename ToolSurface<dim>::SurfacePoint
    ToolSurface<dim>::surface_coordinates(const dealii::Point<dim> &x)
    {
      SurfacePoint xi;
      xi[0] = x[0];
      if (dim == 3)
        xi[dim - 2] = x[dim - 1];
      return xi;
    }


    template <int dim>
    dealii::Point<dim>
    ToolSurface<dim>::point(const SurfacePoint &xi) const
    {
      dealii::Point<dim> p;
      p[0] = xi[0];
      p[1] = height(xi);
      if (dim == 3)
        p[dim - 1] = xi[dim - 2];
      return p;
    }


    template <int dim>
    typename ToolSurface<dim>::SurfacePoint
    ToolSurface<dim>::grid_node(const unsigned int i) const
    {
      SurfacePoint xi;
      xi[0] = (i / n_z) * h_x;
      if (dim == 3)
        xi[dim - 2] = (i % n_z) * h_z;
      return xi;
    }


    template <int dim>
    double
    ToolSurface<dim>::grid_node_area(const unsigned int i) const
    {
      const unsigned int ix = i / n_z;
      return (ix == 0 || ix == n_x ? 0.5 : 1.0) * h_x * h_z;
    }


    template <int dim>
    std::array<std::pair<unsigned int, double>, 4>
    ToolSurface<dim>::deposit_weights(const SurfacePoint &xi) const
    {
      const double s  = xi[0] / h_x;
      const int    ix = std::clamp(static_cast<int>(std::floor(s)),
                                0,
                                static_cast<int>(n_x) - 1);
      const double tx = std::clamp(s - ix, 0.0, 1.0);
      std::array<std::pair<unsigned int, double>, 2> wz = {
        {{0, 1.0}, {0, 0.0}}};
      if (dim == 3)
        {
          const double sz = xi[dim - 2] / h_z;
          const int    jz = static_cast<int>(std::floor(sz));
          const double tz = sz - jz;
          const int    n  = static_cast<int>(n_z);
          wz = {{{static_cast<unsigned int>(((jz % n) + n) % n), 1.0 - tz},
                 {static_cast<unsigned int>(((jz + 1) % n + n) % n), tz}}};
        }
      std::array<std::pair<unsigned int, double>, 4> weights;
      for (unsigned int k = 0; k < 2; ++k)
        {
          const auto &[iz, w] = wz[k];
          weights[2 * k]      = {ix * n_z + iz, (1.0 - tx) * w};
          weights[2 * k + 1]  = {(ix + 1) * n_z + iz, tx * w};
        }
      return weights;
    }


    template <int dim>
    void
    ToolSurface<dim>::deposit(const SurfacePoint  &xi,
                              const double         volume,
                              std::vector<double> &nodal_volume) const
    {
      for (const auto &[node, weight] : deposit_weights(xi))
        nodal_volume[node] += weight * volume;
    }


    template <int dim>
    void
    ToolSurface<dim>::add_wear(const std::vector<double> &increment)
    {
      for (unsigned int i = 0; i < wear_depth_values.size(); ++i)
        wear_depth_values[i] += increment[i];
    }


    template <int dim>
    void
    ToolSurface<dim>::set_wear(const std::vector<double> &depth)
    {
      wear_depth_values = depth;
    }


    template <int dim>
    void
    ToolSurface<dim>::set_deflection(const std::vector<double> &delta)
    {
      AssertThrow(delta.empty() || delta.size() == wear_depth_values.size(),
                  dealii::ExcMessage("one deflection per grid node"));
      deflection_values = delta;
    }


    template <int dim>
    double
    ToolSurface<dim>::worn_volume() const
    {
      double volume = 0.0;
      for (unsigned int i = 0; i < wear_depth_values.size(); ++i)
        volume += wear_depth_values[i] * grid_node_area(i);
      return volume;
    }


    template class ToolSurface<2>;
    template class ToolSurface<3>;
  } // namespace wear
} // namespace surfin
