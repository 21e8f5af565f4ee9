#include <surfin/base/input_error.h>
#include <surfin/wear/tool_surface.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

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

      /// The nodes of a grid: n_x along x (periodic or not), n_z along z
      /// (periodic; 1 in 2d), spacings h_x and h_z; node (i, k) is i n_z + k.
      struct Grid
      {
        unsigned int n_x, n_z;
        bool         periodic_x;
        double       h_x, h_z;
      };

      /**
       * The C1 interpolation of the nodal values @p value(node) on @p grid
       * at @p xi (order 0), its gradient component a (order 1) or its
       * hessian component (a, b) (order 2): tensor-product Catmull-Rom.
       */
      template <int dim, typename Values>
      double
      grid_interpolation(const Grid                   &grid,
                         const Values                 &value,
                         const dealii::Point<dim - 1> &xi,
                         const unsigned int            order,
                         const unsigned int            a,
                         const unsigned int            b)
      {
        const auto sx =
          hermite_stencil(xi[0] / grid.h_x, grid.n_x, grid.periodic_x);
        const auto sz =
          dim == 3 ? hermite_stencil(xi[dim - 2] / grid.h_z, grid.n_z, true)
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
        double result = 0.0;
        for (const auto &ex : sx)
          for (const auto &ez : sz)
            result += weight(ex, ox) * weight(ez, oz) *
                      value(ex.node * grid.n_z + ez.node);
        return result / std::pow(grid.h_x, ox) / std::pow(grid.h_z, oz);
      }
    } // namespace


    double
    honeycomb_height(const ToolSurfaceParameters &parameters,
                     const double                 x,
                     const double                 z)
    {
      const double R = 0.5 * parameters.cutter_diameter;
      const double t = parameters.dimple_depth;
      const double a = parameters.dimple_radius();
      const double p = parameters.pitch;
      // Lattice vectors: a row of neighbours along x (0 deg) or along z
      // (30 deg).
      const bool                  along_x = parameters.sliding_angle == 0.0;
      const std::array<double, 2> e1      = along_x
                                              ? std::array<double, 2>{{p, 0.0}}
                                              : std::array<double, 2>{{0.0, p}};
      const std::array<double, 2> e2 =
        along_x ? std::array<double, 2>{{0.5 * p, 0.5 * std::sqrt(3.0) * p}}
                : std::array<double, 2>{{0.5 * std::sqrt(3.0) * p, 0.5 * p}};
      // The lattice coordinates of (x, z), rounded: the centres that can
      // reach the point (a < sqrt(3) p) lie within two steps of it; the balls
      // of those farther lie so far above the plane that they do not change the
      // smoothed minimum either.
      const double det = e1[0] * e2[1] - e1[1] * e2[0];
      const int    i0 =
        static_cast<int>(std::round((x * e2[1] - z * e2[0]) / det));
      const int j0 =
        static_cast<int>(std::round((e1[0] * z - e1[1] * x) / det));
      // The balls' surfaces over the plane, continued above it outside
      // their rims (where they only matter to the smoothed minimum), and
      // the sharp minimum with the plane's 0.
      const double           w = parameters.edge_blend_height();
      std::array<double, 25> balls;
      unsigned int           n_balls = 0;
      double                 sharp   = 0.0;
      for (int i = i0 - 2; i <= i0 + 2; ++i)
        for (int j = j0 - 2; j <= j0 + 2; ++j)
          {
            const double dx = x - (i * e1[0] + j * e2[0]);
            const double dz = z - (i * e1[1] + j * e2[1]);
            const double r2 = dx * dx + dz * dz;
            if (r2 < (w > 0.0 ? R * R : a * a))
              {
                balls[n_balls] = (R - t) - std::sqrt(R * R - r2);
                sharp          = std::min(sharp, balls[n_balls]);
                ++n_balls;
              }
          }
      if (w == 0.0)
        return sharp;
      // -w ln(exp(0) + sum exp(-h_c / w)), shifted by the minimum so that
      // no term overflows.
      double sum = std::exp(sharp / w);
      for (unsigned int c = 0; c < n_balls; ++c)
        sum += std::exp(-(balls[c] - sharp) / w);
      return sharp - w * std::log(sum);
    }


    void
    ToolSurfaceParameters::declare_parameters(dealii::ParameterHandler &prm)
    {
      prm.declare_entry("shape",
                        "sinusoid",
                        dealii::Patterns::Selection(
                          "sinusoid|honeycomb|measured|flat"),
                        "The tool's microstructure: sinusoidal grooves "
                        "(3.4.1), the scarab honeycomb of spherical-cap "
                        "dimples (3.4.2, 3d only; subsection honeycomb), a "
                        "measured surface (3d only; subsection measured "
                        "surface) or a flat tool (the reference without "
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
      prm.enter_subsection("honeycomb");
      prm.declare_entry("cutter diameter",
                        "0.3",
                        dealii::Patterns::Double(),
                        "Diameter d of the ball-end milling cutter (mm); the "
                        "thesis' scarab structure: 0.3.");
      prm.declare_entry("dimple depth",
                        "0.02",
                        dealii::Patterns::Double(),
                        "Depth t of each spherical-cap dimple below the "
                        "unmilled surface (mm), 0 < t <= d/2; its radius at "
                        "the surface is a = sqrt(d t - t^2). The thesis' wear "
                        "experiment used a 20 um deep variant; the simulated "
                        "depth is not in its text.");
      prm.declare_entry(
        "edge radius",
        "0",
        dealii::Patterns::Double(0.0),
        "Radius of curvature rho (mm) of the rounded crest where two "
        "neighbouring dimples meet; 0: the sharp edges of the construction. "
        "The minimum over the dimples is smoothed, h = -w ln(1 + sum "
        "exp(-h_c / w)) with w = rho s^2 (s the caps' slope at a ridge's "
        "midpoint): a ridge lies w ln 2 lower, a rim where a dimple meets "
        "the unmilled plane lies w ln 2 below it. Milled edges carry burrs "
        "and are slightly rounded after the thesis' wear test (3.4.2); a "
        "radius makes the surface independent of the sheet's mesh.");
      prm.declare_entry(
        "sampling spacing",
        "0",
        dealii::Patterns::Double(0.0),
        "Largest spacing of the samples of h_0 over one period (mm), which "
        "are interpolated C1; sharp edges are rounded over one spacing. 0: a "
        "quarter of the edge radius where that is set, else half the sheet's "
        "element size. With sharp edges at l_e = 25 um the first 0 deg "
        "scarab passover gave m_bar 2.495 with 12.5 um and 2.181 with 20 um.");
      prm.declare_entry(
        "pitch",
        "0.14",
        dealii::Patterns::Double(),
        "Distance p of neighbouring dimple centres on the hexagonal lattice "
        "(mm); a = sqrt(d t - t^2) is the dimples' radius at the surface "
        "(74.8 um with the default cutter and depth). Neighbours meet in a "
        "straight ridge where p < 2 a. For p <= sqrt(3) a the dimples are "
        "full hexagons whose corners are sharp peaks below the unmilled "
        "plane (the sheet first touches single points; the loading at 250 "
        "MPa then failed at l_e = 25 um); for sqrt(3) a < p < 2 a (the "
        "default 0.14) they are hexagons whose corners are cut off by small "
        "flat triangles of the unmilled surface, which carry the sheet; for "
        "p >= 2 a they are round with flat land between them. The thesis "
        "does not give its pitch. p must exceed a: closer, each dimple's cut "
        "reaches past its neighbours' centres and the ridges sink to within "
        "a quarter of the depth of the bottoms. The sliding angle picks the "
        "direction: 0 slides across the hexagons' edges (cut-out lambda = p, "
        "lambda_lat = sqrt(3) p), 30 along them (lambda = sqrt(3) p, "
        "lambda_lat = p); the structure repeats every 60 deg.");
      prm.leave_subsection();
      prm.enter_subsection("measured surface");
      prm.declare_entry("file",
                        "",
                        dealii::Patterns::Anything(),
                        "The topography file (relative to the working "
                        "directory), as a confocal microscope exports it: "
                        "see format.");
      prm.declare_entry(
        "format",
        "height grid",
        dealii::Patterns::Selection("height grid|point list"),
        "height grid: one line per row of constant z, its values the heights "
        "at x = 0, dx, 2 dx, ... (spacing x, spacing z); point list: one "
        "point 'x y height' per line (y lateral), the spacings from the "
        "points, which must fill a uniform grid. Values separated by commas, "
        "semicolons, tabs or spaces; lines starting with # are skipped.");
      prm.declare_entry("length unit",
                        "um",
                        dealii::Patterns::Selection("um|mm"),
                        "Unit of the file's heights and coordinates and of "
                        "spacing x/z and period x/z.");
      prm.declare_entry("spacing x",
                        "1",
                        dealii::Patterns::Double(),
                        "Height grid: the spacing of its columns (in x).");
      prm.declare_entry("spacing z",
                        "1",
                        dealii::Patterns::Double(),
                        "Height grid: the spacing of its rows (in z).");
      prm.declare_entry(
        "period x",
        "0",
        dealii::Patterns::Double(),
        "The cut-out's length along x (sliding), lambda, a whole number of "
        "spacings; the cut-out starts at the file's first node. With the crop "
        "rule, the measured structure's period: the file must cover a whole "
        "number of periods (its last node may repeat the first of the next "
        "period). With detrend and blend, any length the file covers with "
        "the blend width beyond it.");
      prm.declare_entry("period z",
                        "0",
                        dealii::Patterns::Double(),
                        "The cut-out's lateral length, lambda_lat; as "
                        "period x.");
      prm.declare_entry(
        "periodic rule",
        "crop",
        dealii::Patterns::Selection("crop|detrend and blend"),
        "How the measurement becomes a periodic cut-out. crop: the first "
        "period as measured, for a structure measured level and periodic at "
        "period x/z (no tilt is removed; a mismatch at the periodic seam "
        "stays a step). detrend and blend: the least-squares plane of all "
        "the file's heights is removed, and in a strip of 'blend width' at "
        "the start of each direction the measurement blends over into the "
        "one a period further on (weights 3t^2 - 2t^3), so that the periodic "
        "extension continues the measurement across the seam with its value "
        "and slope. The output folder's measured_surface.csv shows the "
        "heights and the measurement's weight at each node (1 outside the "
        "strips).");
      prm.declare_entry("blend width",
                        "0",
                        dealii::Patterns::Double(),
                        "detrend and blend: the width of the blending strips "
                        "(in the length unit, rounded to whole spacings), at "
                        "least 2 spacings and at most half of period x and "
                        "of period z.");
      prm.leave_subsection();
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
      in_subsection(prm, "honeycomb", [&]() {
        cutter_diameter  = get_positive_double(prm, "cutter diameter");
        dimple_depth     = get_positive_double(prm, "dimple depth");
        pitch            = get_positive_double(prm, "pitch");
        edge_radius      = prm.get_double("edge radius");
        sampling_spacing = prm.get_double("sampling spacing");
        if (shape == "honeycomb")
          {
            require_parameter(dimple_depth <= 0.5 * cutter_diameter,
                              "dimple depth",
                              "must not exceed the cutter's radius (is " +
                                prm.get("dimple depth") +
                                " mm, the cutter diameter " +
                                prm.get("cutter diameter") + " mm)");
            require_parameter(
              pitch > dimple_radius(),
              "pitch",
              "is smaller than the dimples allow: it must "
              "exceed the dimple radius a = sqrt(d t - t^2) = " +
                std::to_string(dimple_radius()) +
                " mm of this cutter and depth (is " + prm.get("pitch") +
                " mm)");
            require_parameter(
              edge_blend_height() < 0.5 * dimple_depth,
              "edge radius",
              "rounds the dimples away: the blend height w = rho s^2 = " +
                std::to_string(edge_blend_height()) +
                " mm (s the caps' slope at a ridge) must stay below half "
                "the dimple depth (is " +
                prm.get("edge radius") + " mm)");
          }
      });
      if (shape == "measured")
        {
          require_parameter(dim == 3, "shape", "measured needs dimension = 3");
          in_subsection(prm, "measured surface", [&]() {
            const double unit = prm.get("length unit") == "mm" ? 1.0 : 1e-3;
            const std::string file = prm.get("file");
            require_parameter(!file.empty(),
                              "file",
                              "is empty: name the topography file");
            Topography data;
            try
              {
                data =
                  prm.get("format") == "point list"
                    ? read_point_list(file, unit)
                    : read_height_grid(file,
                                       get_positive_double(prm, "spacing x"),
                                       get_positive_double(prm, "spacing z"),
                                       unit);
              }
            catch (const std::runtime_error &error)
              {
                throw InputError("file", error.what());
              }
            const bool blended =
              prm.get("periodic rule") == "detrend and blend";
            std::array<unsigned int, 2>       nodes, blend_nodes = {{0, 0}};
            const std::array<const char *, 2> names = {
              {"period x", "period z"}};
            for (unsigned int d = 0; d < 2; ++d)
              {
                const double period = unit * get_positive_double(prm, names[d]);
                const double spacing         = d == 0 ? data.dx : data.dz;
                const unsigned int available = d == 0 ? data.n_x : data.n_z;
                nodes[d] =
                  static_cast<unsigned int>(std::lround(period / spacing));
                require_parameter(
                  nodes[d] >= 4 &&
                    std::abs(nodes[d] * spacing - period) <= 1e-6 * period,
                  names[d],
                  "must be a whole number of at least 4 grid spacings (" +
                    std::to_string(spacing / unit) + "), is " +
                    prm.get(names[d]));
                require_parameter(available >= nodes[d],
                                  names[d],
                                  "is longer than " + file + " covers");
                if (blended)
                  {
                    const double width =
                      unit * get_positive_double(prm, "blend width");
                    blend_nodes[d] =
                      static_cast<unsigned int>(std::lround(width / spacing));
                    require_parameter(blend_nodes[d] >= 2 &&
                                        2 * blend_nodes[d] <= nodes[d],
                                      "blend width",
                                      "must span at least 2 grid spacings (" +
                                        std::to_string(spacing / unit) +
                                        ") and at most half of " + names[d] +
                                        ", is " + prm.get("blend width"));
                    require_parameter(
                      available >= nodes[d] + blend_nodes[d],
                      names[d],
                      "and the blend width beyond it are longer than " + file +
                        " covers (" + std::to_string(available) + " nodes in " +
                        (d == 0 ? "x" : "z") + ", " +
                        std::to_string(nodes[d] + blend_nodes[d]) +
                        " needed): detrend and blend takes each strip's "
                        "other side from a period further on");
                  }
                else
                  require_parameter(
                    available % nodes[d] == 0 || available % nodes[d] == 1,
                    names[d],
                    "cropping needs whole periods: " + file + " is " +
                      std::to_string(available) +
                      " nodes wide, not a whole number of periods of " +
                      std::to_string(nodes[d]) +
                      " nodes (or one more, the repeated end)");
              }
            measured = std::make_shared<const Topography>(
              blended
                ? detrend_and_blend(
                    data, nodes[0], nodes[1], blend_nodes[0], blend_nodes[1])
                : crop(data, nodes[0], nodes[1]));
          });
        }
      if (shape == "honeycomb")
        {
          require_parameter(dim == 3,
                            "shape",
                            "honeycomb needs dimension = 3 (the dimples vary "
                            "in z)");
          require_parameter(sliding_angle == 0.0 || sliding_angle == 30.0,
                            "sliding angle",
                            "must be 0 or 30 degrees for the honeycomb: its "
                            "two characteristic directions, the ones with a "
                            "rectangular periodic cut-out (is " +
                              prm.get("sliding angle") + ")");
        }
    }


    double
    ToolSurfaceParameters::dimple_radius() const
    {
      return std::sqrt(dimple_depth * (cutter_diameter - dimple_depth));
    }


    double
    ToolSurfaceParameters::edge_blend_height() const
    {
      const double R     = 0.5 * cutter_diameter;
      const double r     = std::min(0.5 * pitch, dimple_radius());
      const double slope = r / std::sqrt(R * R - r * r);
      return edge_radius * slope * slope;
    }


    double
    ToolSurfaceParameters::honeycomb_sampling_spacing(
      const double element_size) const
    {
      if (sampling_spacing > 0.0)
        return sampling_spacing;
      return edge_radius > 0.0 ? 0.25 * edge_radius : 0.5 * element_size;
    }


    double
    ToolSurfaceParameters::period_x() const
    {
      if (shape == "measured")
        return measured->n_x * measured->dx;
      if (shape == "honeycomb")
        return sliding_angle == 0.0 ? pitch : std::sqrt(3.0) * pitch;
      if (shape == "flat" || sliding_angle >= 90.0)
        return wavelength;
      return wavelength / std::cos(sliding_angle * pi / 180.0);
    }


    double
    ToolSurfaceParameters::period_z() const
    {
      if (shape == "measured")
        return measured->n_z * measured->dz;
      if (shape == "honeycomb")
        return sliding_angle == 0.0 ? std::sqrt(3.0) * pitch : pitch;
      if (shape == "flat" || sliding_angle <= 0.0)
        return invariant_width;
      return wavelength / std::sin(sliding_angle * pi / 180.0);
    }


    template <int dim>
    ToolSurface<dim>::ToolSurface(const ToolSurfaceParameters &parameters,
                                  const double                 element_size,
                                  const double                 grid_spacing,
                                  const bool                   whole_periods)
        : prm(parameters)
        , length(3.0 * parameters.period_x())
    {
      n_x = whole_periods
              ? 3 * static_cast<unsigned int>(
                      std::ceil(parameters.period_x() / grid_spacing - 1e-9))
              : static_cast<unsigned int>(std::ceil(length / grid_spacing));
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
      if (parameters.shape == "honeycomb" || parameters.shape == "measured")
        {
          Topography sampled;
          if (parameters.shape == "measured")
            sampled = *parameters.measured;
          else
            {
              const double spacing =
                parameters.honeycomb_sampling_spacing(element_size);
              // Nodes at most sampling spacing apart (a period that is a whole
              // number of spacings up to round-off takes that number).
              sampled.n_x =
                std::max(4u,
                         static_cast<unsigned int>(
                           std::ceil(parameters.period_x() / spacing - 1e-9)));
              sampled.n_z =
                std::max(4u,
                         static_cast<unsigned int>(
                           std::ceil(parameters.period_z() / spacing - 1e-9)));
              sampled.dx = parameters.period_x() / sampled.n_x;
              sampled.dz = parameters.period_z() / sampled.n_z;
              for (unsigned int k = 0; k < sampled.n_z; ++k)
                for (unsigned int i = 0; i < sampled.n_x; ++i)
                  sampled.heights.push_back(honeycomb_height(parameters,
                                                             i * sampled.dx,
                                                             k * sampled.dz));
            }
          n0_x = sampled.n_x;
          n0_z = sampled.n_z;
          h0_x = sampled.dx;
          h0_z = sampled.dz;
          initial_values.resize(n0_x * n0_z);
          for (unsigned int i = 0; i < n0_x; ++i)
            for (unsigned int k = 0; k < n0_z; ++k)
              initial_values[i * n0_z + k] = sampled.height(i, k);
          top_height =
            *std::max_element(initial_values.begin(), initial_values.end());
        }
      else if (parameters.shape != "flat")
        top_height = parameters.amplitude;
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
      if (!initial_values.empty())
        return grid_interpolation<dim>(
          Grid{n0_x, n0_z, true, h0_x, h0_z},
          [this](const unsigned int node) { return initial_values[node]; },
          xi,
          derivative,
          a,
          b);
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
      return grid_interpolation<dim>(
        Grid{n_x + 1, n_z, false, h_x, h_z},
        [this](const unsigned int node) {
          return deflection_values.empty()
                   ? wear_depth_values[node]
                   : wear_depth_values[node] - deflection_values[node];
        },
        xi,
        order,
        a,
        b);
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
      return top_height;
    }


    template <int dim>
    double
    ToolSurface<dim>::lowering_of_highest_point() const
    {
      const unsigned int samples         = 4;
      double             highest_initial = -std::numeric_limits<double>::max();
      double             highest         = -std::numeric_limits<double>::max();
      for (unsigned int i = 0; i < samples * n_x; ++i)
        for (unsigned int k = 0; k < (dim == 3 ? samples * n_z : 1); ++k)
          {
            SurfacePoint xi;
            xi[0] = i * h_x / samples;
            if (dim == 3)
              xi[dim - 2] = k * h_z / samples;
            highest_initial = std::max(highest_initial, initial_height(xi, 0));
            highest         = std::max(highest, height(xi));
          }
      return highest_initial - highest;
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
    std::vector<double>
    ToolSurface<dim>::repeat_middle_period(
      const std::vector<double> &nodal) const
    {
      AssertThrow(n_x % 3 == 0 && nodal.size() == n_grid_nodes(),
                  dealii::ExcMessage("the wear grid has no whole periods"));
      const unsigned int  n_period = n_x / 3;
      std::vector<double> repeated(nodal.size());
      for (unsigned int ix = 0; ix <= n_x; ++ix)
        for (unsigned int k = 0; k < n_z; ++k)
          repeated[ix * n_z + k] = nodal[(n_period + ix % n_period) * n_z + k];
      return repeated;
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
