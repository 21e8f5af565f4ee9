#include <surfin/base/input_error.h>
#include <surfin/materials/neo_hooke.h>

namespace surfin
{
  namespace materials
  {
    NeoHooke::NeoHooke(const double bulk_modulus, const double shear_modulus)
        : lambda_(bulk_modulus - 2.0 * shear_modulus / 3.0)
        , mu_(shear_modulus)
    {
    }


    void
    ElasticModuli::declare_parameters(dealii::ParameterHandler &prm)
    {
      prm.declare_entry("bulk modulus",
                        "1e5",
                        dealii::Patterns::Double(),
                        "Compression modulus K of the elastic law ((4.26), "
                        "(4.61) or (3.24)), in the stress unit of the scene "
                        "(MPa). Must be > 0.");
      prm.declare_entry("shear modulus",
                        "2",
                        dealii::Patterns::Double(),
                        "Shear modulus G = mu of the elastic law (MPa). "
                        "Must be > 0.");
    }


    void
    ElasticModuli::parse_parameters(dealii::ParameterHandler &prm)
    {
      bulk_modulus  = prm.get_double("bulk modulus");
      shear_modulus = prm.get_double("shear modulus");
      require_parameter(bulk_modulus > 0, "bulk modulus", "must be > 0");
      require_parameter(shear_modulus > 0, "shear modulus", "must be > 0");
    }
  } // namespace materials
} // namespace surfin
