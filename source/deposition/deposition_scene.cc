#include <surfin/base/input_error.h>
#include <surfin/deposition/deposition_scene.h>

#include <algorithm>
#include <cmath>

namespace surfin
{
  namespace deposition
  {
    namespace
    {
      /// Tags of the one-element scene's points.
      enum OneElementTag : std::uint8_t
      {
        ground = 1u << 1
      };
    } // namespace


    void
    OneElementScene::declare_parameters(dealii::ParameterHandler &prm)
    {
      prm.enter_subsection("one element");
      prm.declare_entry("width",
                        "1.0",
                        dealii::Patterns::Double(),
                        "Length of the element's bottom edge (mm), on the "
                        "ground.");
      prm.declare_entry("height",
                        "1.0",
                        dealii::Patterns::Double(),
                        "Length of the element's left edge (mm), on the "
                        "symmetry line.");
      prm.declare_entry("initial temperature",
                        "1150",
                        dealii::Patterns::Double(),
                        "Initial temperature of the element (C); with the "
                        "default source the element peaks near 2000 C = "
                        "theta_mlt / 0.7, as in figure 5.2.");
      prm.declare_entry("heat source",
                        "50",
                        dealii::Patterns::Double(0.0),
                        "The volumetric heat source r_ext (W/mm^3) while "
                        "heating (figure 5.2: max(r_ext) = 50 W/mm^3).");
      prm.declare_entry("heating end time",
                        "100",
                        dealii::Patterns::Double(0.0),
                        "The source acts on 0 <= t < this time (ms); "
                        "figure 5.2 heats until t = 100 ms.");
      prm.leave_subsection();
    }


    void
    OneElementScene::parse_parameters(dealii::ParameterHandler &prm)
    {
      in_subsection(prm, "scene/one element", [&]() {
        width               = get_positive_double(prm, "width");
        height              = get_positive_double(prm, "height");
        initial_temperature = prm.get_double("initial temperature");
        heat_source         = prm.get_double("heat source");
        heating_end_time    = prm.get_double("heating end time");
      });
    }


    void
    OneElementScene::create_points(remeshing::PointCloud &cloud) const
    {
      cloud.add_point({0.0, 0.0}, ground | symmetry);
      cloud.add_point({width, 0.0}, ground);
      cloud.add_point({0.0, height}, symmetry);
      // Baseplate material (and its heat loss coefficients).
      cloud.group.assign(cloud.size(), remeshing::plate_group);
      cloud.temperature.assign(cloud.size(), initial_temperature);
    }


    FieldCondition
    OneElementScene::condition(const std::uint8_t tags) const
    {
      FieldCondition condition;
      condition.fixed[0] = tags & symmetry;
      condition.fixed[1] = tags & ground;
      return condition;
    }


    materials::PartState
    OneElementScene::part(const remeshing::ElementGroup) const
    {
      return {materials::PartState::InitialPhase::solid, initial_temperature};
    }


    bool
    OneElementScene::loses_heat(const std::uint8_t tags_a,
                                const std::uint8_t tags_b) const
    {
      // The hypotenuse: not both ends on the ground or on the symmetry line.
      return !(tags_a & tags_b & (ground | symmetry));
    }


    double
    OneElementScene::external_heat_source(const double start,
                                          const double end) const
    {
      const double heated = std::clamp(heating_end_time, start, end) - start;
      return heat_source * heated / (end - start);
    }


    void
    EllipticalStreamScene::declare_parameters(dealii::ParameterHandler &prm)
    {
      prm.enter_subsection("process");
      ProcessParameters::declare_parameters(prm);
      prm.leave_subsection();
      prm.enter_subsection("geometry");
      DepositionGeometry::declare_parameters(prm);
      prm.leave_subsection();
      prm.enter_subsection("temperatures");
      prm.declare_entry("plate",
                        "25",
                        dealii::Patterns::Double(),
                        "Initial temperature of the baseplate (C), also the "
                        "temperature of the heat sink at its bottom (Table "
                        "5.2).");
      prm.declare_entry("stream",
                        "1738",
                        dealii::Patterns::Double(),
                        "Initial temperature of the stream (C, Table 5.2).");
      prm.leave_subsection();
    }


