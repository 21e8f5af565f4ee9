#include <surfin/base/input_error.h>
#include <surfin/deposition/deposition_scene.h>

#include <algorithm>
#include <cmath>

namespace surfin
{
  namespace deposition
  {
    /**
     * The reference case of thesis 5.3.4: the half model of figure 5.4 (a
     * baseplate section and the elliptical stream cross section of the
     * process, (5.47)-(5.50)), the plate bottom fixed and held at the
     * ambient temperature (a heat sink), u_x = 0 on the symmetry line; the
     * stream starts molten at its temperature with the impact velocity.
     * Heat is lost on the free surfaces (not on the symmetry line, the plate
     * bottom or the cut side of the plate).
     */
    class EllipticalStreamScene : public DepositionScene
    {
    public:
      /// Declares subsections "process", "geometry" and "temperatures".
      static void
      declare_parameters(dealii::ParameterHandler &prm);
      void
      parse_parameters(dealii::ParameterHandler &prm) override;

      void
      create_points(remeshing::PointCloud &cloud) const override;
      FieldCondition
      condition(const std::uint8_t tags) const override;
      materials::PartState
      part(const remeshing::ElementGroup group) const override;
      bool
      loses_heat(const std::uint8_t tags_a,
                 const std::uint8_t tags_b) const override;
      double
      external_heat_source(const double, const double) const override
      {
        return 0.0;
      }
      bool
      has_connection_zone() const override
      {
        return true;
      }

    private:
      ProcessParameters  process;
      DepositionGeometry geometry;
      double             melt_density       = 6.8e-3;
      double             plate_temperature  = 25.0;
      double             stream_temperature = 1738.0;
    };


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
      const SceneRegistration<EllipticalStreamScene> registration(
        "elliptical stream",
        "the elliptical stream on the baseplate of 5.3.4 (subsections "
        "\"scene/process\", \"scene/geometry\", \"scene/temperatures\").",
        true);
    } // namespace
  }   // namespace deposition
} // namespace surfin
