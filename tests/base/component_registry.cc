// base::ComponentRegistry, the choice of components by name (the scenes of
// the PFEM applications): registration, the documented selection in
// alphabetical order, the default, and the errors for a name registered
// twice, a second default, an unknown name and an empty registry.
#include <surfin/base/component_registry.h>

#include <iostream>

namespace
{
  struct Shape
  {
    virtual ~Shape() = default;
    virtual double
    area() const = 0;
  };

  struct UnitSquare : Shape
  {
    static void
    declare_parameters(dealii::ParameterHandler &prm)
    {
      prm.declare_entry("square side", "1", dealii::Patterns::Double(0));
    }
    double
    area() const override
    {
      return 1.0;
    }
  };

  struct HalfSquare : Shape
  {
    static void
    declare_parameters(dealii::ParameterHandler &)
    {
    }
    double
    area() const override
    {
      return 0.5;
    }
  };

  surfin::base::ComponentRegistry<Shape> &
  shapes()
  {
    static surfin::base::ComponentRegistry<Shape> registry;
    return registry;
  }

  // Registered at program start, the way the scenes register themselves.
  const surfin::base::Registration<UnitSquare, &shapes>
    square("square", "the unit square.");
  const surfin::base::Registration<HalfSquare, &shapes>
    triangle("half square", "a triangle, half of it.", true);
} // namespace


int
main()
{
  std::cout << "selection: " << shapes().selection() << std::endl
            << "default: " << shapes().default_choice() << std::endl
            << "documentation: " << shapes().documentation() << std::endl;

  dealii::ParameterHandler prm;
  shapes().declare_choice(prm, "shape", "The shape.", "the shapes");
  shapes().declare_parameters(prm);
  prm.parse_input_from_string("set shape = square\nset square side = 2");
  std::cout << "chosen: " << prm.get("shape") << ", area "
            << shapes().create(prm.get("shape"))->area()
            << ", its parameter declared: " << prm.get("square side")
            << std::endl;

  const auto error = [](const auto &action) {
    try
      {
        action();
      }
    catch (const std::logic_error &e)
      {
        std::cout << "error: " << e.what() << std::endl;
      }
  };
  error([] { shapes().add("square", {"again", nullptr, nullptr}); });
  error([] { shapes().add("disc", {"round", nullptr, nullptr}, true); });
  error([] { shapes().create("circle"); });
  error([] {
    dealii::ParameterHandler               empty_prm;
    surfin::base::ComponentRegistry<Shape> empty;
    empty.declare_choice(empty_prm, "shape", "The shape.", "the shapes");
  });
}