    void
    EllipticalStreamScene::parse_parameters(dealii::ParameterHandler &prm)
    {
      in_subsection(prm, "scene/process", [&]() {
        process.parse_parameters(prm);
      });
      in_subsection(prm, "scene/geometry", [&]() {
        geometry.parse_parameters(prm);
      });
      in_subsection(prm, "scene/temperatures", [&]() {
        plate_temperature  = prm.get_double("plate");
        stream_temperature = prm.get_double("stream");
      });
      // The stream's cross section (5.50) follows from the melt's density.
      in_subsection(prm, "material/melt", [&]() {
        melt_density = prm.get_double("density");
      });
      // Fewer than 4 elements across the stream cannot carry its flow.
      const StreamCrossSection stream =
        stream_cross_section(process, melt_density);
      require_parameter(
        geometry.stream_seed <= stream.width / 4.0,
        "scene/geometry/stream seed",
        "is " + dealii::Patterns::Tools::to_string(geometry.stream_seed) +
          " mm, but the process parameters give a stream "
          "width d_b = " +
          dealii::Patterns::Tools::to_string(stream.width) +
          " mm, which needs a seed of at most d_b / 4 (4 "
          "elements across)");
    }


    void
    EllipticalStreamScene::create_points(remeshing::PointCloud &cloud) const
    {
      const unsigned int n_plate =
        create_deposition_points(geometry,
                                 stream_cross_section(process, melt_density),
                                 cloud);
      cloud.temperature.assign(cloud.size(), stream_temperature);
      std::fill_n(cloud.temperature.begin(), n_plate, plate_temperature);
      for (unsigned int p = n_plate; p < cloud.size(); ++p)
        cloud.velocity[p][1] = -process.beam_velocity;
    }


    FieldCondition
    EllipticalStreamScene::condition(const std::uint8_t tags) const
    {
      FieldCondition condition;
      if (tags & plate_bottom)
        {
          condition.fixed       = {{true, true, true}};
          condition.temperature = plate_temperature;
        }
      condition.fixed[0] = condition.fixed[0] || (tags & symmetry);
      return condition;
    }


    materials::PartState
    EllipticalStreamScene::part(const remeshing::ElementGroup group) const
    {
      // The connection zone is stream material (Algorithm 3, line 4).
      if (group == remeshing::ElementGroup::plate)
        return {materials::PartState::InitialPhase::solid, plate_temperature};
      return {materials::PartState::InitialPhase::melt, stream_temperature};
    }


    bool
    EllipticalStreamScene::loses_heat(const std::uint8_t tags_a,
                                      const std::uint8_t tags_b) const
    {
      return !(tags_a & tags_b & (symmetry | plate_bottom | plate_side));
    }


    namespace
    {
      /// Tag of the gravity current's floor points.
      constexpr std::uint8_t floor_tag = 1u << 1;

      /// The number of seeds in @p length; an InputError naming
      /// @p parameter unless it is a whole number.
      unsigned int
      whole_seeds(const double length, const double seed, const char *name)
      {
        const double n = length / seed;
        require_parameter(std::abs(n - std::round(n)) < 1e-9 * n && n >= 1.0,
                          name,
                          "= " + dealii::Patterns::Tools::to_string(length) +
                            " must be a whole multiple of the seed " +
                            dealii::Patterns::Tools::to_string(seed));
        return static_cast<unsigned int>(std::round(n));
      }
    } // namespace


    void
    GravityCurrentScene::declare_parameters(dealii::ParameterHandler &prm)
    {
      prm.enter_subsection("gravity current");
      prm.declare_entry("half width",
                        "1.0",
                        dealii::Patterns::Double(),
                        "Initial half width of the melt rectangle (mm), "
                        "right of the symmetry line; a multiple of the seed.");
      prm.declare_entry("height",
                        "0.5",
                        dealii::Patterns::Double(),
                        "Initial height of the melt rectangle (mm), "
                        "including the connection layer; a multiple of the "
                        "seed.");
      prm.declare_entry("seed",
                        "0.05",
                        dealii::Patterns::Double(),
                        "Point spacing of melt and floor (mm); also set "
                        "'remeshing/connection zone/gap height' to it.");
      prm.declare_entry("floor length",
                        "4.0",
                        dealii::Patterns::Double(),
                        "Length of the rigid floor (mm), beyond the front's "
                        "run-out; a multiple of the seed.");
      prm.declare_entry("temperature",
                        "1800",
                        dealii::Patterns::Double(),
                        "Temperature of melt and floor (C), above the melt "
                        "range, so that the melt fraction is 1.");
      prm.leave_subsection();
    }


