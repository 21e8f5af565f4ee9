#include <surfin/base/input_error.h>
#include <surfin/deposition/stream_geometry.h>
#include <surfin/remeshing/connection_zone.h>

#include <cmath>

namespace surfin
{
  namespace deposition
  {
    void
    ProcessParameters::declare_parameters(dealii::ParameterHandler &prm)
    {
      prm.declare_entry("beam velocity",
                        "3.58",
                        dealii::Patterns::Double(),
                        "Vertical velocity v_z of the melt beam (mm/ms = "
                        "m/s); the stream's initial velocity.");
      prm.declare_entry("feed velocity",
                        "0.4",
                        dealii::Patterns::Double(),
                        "Feed velocity v_x of the nozzle (mm/ms); 24 m/min "
                        "in the thesis' mitigated process.");
      prm.declare_entry("mass flow rate",
                        "4.83333333333e-3",
                        dealii::Patterns::Double(),
                        "Mass flow rate m_dot_f (g/ms); 290 g/min in the "
                        "thesis' mitigated process.");
    }


    void
    ProcessParameters::parse_parameters(dealii::ParameterHandler &prm)
    {
      beam_velocity  = get_positive_double(prm, "beam velocity");
      feed_velocity  = get_positive_double(prm, "feed velocity");
      mass_flow_rate = get_positive_double(prm, "mass flow rate");
    }


    StreamCrossSection
    stream_cross_section(const ProcessParameters &process,
                         const double             melt_density)
    {
      StreamCrossSection section;
      section.beam_diameter =
        2.0 * std::sqrt(process.mass_flow_rate /
                        (M_PI * process.beam_velocity * melt_density));
      section.width = section.beam_diameter;
      section.height =
        section.beam_diameter * process.beam_velocity / process.feed_velocity;
      return section;
    }


    void
    DepositionGeometry::declare_parameters(dealii::ParameterHandler &prm)
    {
      const DepositionGeometry d;
      const auto               entry =
        [&](const char *name, const double value, const char *doc) {
          prm.declare_entry(name,
                            dealii::Patterns::Tools::to_string(value),
                            dealii::Patterns::Double(),
                            doc);
        };
      entry("plate width",
            d.plate_width,
            "Width of the baseplate section right of the symmetry line (mm).");
      entry("plate depth",
            d.plate_depth,
            "Depth of the baseplate section (mm).");
      entry("plate coarse seed",
            d.plate_coarse_seed,
            "Point spacing of the plate away from the impact (mm).");
      entry("plate fine seed",
            d.plate_fine_seed,
            "Point spacing of the plate under the impact (mm); the coarse "
            "seed must be a whole multiple of it.");
      entry("fine width",
            d.fine_width,
            "Width of the fine region under the impact (mm), a multiple of "
            "the coarse seed.");
      entry("fine depth",
            d.fine_depth,
            "Depth of the fine region (mm), a multiple of the coarse seed.");
      entry("stream seed",
            d.stream_seed,
            "Point spacing l_seed of the stream (mm).");
      entry("initial gap",
            d.initial_gap,
            "Height of the stream's lowest point above the plate at the start "
            "(mm).");
    }


    void
    DepositionGeometry::parse_parameters(dealii::ParameterHandler &prm)
    {
      plate_width       = get_positive_double(prm, "plate width");
      plate_depth       = get_positive_double(prm, "plate depth");
      plate_coarse_seed = get_positive_double(prm, "plate coarse seed");
      plate_fine_seed   = get_positive_double(prm, "plate fine seed");
      fine_width        = get_positive_double(prm, "fine width");
      fine_depth        = get_positive_double(prm, "fine depth");
      stream_seed       = get_positive_double(prm, "stream seed");
      initial_gap       = prm.get_double("initial gap");
      require_parameter(initial_gap > 0.0,
                        "initial gap",
                        "= " + prm.get("initial gap") +
                          ": must be > 0 (the stream would start touching "
                          "or inside the plate)");
      const auto whole = [](const double a, const double b) {
        const double n = a / b;
        return n >= 1.0 - 1e-9 && std::abs(n - std::round(n)) < 1e-9;
      };
      require_parameter(whole(plate_coarse_seed, plate_fine_seed),
                        "plate coarse seed",
                        "must be a whole multiple of the plate fine seed");
      for (const auto &[name, length, limit] :
           {std::tuple<const char *, double, double>{"plate width",
                                                     plate_width,
                                                     0.0},
            {"plate depth", plate_depth, 0.0},
            {"fine width", fine_width, plate_width},
            {"fine depth", fine_depth, plate_depth}})
        {
          require_parameter(whole(length, plate_coarse_seed),
                            name,
                            "must be a whole multiple of the plate coarse "
                            "seed");
          require_parameter(limit == 0.0 || length <= limit + 1e-12,
                            name,
                            "must not exceed the plate's extent");
        }
    }


