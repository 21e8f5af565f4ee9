#pragma once

#include <deal.II/base/parameter_handler.h>
#include <deal.II/lac/full_matrix.h>
#include <deal.II/lac/vector.h>

#include <surfin/contact/contact_domain_element.h>
#include <surfin/remeshing/contact_mesh.h>
#include <surfin/solid/element_kernel.h>

#include <array>
#include <functional>
#include <vector>

namespace surfin
{
  namespace solid
  {
    /// The .prm subsection "contact".
    struct ContactParameters
    {
      bool   enable               = false;
      double alpha_stab           = 0.01;
      double friction_coefficient = 0.0;
      /// Newton iterations after which the active set is kept as it is,
      /// so that an element at the edge of the contact zone cannot switch
      /// forever.
      unsigned int freeze_active_set_after = 10;
      /// How often a step that converged on a frozen active set which its
      /// converged state contradicts releases the set and iterates on.
      unsigned int active_set_releases = 2;
      /// Whether the statuses of a step's first Newton iteration come from
      /// the prediction (4.47) instead of the effective gaps at its start,
      /// and whether it extrapolates the tractions too.
      bool                             predict_gaps      = true;
      bool                             predict_tractions = true;
      remeshing::ContactMeshParameters mesh;

      /// Declares subsection "contact" with subsection "contact mesh".
      static void
      declare_parameters(dealii::ParameterHandler &prm);
      void
      parse_parameters(dealii::ParameterHandler &prm);
    };

    /// The contact state of a converged step.
    struct ContactStatistics
    {
      unsigned int n_elements = 0;
      unsigned int n_active   = 0;
      /// Active elements whose base side and opposite node belong to one
      /// body (self-contact, 4.3.5).
      unsigned int n_active_self_contact = 0;
      /// Elements whose converged status differs from their status in the
      /// step's first Newton iteration (predicted, or indicated at its
      /// start): how often the Newton iterations had to correct the set.
      unsigned int n_corrected = 0;
      /// Smallest and largest contact pressure -lambda_N of the active
      /// elements (0 without any).
      double min_pressure = 0.0;
      double max_pressure = 0.0;
    };

    /**
     * The contact domain elements of one step (section 4.2): the element
     * family that joins the bulk cells in the assembly. Built from the bulk
     * mesh on B_n of the step (the contact mesh of section 4.3.4), each
     * element couples the points of its triangle a, b, c and the third
     * corner e of the base side's bulk cell, whose stress enters the
     * multipliers (4.39), (4.40). The active set of section 4.2.5 follows the
     * effective gaps (4.46) at every assembly.
     */
    class ContactFamily
    {
    public:
      /// @p E_min is the smallest Young's modulus of the bodies (4.41).
      ContactFamily(const ContactParameters &parameters, const double E_min);

      /**
       * The contact mesh and its elements on the placements @p X of the
       * bulk mesh @p bulk with the bodies @p body; returns whether the
       * couplings (the points of each element) changed. Throws StepFailure
       * when the contact mesh generation fails.
       */
      bool
      rebuild(const std::vector<remeshing::Point2> &X,
              const remeshing::Mesh                &bulk,
              const std::vector<unsigned int>      &body);

      /// Triangles whose point couplings cover those of every element
      /// (a, b, c and a, c, e; a, b, e is the bulk cell), for the sparsity
      /// pattern.
      std::vector<std::array<unsigned int, 3>>
      coupling_triangles() const;

      /// The unknowns of a point: incremental displacement and phi.
      using PointValues =
        std::function<void(unsigned int, dealii::Tensor<1, 2> &, double &)>;

      /**
       * Local residual and tangent of element k on its points (a, b, c,
       * e), @p n_components unknowns each (2: u; 3: u, phi), point by
       * point; @p history is the first quadrature point's history of the
       * base cell. Updates the element's status from its effective gaps
       * unless the active set is frozen.
       */
      void
      assemble(const unsigned int           k,
               const ElementKernel         &kernel,
               const QuadratureHistory     &history,
               const PointValues           &values,
               const unsigned int           n_components,
               std::array<unsigned int, 4> &points,
               dealii::Vector<double>      &residual,
               dealii::FullMatrix<double>  *tangent);

      /// Forget the statuses (a new step starts from the indicators).
      void
      start_step();

      /// The kernel and the history of a bulk cell.
      using CellKernel = std::function<const ElementKernel &(unsigned int)>;
      using CellHistory =
        std::function<const QuadratureHistory &(unsigned int)>;
      /// The velocity of a point at t_n.
      using PointVelocity = std::function<dealii::Tensor<1, 2>(unsigned int)>;