    void
    GravityCurrentScene::parse_parameters(dealii::ParameterHandler &prm)
    {
      in_subsection(prm, "scene/gravity current", [&]() {
        seed                   = get_positive_double(prm, "seed");
        half_width             = get_positive_double(prm, "half width");
        height                 = get_positive_double(prm, "height");
        floor_length           = get_positive_double(prm, "floor length");
        temperature            = prm.get_double("temperature");
        const unsigned int n_x = whole_seeds(half_width, seed, "half width");
        require_parameter(whole_seeds(height, seed, "height") >= 2,
                          "height",
                          "must be at least two seeds");
        require_parameter(whole_seeds(floor_length, seed, "floor length") > n_x,
                          "floor length",
                          "must exceed the half width");
      });
    }


    void
    GravityCurrentScene::create_points(remeshing::PointCloud &cloud) const
    {
      const unsigned int n_floor = whole_seeds(floor_length, seed, "");
      const unsigned int n_x     = whole_seeds(half_width, seed, "");
      const unsigned int n_y     = whole_seeds(height, seed, "");
      for (const double y : {-seed, 0.0})
        for (unsigned int i = 0; i <= n_floor; ++i)
          cloud.add_point({i * seed, y}, floor_tag | (i == 0 ? symmetry : 0));
      cloud.group.assign(cloud.size(), remeshing::plate_group);
      for (unsigned int j = 1; j <= n_y; ++j)
        for (unsigned int i = 0; i <= n_x; ++i)
          {
            cloud.add_point({i * seed, j * seed}, i == 0 ? symmetry : 0);
            cloud.group.back() = remeshing::stream_group;
          }
      cloud.temperature.assign(cloud.size(), temperature);
    }


    FieldCondition
    GravityCurrentScene::condition(const std::uint8_t tags) const
    {
      FieldCondition condition;
      if (tags & floor_tag)
        {
          condition.fixed       = {{true, true, true}};
          condition.temperature = temperature;
        }
      condition.fixed[0] = condition.fixed[0] || (tags & symmetry);
      return condition;
    }


    materials::PartState
    GravityCurrentScene::part(const remeshing::ElementGroup) const
    {
      // The floor is fixed: its material does not matter; melt like the
      // rest, so that nothing transforms.
      return {materials::PartState::InitialPhase::melt, temperature};
    }


    void
    declare_scene_parameters(dealii::ParameterHandler &prm)
    {
      prm.enter_subsection("scene");
      prm.declare_entry("type",
                        "elliptical stream",
                        dealii::Patterns::Selection(
                          "one element|elliptical stream|gravity current"),
                        "The scene: the one-element example of figure 5.2, "
                        "the elliptical stream on the baseplate of 5.3.4, or "
                        "a viscous gravity current on a rigid floor (a check "
                        "of the flow against Huppert's similarity "
                        "solution).");
      OneElementScene::declare_parameters(prm);
      EllipticalStreamScene::declare_parameters(prm);
      GravityCurrentScene::declare_parameters(prm);
      prm.leave_subsection();
    }


    std::unique_ptr<DepositionScene>
    create_scene(dealii::ParameterHandler &prm)
    {
      std::unique_ptr<DepositionScene> scene;
      in_subsection(prm, "scene", [&]() {
        if (prm.get("type") == "one element")
          scene = std::make_unique<OneElementScene>();
        else if (prm.get("type") == "gravity current")
          scene = std::make_unique<GravityCurrentScene>();
        else
          scene = std::make_unique<EllipticalStreamScene>();
      });
      scene->parse_parameters(prm);
      return scene;
    }
  } // namespace deposition
} // namespace surfin
