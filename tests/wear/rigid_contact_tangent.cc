// The contact traction's derivative d t / d x of RigidSurfaceContact against
// central finite differences, on a sinusoidal tool (curved: the closest point
// and the normal move with x) in 2d and 3d, for a sticking, a slipping and an
// open point, and for the Coulomb and combined friction laws. For the slipping
// point also stick_step(): along an update that reverses the slip, the step
// it returns lands the point inside the stick cone; along one that continues
// the slip there is none.
#include <deal.II/base/parameter_handler.h>

#include <surfin/wear/rigid_surface_contact.h>

#include <cmath>
#include <fstream>
#include <iomanip>

using namespace surfin;

template <int dim>
void
check(std::ostream                 &out,
      const materials::FrictionLaw &friction,
      const double                  angle)
{
  wear::ToolSurfaceParameters parameters;
  parameters.sliding_angle = angle;
  const wear::ToolSurface<dim>         tool(parameters, 0.01, 0.005);
  const wear::RigidSurfaceContact<dim> contact(tool, friction, 1e7, 1e7);

  struct Case
  {
    const char *name;
    double      dy, slip;
  };
  // Penetration dy (mm) below the surface and the tangential motion since
  // the last increment (mm).
  for (const Case c : {Case{"stick", -2e-6, 1e-7},
                       Case{"slip", -2e-6, 5e-5},
                       Case{"open", 1e-5, 0.0}})
    {
      dealii::Point<dim> x;
      x[0] = 0.031;
      if (dim == 3)
        x[dim - 1] = 0.017;
      typename wear::ToolSurface<dim>::SurfacePoint xi;
      xi[0] = x[0];
      if (dim == 3)
        xi[dim - 2] = x[dim - 1];
      x[1] = tool.height(xi) + c.dy;
      wear::ContactPointHistory<dim> old;
      old.position = x;
      old.position[0] -= c.slip;
      old.multiplier             = 5.0;
      old.tangential_traction[0] = -1.0;

      const auto   response = contact.evaluate(x, old);
      double       error = 0.0, scale = 1e-300;
      const double h = 1e-9;
      for (unsigned int j = 0; j < dim; ++j)
        {
          dealii::Point<dim> xp = x, xm = x;
          xp[j] += h;
          xm[j] -= h;
          const auto tp = contact.evaluate(xp, old).traction;
          const auto tm = contact.evaluate(xm, old).traction;
          for (unsigned int i = 0; i < dim; ++i)
            {
              const double fd = (tp[i] - tm[i]) / (2 * h);
              error =
                std::max(error,
                         std::abs(fd - response.traction_derivative[i][j]));
              scale = std::max(scale, std::abs(fd));
            }
        }
      out << dim << "d, angle " << angle << ", " << c.name
          << ": active = " << response.active
          << ", slipping = " << response.slipping
          << ", tangent matches finite differences (rel. 1e-5): "
          << (error <= 1e-5 * scale + 1e-12 ? "yes" : "no") << '\n';
      if (response.slipping)
        {
          dealii::Tensor<1, dim> back;
          back[0]        = -2.0 * c.slip;
          const double s = contact.stick_step(response, old, x, back);
          const dealii::Point<dim> landed = x + s * back;
          dealii::Tensor<1, dim>   onward;
          onward[0] = c.slip;
          out << "  stick step along a reversing update: "
              << std::setprecision(4) << s << ", there sticking: "
              << (contact.evaluate(landed, old).slipping ? "no" : "yes")
              << "; along a continuing update: "
              << (std::isinf(contact.stick_step(response, old, x, onward))
                    ? "none"
                    : "found")
              << '\n';
        }
    }
}

int
main()
{
  std::ofstream          out("output");
  materials::FrictionLaw coulomb;
  coulomb.coefficient = 0.15;
  materials::FrictionLaw combined;
  combined.type                 = materials::FrictionLaw::Type::combined;
  combined.coefficient          = 0.15;
  combined.friction_factor      = 0.34;
  combined.shear_yield_strength = 400 / std::sqrt(3.0);
  out << "Coulomb\n";
  check<2>(out, coulomb, 0.0);
  check<3>(out, coulomb, 30.0);
  out << "combined\n";
  check<2>(out, combined, 0.0);
  check<3>(out, combined, 60.0);
}