      /**
       * The statuses of the first Newton iteration of a step of length
       * @p dt by the prediction (4.47) (does nothing unless predict_gaps):
       * the effective gaps at t_n (@p start: the
       * unknowns of a point at t_n), extrapolated by their change over the
       * last step, which the element takes at the placements moved back by
       * dt v_n (@p velocity of a point) with the base cell's stress minus dt
       * times the mean @p stress_rate of its corners (per point, see
       * PointCloud::stress_rate; not without predict_tractions). Velocity and
       * stress rate are the last step's changes over dt_n, so for effective
       * gaps linear in the placements and the stress this is (4.47) with its
       * factor dt / dt_n exactly; otherwise the change is evaluated over
       * (dt / dt_n) of the last step instead of all of it (the same for equal
       * steps, where the placements are X_{n-1}), which agrees to first
       * order. The first
       * assembly keeps these statuses; later ones follow the indicators again.
       * Call after start_step().
       */
      void
      predict_statuses(
        const CellKernel                                 &kernel_of,
        const CellHistory                                &history_of,
        const PointValues                                &start,
        const PointVelocity                              &velocity,
        const std::vector<dealii::SymmetricTensor<2, 2>> &stress_rate,
        const double                                      dt);
      /// Keep the statuses from now on (see freeze_active_set_after).
      void
      freeze_active_set()
      {
        frozen = true;
      }
      /// Let the statuses follow the indicators again.
      void
      release_active_set()
      {
        frozen = false;
      }
      bool
      active_set_frozen() const
      {
        return frozen;
      }
      /// The elements whose status the indicators (4.46) at the last
      /// assembly contradict by more than 1 % of the largest effective
      /// normal gap: an active element in tension, an open one that
      /// penetrates, stick beyond the slip limit or slip inside it.
      unsigned int
      n_contradicted_statuses() const;
      /// Whether a status changed since the last call of this function.
      bool
      active_set_changed();

      unsigned int
      n_elements() const
      {
        return mesh.cells.size();
      }
      unsigned int
      n_active() const;
      /// Counts and pressures at the last assembly.
      ContactStatistics
      statistics() const;
      /// The contact mesh of the step.
      const remeshing::ContactMesh &
      contact_mesh() const
      {
        return mesh;
      }
      /// Gaps and multipliers of element k at its last assembly.
      const contact::ContactQuantities &
      quantities(const unsigned int k) const
      {
        return last_quantities[k];
      }
      contact::ContactStatus
      status(const unsigned int k) const
      {
        return statuses[k];
      }

    private:
      ContactParameters                          parameters;
      double                                     E_min;
      std::vector<remeshing::Point2>             X;
      std::vector<std::array<unsigned int, 3>>   base_cells;
      remeshing::ContactMesh                     mesh;
      std::vector<contact::ContactDomainElement> elements;
      std::vector<contact::ContactStatus>        statuses;
      /// Whether element k joins a body to itself.
      std::vector<bool> self_contact;
      /// The direction of the sliding traction, +1 or -1, fixed with the
      /// status.
      std::vector<double>                     slip_directions;
      std::vector<contact::ContactQuantities> last_quantities;
      /// Whether element k has not been assembled in this step yet, and its
      /// status at that first assembly.
      std::vector<bool>                   first_assembly;
      std::vector<contact::ContactStatus> initial_statuses;
      /// Whether the statuses of the first assembly were predicted.
      bool predicted = false;
      bool frozen    = false;
      bool changed   = false;
    };

    /// The derivatives of a cell's stress with respect to the unknowns of
    /// its corners: d_sigma[corner][component].
    using CornerStressDerivatives =
      std::array<std::array<dealii::SymmetricTensor<2, 2>, 3>, 3>;

    /**
     * The stress that a contact element takes from its base cell ((4.39),
     * (4.40)): ElementKernel::centre_stress of the bulk cell with the
     * points @p corners (placements @p X on B_n, unknowns from @p values),
     * and its derivatives into @p d_sigma if given.
     */
    dealii::SymmetricTensor<2, 2>
    base_cell_stress(const ElementKernel                  &kernel,
                     const QuadratureHistory              &history,
                     const std::vector<remeshing::Point2> &X,
                     const std::array<unsigned int, 3>    &corners,
                     const ContactFamily::PointValues     &values,
                     CornerStressDerivatives              *d_sigma = nullptr);
  } // namespace solid
} // namespace surfin