    unsigned int
    create_deposition_points(const DepositionGeometry &g,
                             const StreamCrossSection &stream,
                             remeshing::PointCloud    &cloud)
    {
      const auto add = [&](const double       x,
                           const double       y,
                           const unsigned int group,
                           std::uint8_t       tags) {
        if (x < 1e-12)
          tags |= symmetry;
        const unsigned int p = cloud.add_point(remeshing::Point2(x, y), tags);
        cloud.group[p]       = group;
      };

      // The plate: every point of the coarse grid, and the points of the
      // fine grid in the fine region that are not coarse points.
      const unsigned int ratio = static_cast<unsigned int>(
        std::round(g.plate_coarse_seed / g.plate_fine_seed));
      const unsigned int nx = static_cast<unsigned int>(
        std::round(g.plate_width / g.plate_fine_seed));
      const unsigned int ny = static_cast<unsigned int>(
        std::round(g.plate_depth / g.plate_fine_seed));
      const unsigned int fx =
        static_cast<unsigned int>(std::round(g.fine_width / g.plate_fine_seed));
      const unsigned int fy =
        static_cast<unsigned int>(std::round(g.fine_depth / g.plate_fine_seed));
      const unsigned int first = cloud.size();
      for (unsigned int j = 0; j <= ny; ++j)
        for (unsigned int i = 0; i <= nx; ++i)
          {
            const bool coarse = i % ratio == 0 && j % ratio == 0;
            const bool fine   = i <= fx && j <= fy;
            if (!coarse && !fine)
              continue;
            std::uint8_t tags = 0;
            if (j == ny)
              tags |= plate_bottom;
            if (i == nx)
              tags |= plate_side;
            add(i * g.plate_fine_seed,
                -static_cast<double>(j) * g.plate_fine_seed,
                remeshing::plate_group,
                tags);
          }
      const unsigned int n_plate = cloud.size() - first;

      // The stream: the half ellipse x^2 / a^2 + (y - y_c)^2 / b^2 <= 1,
      // x >= 0.
      const double a = 0.5 * stream.width, b = 0.5 * stream.height;
      const double y_c = g.initial_gap + b, h = g.stream_seed;
      // Arc points, equally spaced in arc length from the bottom to the top.
      const unsigned int  n_arc_samples = 20000;
      std::vector<double> length(n_arc_samples + 1, 0.0);
      const auto          point_on_arc = [&](const double t) {
        // t in [-pi/2, pi/2] from the bottom to the top.
        return remeshing::Point2(a * std::cos(t), y_c + b * std::sin(t));
      };
      for (unsigned int k = 1; k <= n_arc_samples; ++k)
        length[k] =
          length[k - 1] +
          point_on_arc(-M_PI / 2 + M_PI * k / n_arc_samples)
            .distance(point_on_arc(-M_PI / 2 + M_PI * (k - 1) / n_arc_samples));
      const unsigned int n_arc =
        std::max(2u, static_cast<unsigned int>(std::round(length.back() / h)));
      unsigned int sample = 0;
      for (unsigned int k = 0; k <= n_arc; ++k)
        {
          const double s = length.back() * k / n_arc;
          while (sample < n_arc_samples && length[sample + 1] < s)
            ++sample;
          const auto x =
            point_on_arc(-M_PI / 2 + M_PI * sample / n_arc_samples);
          add(k == 0 || k == n_arc ? 0.0 : x[0],
              x[1],
              remeshing::stream_group,
              0);
        }
      // Inner points: a square grid, half a seed away from the arc (in the
      // ellipse's scaled distance).
      for (unsigned int j = 1;; ++j)
        {
          const double y = g.initial_gap + j * h;
          if (y >= y_c + b - 0.5 * h)
            break;
          for (unsigned int i = 0;; ++i)
            {
              const double x = i * h;
              const double r =
                std::sqrt(x * x / (a * a) + (y - y_c) * (y - y_c) / (b * b));
              // Distance to the arc, to first order: (1 - r) / |grad r|.
              const double gx = x / (a * a * std::max(r, 1e-300));
              const double gy = (y - y_c) / (b * b * std::max(r, 1e-300));
              const double distance =
                (1.0 - r) / std::max(std::sqrt(gx * gx + gy * gy), 1e-300);
              if (r >= 1.0 || distance < 0.5 * h)
                {
                  if (x > a)
                    break;
                  continue;
                }
              add(x, y, remeshing::stream_group, 0);
            }
        }
      return n_plate;
    }
  } // namespace deposition
} // namespace surfin
