#pragma once

#include <deal.II/base/point.h>
#include <deal.II/base/tensor.h>

#include <surfin/materials/friction_law.h>
#include <surfin/wear/tool_surface.h>

namespace surfin
{
  namespace wear
  {
    /// What a contact point of the sheet remembers from the last accepted
    /// increment.
    template <int dim>
    struct ContactPointHistory
    {
      /// Its position x_n.
      dealii::Point<dim> position;
      /// The tangential traction t_T,n on the sheet.
      dealii::Tensor<1, dim> tangential_traction;
      /// The augmented-Lagrangian multiplier of the pressure.
      double multiplier = 0.0;
    };

    /// The response of one contact point at its current position.
    template <int dim>
    struct ContactPointResponse
    {
      /// Traction on the sheet (per reference area of the sheet) and its
      /// derivative d t / d x.
      dealii::Tensor<1, dim> traction;
      dealii::Tensor<2, dim> traction_derivative;
      /// Pressure p >= 0 and normal gap g (> 0 open, < 0 penetration).
      double pressure = 0.0;
      double gap      = 0.0;
      /// Tangential traction, and the tangential slip since x_n.
      dealii::Tensor<1, dim> tangential_traction;
      dealii::Tensor<1, dim> slip;
      /// The closest point on the tool and its unit normal (towards the
      /// sheet).
      typename ToolSurface<dim>::SurfacePoint surface_point;
      dealii::Tensor<1, dim>                  normal;
      bool                                    active   = false;
      bool                                    slipping = false;
    };

    /**
     * Frictional contact of a sheet point with the rigid tool surface: the
     * normal gap to the closest point of y = h(xi) (a Newton projection, so
     * normals are exact for the C1 surface), the pressure of an augmented
     * Lagrangian p = max(0, lambda - eps_N g) (the multiplier lambda is
     * updated by Uzawa iterations outside), and the tangential traction by
     * a penalty stick predictor and the return map onto the slip limit of
     * the friction law:
     *   t_T^trial = P (t_T,n - eps_T (x - x_n)),  P = I - n (x) n,
     *   t_T = t_T^trial if |t_T^trial| <= limit(p), else limit t^/|t^|.
     * The derivative d t / d x is exact: forward-mode automatic
     * differentiation (Sacado) through all of it, with the closest point
     * differentiated by the implicit function theorem (tests/wear/
     * rigid_contact_tangent checks it against finite differences).
     */
    template <int dim>
    class RigidSurfaceContact
    {
    public:
      RigidSurfaceContact(const ToolSurface<dim>       &surface,
                          const materials::FrictionLaw &friction,
                          const double                  normal_penalty,
                          const double                  tangential_penalty);

      ContactPointResponse<dim>
      evaluate(const dealii::Point<dim>       &x,
               const ContactPointHistory<dim> &old) const;

      /**
       * Where a slipping point would stick along a Newton update: its trial
       * traction moves linearly with the update @p dx of the point at @p x,
       * t^trial(s) = P (t_T,n - eps_T (x + s dx - x_n)) for the step s. If
       * that line passes through the stick cone |t^trial| <= limit(p),
       * returns the step s > 0 at which it comes closest to the cone's axis;
       * else infinity. A full step would cross the cone, which is only
       * limit / eps_T wide (nanometres), and reverse the point's slip.
       */
      double
      stick_step(const ContactPointResponse<dim> &response,
                 const ContactPointHistory<dim>  &old,
                 const dealii::Point<dim>        &x,
                 const dealii::Tensor<1, dim>    &dx) const;

      /// The closest point of the surface to @p x (Newton from the
      /// vertical projection). Throws std::runtime_error if it does not
      /// converge.
      typename ToolSurface<dim>::SurfacePoint
      closest_point(const dealii::Point<dim> &x) const;

      double
      normal_penalty() const
      {
        return eps_N;
      }

    private:
      const ToolSurface<dim>       &surface;
      const materials::FrictionLaw &friction;
      double                        eps_N, eps_T;
    };
  } // namespace wear
} // namespace surfin
