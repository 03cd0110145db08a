#include <gmpm/solvers/flexible_gmres.h>
#include <gmpm/solvers/incomplete_lu.h>
#include <gmpm/solvers/multigrid.h>
#include <gmpm/solvers/newton_krylov.h>
#include <gmpm/solvers/probed_jacobian.h>
#include <gmpm/solvers/weighted_jacobi.h>

#include <deal.II/base/exceptions.h>
#include <deal.II/base/mpi.h>

#include <Epetra_Map.h>
#include <Epetra_MpiComm.h>
#include <Epetra_Operator.h>
#include <Epetra_Vector.h>
#include <NOX.H>
#include <NOX_Epetra_Group.H>
#include <NOX_Epetra_Interface_Jacobian.H>
#include <NOX_Epetra_Interface_Preconditioner.H>
#include <NOX_Epetra_Interface_Required.H>
#include <NOX_Epetra_Vector.H>
#include <NOX_StatusTest_Combo.H>
#include <NOX_StatusTest_FiniteValue.H>
#include <NOX_StatusTest_MaxIters.H>
#include <NOX_StatusTest_NormF.H>
#include <Teuchos_ParameterList.hpp>
#include <Teuchos_RCP.hpp>
#include <algorithm>
#include <cmath>
#include <exception>
#include <iomanip>
#include <map>
#include <sstream>

namespace gmpm
{
  namespace solvers
  {
    struct PreconditionerState::Data
    {
      bool         valid  = false;
      unsigned int builds = 0;
      /** Weighted Jacobi: the probed diagonal (115). */
      std::vector<double> diagonal;
      /** Multilevel: the rows of the diagonal alone (nodes a wall holds),
       *  which the coarse levels do not correct, and the coarse levels. */
      std::vector<bool>             fixed;
      std::unique_ptr<CoarseLevels> coarse;
      /** Multigrid: the probed Jacobian and the hierarchy built on it
       *  (with contact coupling by iterate, on the Jacobian composed from
       *  the probed uncorrected one at the Newton iterate). */
      std::unique_ptr<ProbedJacobian>  jacobian;
      std::unique_ptr<ProbedJacobian>  composed;
      std::unique_ptr<Epetra_Operator> multigrid;
      /** GMRES iterations of the last linear solve (-1 before the first),
       *  which decides whether a composed Jacobian is kept. */
      int last_linear_iterations = -1;
      /** Jacobians composed by iterate so far. */
      unsigned int compositions = 0;
      /** The location_key() of each unknown the state was built for,
       *  sorted, with its index then. */
      std::vector<std::pair<std::int64_t, int>> built_keys;
      /** Per unknown of the current system: its index at the build, or -1
       *  for an unknown the footprints did not have then; empty if the
       *  unknowns are those of the build. */
      std::vector<int> built_index;
      /** Weighted Jacobi: the probed diagonal carried over to the current
       *  unknowns (the lumped mass where an unknown is new). */
      std::vector<double> current_diagonal;
      /** The location_key() of each unknown at the last match_unknowns(),
       *  in the order of that system, if there was one since the build. */
      std::vector<std::int64_t> matched_keys;
      bool                      matched = false;

      /** Record the unknowns of @p system as those of the build. */
      void
      record_unknowns(const NonlinearSystem &system)
      {
        const NonlinearSystem::Lattice lattice = system.lattice();
        built_keys.resize(system.n_local_unknowns());
        for (unsigned int i = 0; i < built_keys.size(); ++i)
          built_keys[i] = {location_key(system.location(i), lattice), int(i)};
        std::sort(built_keys.begin(), built_keys.end());
        built_index.clear();
        matched          = false;
        current_diagonal = diagonal;
      }

      /** Carry the state over to the unknowns of @p system. */
      void
      match_unknowns(const NonlinearSystem &system)
      {
        const NonlinearSystem::Lattice lattice = system.lattice();
        const unsigned int             n       = system.n_local_unknowns();
        std::vector<std::int64_t>      keys(n);
        for (unsigned int i = 0; i < n; ++i)
          keys[i] = location_key(system.location(i), lattice);
        // The unknowns change every few steps of a moving grain: in
        // between, the last match holds.
        if (matched && keys == matched_keys)
          return;
        matched      = true;
        matched_keys = std::move(keys);
        built_index.assign(n, -1);
        bool same = n == built_keys.size();
        for (unsigned int i = 0; i < n; ++i)
          {
            const auto it =
              std::lower_bound(built_keys.begin(),
                               built_keys.end(),
                               std::make_pair(matched_keys[i], -1));
            if (it != built_keys.end() && it->first == matched_keys[i])
              built_index[i] = it->second;
            same = same && built_index[i] == int(i);
          }
        if (same)
          built_index.clear();
        current_diagonal.resize(diagonal.empty() ? 0 : n);
        for (unsigned int i = 0; i < current_diagonal.size(); ++i)
          current_diagonal[i] =
            built_index.empty() ? diagonal[i] :
            built_index[i] >= 0 ? diagonal[built_index[i]] :
                                  system.fallback_diagonal(i);
      }

      /** The Jacobian the multigrid hierarchy was last built on (null for
       *  weighted Jacobi and the multilevel V-cycle). */
      const ProbedJacobian *
      assembled() const
      {
        return composed ? composed.get() : jacobian.get();
      }
    };


    PreconditionerState::PreconditionerState()
      : data(std::make_unique<Data>())
    {}


    PreconditionerState::~PreconditionerState() = default;


    void
    PreconditionerState::invalidate()
    {
      data->valid = false;
    }


    bool
    PreconditionerState::valid() const
    {
      return data->valid;
    }


    unsigned int
    PreconditionerState::n_builds() const
    {
      return data->builds;
    }


    namespace
    {
      using Kind = NonlinearSystem::Residual;

      std::vector<double>
      to_std(const Epetra_MultiVector &v)
      {
        return std::vector<double>(v[0], v[0] + v.MyLength());
      }


      void
      copy_to(const std::vector<double> &v, Epetra_MultiVector &Y)
      {
        for (int i = 0; i < Y.MyLength(); ++i)
          Y[0][i] = v[i];
      }


      /** The system with a count of its residual evaluations. */
      class CountedSystem : public NonlinearSystem
      {
      public:
        explicit CountedSystem(NonlinearSystem &system)
          : system(system)
        {}

        unsigned int
        n_local_unknowns() const override
        {
          return system.n_local_unknowns();
        }
        void
        residual(const double *x, double *F, const Kind kind) override
        {
          system.residual(x, F, kind);
          ++evaluations;
        }
        Kind
        preconditioned_residual() const override
        {
          return system.preconditioned_residual();
        }
        unsigned int
        colour(const unsigned int i) const override
        {
          return system.colour(i);
        }
        unsigned int
        n_colours() const override
        {
          return system.n_colours();
        }
        double
        fallback_diagonal(const unsigned int i) const override
        {
          return system.fallback_diagonal(i);
        }
        unsigned int
        unknowns_per_node() const override
        {
          return system.unknowns_per_node();
        }
        Lattice
        lattice() const override
        {
          return system.lattice();
        }
        Location
        location(const unsigned int i) const override
        {
          return system.location(i);
        }
        void
        jacobian_entries(const unsigned int        c,
                         const double             *difference,
                         std::vector<MatrixEntry> &entries) override
        {
          system.jacobian_entries(c, difference, entries);
        }
        std::unique_ptr<CoarseLevels>
        coarse_levels(const unsigned int n_levels) override
        {
          return system.coarse_levels(n_levels);
        }
        /** Counted as one evaluation: its transfer. */
        void
        correction_jacobian(const std::vector<double> &x,
                            const double               b,
                            const double               v_char,
                            std::vector<MatrixEntry>  &entries) override
        {
          system.correction_jacobian(x, b, v_char, entries);
          ++evaluations;
        }

        unsigned int evaluations = 0;

      private:
        NonlinearSystem &system;
      };


      /**
       * The system seen by NOX. It remembers the last evaluation, so that
       * the finite-difference base point of J r costs nothing extra.
       */
      class Residual : public NOX::Epetra::Interface::Required
      {
      public:
        explicit Residual(NonlinearSystem &system)
          : system(system)
        {}

        bool
        computeF(const Epetra_Vector &x,
                 Epetra_Vector       &F,
                 const FillType) override
        {
          last_x = to_std(x);
          last_F.resize(last_x.size());
          evaluate(last_x, last_F, Kind::newton);
          for (int i = 0; i < F.MyLength(); ++i)
            F[i] = last_F[i];
          return true;
        }

        /** F at @p x, from the last computeF() if it was at @p x. */
        const std::vector<double> &
        residual_at(const std::vector<double> &x)
        {
          if (x != last_x)
            {
              last_x = x;
              last_F.resize(x.size());
              evaluate(last_x, last_F, Kind::newton);
            }
          return last_F;
        }

        void
        evaluate(const std::vector<double> &x,
                 std::vector<double>       &F,
                 const Kind                 kind)
        {
          system.residual(x.data(), F.data(), kind);
        }

        CountedSystem system;

      private:
        std::vector<double> last_x, last_F;
      };


      /** Common part of the two matrix-free operators on the unknown map. */
      class MatrixFreeOperator : public Epetra_Operator
      {
      public:
        MatrixFreeOperator(const Epetra_Map                 &map,
                           Residual                         &residual,
                           const parameters::ImplicitSolver &parameters,
                           const MPI_Comm                    communicator)
          : map(map)
          , residual(residual)
          , parameters(parameters)
          , communicator(communicator)
        {}

        int
        SetUseTranspose(bool use) override
        {
          return use ? -1 : 0;
        }
        double
        NormInf() const override
        {
          return 0;
        }
        const char *
        Label() const override
        {
          return "gmpm matrix-free operator";
        }
        bool
        UseTranspose() const override
        {
          return false;
        }
        bool
        HasNormInf() const override
        {
          return false;
        }
        const Epetra_Comm &
        Comm() const override
        {
          return map.Comm();
        }
        const Epetra_Map &
        OperatorDomainMap() const override
        {
          return map;
        }
        const Epetra_Map &
        OperatorRangeMap() const override
        {
          return map;
        }

      protected:
        /**
         * (F(x + eps r) - F0) / eps, Eqs. (101) and (113), into @p Jr.
         */
        void
        difference(const std::vector<double> &x,
                   const std::vector<double> &F0,
                   const std::vector<double> &r,
                   std::vector<double>       &Jr,
                   const Kind                 kind) const
        {
          Jr.assign(r.size(), 0.);
          const double eps =
            finite_difference_step(x,
                                   r,
                                   parameters.perturbation,
                                   parameters.characteristic_velocity,
                                   communicator);
          if (eps == 0)
            return;
          std::vector<double> shifted(x.size()), F(x.size());
          for (unsigned int i = 0; i < x.size(); ++i)
            shifted[i] = x[i] + eps * r[i];
          residual.evaluate(shifted, F, kind);
          for (unsigned int i = 0; i < x.size(); ++i)
            Jr[i] = (F[i] - F0[i]) / eps;
        }

        const Epetra_Map                 &map;
        Residual                         &residual;
        const parameters::ImplicitSolver &parameters;
        const MPI_Comm                    communicator;
      };


      /**
       * J r of the Newton equations (97): the finite difference (101) about
       * the Newton iterate or, with Krylov operator = probed Jacobian, the
       * product with the Jacobian the preconditioner was built on, until a
       * Newton iteration reduces ||F|| by less than the contraction
       * parameter; from then on in this solve, the finite difference.
       */
      class JacobianOperator : public MatrixFreeOperator,
                               public NOX::Epetra::Interface::Jacobian
      {
      public:
        JacobianOperator(const Epetra_Map                 &map,
                         Residual                         &residual,
                         const parameters::ImplicitSolver &parameters,
                         const MPI_Comm                    communicator,
                         const PreconditionerState::Data  &state)
          : MatrixFreeOperator(map, residual, parameters, communicator)
          , state(state)
          , matrix_free(parameters.krylov_operator ==
                        parameters::KrylovOperator::matrix_free)
        {}

        bool
        computeJacobian(const Epetra_Vector &x, Epetra_Operator &) override
        {
          base_x = to_std(x);
          base_F = residual.residual_at(base_x);
          if (!matrix_free)
            {
              double norm_squared = 0;
              for (const double f : base_F)
                norm_squared += f * f;
              const double norm = std::sqrt(
                dealii::Utilities::MPI::sum(norm_squared, communicator));
              // An equal norm is the same iterate again (NOX may ask
              // twice), not a Newton iteration.
              if (last_norm >= 0 && norm != last_norm &&
                  norm > parameters.probed_jacobian_contraction * last_norm)
                {
                  matrix_free = true;
                  fell_back   = true;
                }
              last_norm = norm;
            }
          return true;
        }

        int
        Apply(const Epetra_MultiVector &X, Epetra_MultiVector &Y) const override
        {
          const std::vector<double> r = to_std(X);
          std::vector<double>       Jr;
          if (!matrix_free && state.valid && state.assembled())
            state.assembled()->vmult(r, Jr);
          else
            difference(base_x, base_F, r, Jr, Kind::linearized);
          copy_to(Jr, Y);
          return 0;
        }

        /** Whether this solve went on matrix-free. */
        bool
        fell_back_to_matrix_free() const
        {
          return fell_back;
        }

        int
        ApplyInverse(const Epetra_MultiVector &,
                     Epetra_MultiVector &) const override
        {
          return -1;
        }

      private:
        std::vector<double>              base_x, base_F;
        const PreconditionerState::Data &state;
        bool                             matrix_free;
        bool                             fell_back = false;
        /** ||F||_2 at the last iterate (-1 before the first). */
        double last_norm = -1;
      };


      /**
       * The part of the preconditioners common to all kinds: the base point
       * x and F~(x) of the preconditioned residual (the simplified one, or
       * the Newton residual itself with contact coupling), set in every
       * Newton iteration, and the state kept between solves, built when
       * invalid.
       */
      class ProbedPreconditioner : public MatrixFreeOperator,
                                   public NOX::Epetra::Interface::Preconditioner
      {
      public:
        ProbedPreconditioner(const Epetra_Map                 &map,
                             Residual                         &residual,
                             const parameters::ImplicitSolver &parameters,
                             const MPI_Comm                    communicator,
                             PreconditionerState::Data        &state)
          : MatrixFreeOperator(map, residual, parameters, communicator)
          , state(state)
        {}

        bool
        computePreconditioner(const Epetra_Vector &x,
                              Epetra_Operator &,
                              Teuchos::ParameterList *linear) override
        {
          // The linear solver's list holds the count of the last solve of
          // this Newton solve (FlexibleGmres::applyJacobianInverse); before
          // the first, state keeps the last one of the previous solve.
          if (linear && linear->isSublist("Output") &&
              linear->sublist("Output").isParameter(
                "Number of Linear Iterations"))
            state.last_linear_iterations =
              linear->sublist("Output").get<int>("Number of Linear Iterations");
          base_x = to_std(x);
          // F at x (normally the cached evaluation at the iterate) fixes
          // what F~ keeps; F~(x) is the base of Eq. (113), needed to build
          // and, by weighted Jacobi with several sweeps, to apply. The
          // linearized residual at x is F(x) itself.
          const std::vector<double> &F = residual.residual_at(base_x);
          const Kind kind = residual.system.preconditioned_residual();
          if (!state.valid || applies_residual())
            {
              if (kind == Kind::linearized)
                base_F = F;
              else
                {
                  base_F.resize(base_x.size());
                  residual.evaluate(base_x, base_F, kind);
                }
            }
          if (!state.valid)
            {
              build();
              state.record_unknowns(residual.system);
              state.valid = true;
              ++state.builds;
            }
          refresh();
          return true;
        }

        int
        Apply(const Epetra_MultiVector &, Epetra_MultiVector &) const override
        {
          return -1;
        }

      protected:
        /** Probe at base_x and build the state. */
        virtual void
        build() = 0;

        /** Whether ApplyInverse() evaluates the preconditioned residual. */
        virtual bool
        applies_residual() const = 0;

        /** What is redone at every Newton iterate, after a build if any. */
        virtual void
        refresh()
        {}

        std::vector<double>        base_x, base_F;
        PreconditionerState::Data &state;
      };


      /**
       * The paper's multilevel V-cycle, Section 7.2, Eqs. (116)-(118): on
       * the fine level weighted Jacobi sweeps (112) with the product (113),
       * then the defect (117) E = V - M y with the finite difference (113),
       * restricted to the coarse levels (CoarseLevels), where the same
       * sweeps run with M^l of Eq. (118) down to the coarsest level; each
       * level's correction is prolonged and added on the way up (the
       * paper's defect-correction V-cycle; with 'Multilevel
       * post-smoothing', followed by the same sweeps again on each level,
       * a standard V-cycle). The fixed fine rows (nodes a wall holds) and
       * the coarse unknowns at their nodes take no part in the coarse
       * correction (CoarseLevels::hold()). Without coarse levels (Weighted
       * Jacobi, or Multigrid levels = 1) this is weighted Jacobi, Eq.
       * (112), on the preconditioned residual F~ (the simplified residual
       * (114) unless contact coupling is chosen): y^s = y^s-1 + w D^-1 (V -
       * M y^s-1) from y^0 = 0, with M y the finite difference (113) about
       * the Newton iterate and D probed (115).
       */
      class MultilevelPreconditioner : public ProbedPreconditioner
      {
      public:
        using ProbedPreconditioner::ProbedPreconditioner;

        int
        ApplyInverse(const Epetra_MultiVector &X,
                     Epetra_MultiVector       &Y) const override
        {
          const std::vector<double>  V = to_std(X);
          const std::vector<double> &D = state.current_diagonal;
          const Kind kind = residual.system.preconditioned_residual();
          const auto M    = [&](const auto &z, auto &Mz) {
            difference(base_x, base_F, z, Mz, kind);
          };
          const VCycleSmoothing smoothing{parameters.jacobi_weight,
                                          parameters.jacobi_sweeps,
                                          parameters.multilevel_post_smoothing};
          std::vector<double>   y =
            weighted_jacobi(V, D, smoothing.weight, smoothing.sweeps, M);
          if (state.coarse && state.coarse->n_levels() > 0)
            {
              std::vector<double> E, s;
              M(y, E);
              for (unsigned int i = 0; i < V.size(); ++i)
                E[i] = state.fixed[i] ? 0. : V[i] - E[i]; // Eq. (117)
              state.coarse->restrict_defect(1, E, s);
              std::vector<double> correction(V.size(), 0.);
              state.coarse->prolongate(
                1, coarse_vcycle(*state.coarse, 1, s, smoothing), correction);
              for (unsigned int i = 0; i < V.size(); ++i)
                if (!state.fixed[i])
                  y[i] += correction[i];
              if (smoothing.post_smoothing)
                weighted_jacobi_sweeps(
                  V, D, smoothing.weight, smoothing.sweeps, M, y);
            }
          copy_to(y, Y);
          return 0;
        }

      private:
        bool
        has_coarse_levels() const
        {
          return parameters.preconditioner ==
                 parameters::Preconditioner::multilevel;
        }

        bool
        applies_residual() const override
        {
          return parameters.jacobi_sweeps > 1 || has_coarse_levels();
        }

        void
        build() override
        {
          state.diagonal = probe_diagonal(residual.system,
                                          base_x,
                                          base_F,
                                          parameters.perturbation,
                                          parameters.characteristic_velocity,
                                          communicator,
                                          &state.fixed);
          state.coarse.reset();
          if (has_coarse_levels())
            state.coarse =
              residual.system.coarse_levels(parameters.multigrid_levels);
          if (state.coarse)
            state.coarse->hold(state.fixed);
        }
      };


      /**
       * One multigrid V-cycle, or the sparse LU or incomplete LU solve, on
       * the Jacobian of the preconditioned residual, assembled by probing
       * (ProbedJacobian) at the first Newton iterate after the state became
       * invalid.
       */
      class MultigridPreconditioner : public ProbedPreconditioner
      {
      public:
        using ProbedPreconditioner::ProbedPreconditioner;

        int
        ApplyInverse(const Epetra_MultiVector &X,
                     Epetra_MultiVector       &Y) const override
        {
          if (state.built_index.empty())
            return state.multigrid->ApplyInverse(X, Y);
          // Carried over from the unknowns of the build: those that remain
          // take its V-cycle, a new one its lumped mass.
          Epetra_Vector x(state.multigrid->OperatorDomainMap());
          Epetra_Vector y(state.multigrid->OperatorRangeMap());
          for (int i = 0; i < X.MyLength(); ++i)
            if (state.built_index[i] >= 0)
              x[state.built_index[i]] = X[0][i];
          const int ierr = state.multigrid->ApplyInverse(x, y);
          for (int i = 0; i < X.MyLength(); ++i)
            Y[0][i] = state.built_index[i] >= 0 ?
                        y[state.built_index[i]] :
                        X[0][i] / residual.system.fallback_diagonal(i);
          return ierr;
        }

      private:
        bool
        applies_residual() const override
        {
          return false;
        }

        /** Whether the probed Jacobian is the uncorrected one, composed
         *  with the corrections at every iterate. */
        bool
        by_iterate() const
        {
          return residual.system.preconditioned_residual() == Kind::uncorrected;
        }

        std::unique_ptr<Epetra_Operator>
        hierarchy(const ProbedJacobian &jacobian) const
        {
          switch (parameters.preconditioner)
            {
              case parameters::Preconditioner::algebraic_multigrid:
                return algebraic_multigrid(jacobian, residual.system);
              case parameters::Preconditioner::direct:
                // One level: the coarsest solve of the V-cycle, on J itself.
                return geometric_multigrid(jacobian, residual.system, 1);
              case parameters::Preconditioner::incomplete_lu:
                return incomplete_lu(jacobian,
                                     parameters.incomplete_lu_fill_level);
              default:
                return geometric_multigrid(jacobian,
                                           residual.system,
                                           parameters.multigrid_levels,
                                           parameters.multigrid_smoother,
                                           parameters.incomplete_lu_fill_level);
            }
        }

        void
        build() override
        {
          state.multigrid.reset();
          state.jacobian =
            std::make_unique<ProbedJacobian>(residual.system,
                                             base_x,
                                             base_F,
                                             parameters.perturbation,
                                             parameters.characteristic_velocity,
                                             communicator);
          if (!by_iterate())
            state.multigrid = hierarchy(*state.jacobian);
        }

        /** J = M - C (M - J_u), the derivative of Eq. (105), with C on the
         *  iterate's branch; the last one is kept while the solves it
         *  preconditions stay within 'Preconditioner refresh threshold'
         *  GMRES iterations. */
        void
        refresh() override
        {
          if (!by_iterate())
            return;
          if (state.multigrid && parameters.refresh_threshold > 0 &&
              state.last_linear_iterations >= 0 &&
              state.last_linear_iterations <= int(parameters.refresh_threshold))
            return;
          ++state.compositions;
          std::vector<NonlinearSystem::MatrixEntry> correction;
          residual.system.correction_jacobian(
            base_x,
            parameters.perturbation,
            parameters.characteristic_velocity,
            correction);
          std::vector<double> mass(base_x.size());
          for (unsigned int i = 0; i < mass.size(); ++i)
            mass[i] = residual.system.fallback_diagonal(i);
          state.multigrid.reset();
          state.composed =
            std::make_unique<ProbedJacobian>(*state.jacobian, correction, mass);
          state.multigrid = hierarchy(*state.composed);
        }
      };
    } // namespace


    NewtonKrylov::NewtonKrylov(const parameters::ImplicitSolver &parameters,
                               const MPI_Comm                    communicator)
      : parameters(parameters)
      , communicator(communicator)
    {}


    SolveReport
    NewtonKrylov::solve(NonlinearSystem     &system,
                        std::vector<double> &x,
                        const double         F_scale,
                        PreconditionerState &state) const
    {
      const unsigned int   builds_before       = state.n_builds();
      const unsigned int   compositions_before = state.data->compositions;
      SolveReport          report;
      const Epetra_MpiComm comm(communicator);
      const Epetra_Map     map(-1, int(system.n_local_unknowns()), 0, comm);
      if (map.NumGlobalElements() == 0)
        {
          report.converged = true;
          return report;
        }
      if (state.data->valid && parameters.footprint_change ==
                                 parameters::FootprintChange::carry_over)
        state.data->match_unknowns(system);
      Epetra_Vector initial_guess(map);
      for (int i = 0; i < map.NumMyElements(); ++i)
        initial_guess[i] = x[i];
      const NOX::Epetra::Vector clone(initial_guess, NOX::DeepCopy);

      auto params = Teuchos::rcp(new Teuchos::ParameterList);
      params->set("Nonlinear Solver", "Line Search Based");
      Teuchos::ParameterList &printing = params->sublist("Printing");
      printing.set("MyPID",
                   int(dealii::Utilities::MPI::this_mpi_process(communicator)));
      printing.set("Output Information", int(NOX::Utils::Error));
      const std::map<parameters::LineSearch, std::string> line_searches{
        {parameters::LineSearch::full_step, "Full Step"},
        {parameters::LineSearch::backtrack, "Backtrack"},
        {parameters::LineSearch::polynomial, "Polynomial"}};
      params->sublist("Line Search")
        .set("Method", line_searches.at(parameters.line_search));
      Teuchos::ParameterList &direction = params->sublist("Direction");
      direction.set("Method", "Newton");
      Teuchos::ParameterList &newton = direction.sublist("Newton");
      if (parameters.forcing_term_method ==
          parameters::ForcingTerm::eisenstat_walker)
        {
          newton.set("Forcing Term Method", "Type 2");
          newton.set("Forcing Term Initial Tolerance", parameters.forcing_term);
          newton.set("Forcing Term Minimum Tolerance", 1e-6);
          newton.set("Forcing Term Maximum Tolerance", 0.1);
          newton.set("Forcing Term Alpha", 2.0);
          newton.set("Forcing Term Gamma", 0.9);
        }
      else
        newton.set("Forcing Term Method", "Constant");
      newton.set("Rescue Bad Newton Solve", true);
      Teuchos::ParameterList &linear = newton.sublist("Linear Solver");
      linear.set("Max Iterations", int(parameters.max_linear_iterations));
      linear.set("Tolerance", parameters.forcing_term); // Eq. (103)

      auto residual = Teuchos::rcp(new Residual(system));
      auto jacobian = Teuchos::rcp(new JacobianOperator(
        map, *residual, parameters, communicator, *state.data));
      Teuchos::RCP<ProbedPreconditioner> preconditioner;
      if (parameters.preconditioner ==
            parameters::Preconditioner::weighted_jacobi ||
          parameters.preconditioner == parameters::Preconditioner::multilevel)
        preconditioner = Teuchos::rcp(new MultilevelPreconditioner(
          map, *residual, parameters, communicator, *state.data));
      else if (parameters.preconditioner != parameters::Preconditioner::none)
        preconditioner = Teuchos::rcp(new MultigridPreconditioner(
          map, *residual, parameters, communicator, *state.data));
      auto linear_system =
        Teuchos::rcp(new FlexibleGmres(jacobian,
                                       jacobian,
                                       preconditioner,
                                       preconditioner,
                                       parameters.tolerance * F_scale));
      auto group = Teuchos::rcp(
        new NOX::Epetra::Group(printing, residual, clone, linear_system));
      group->disableLinearResidualComputation(true);

      auto tests =
        Teuchos::rcp(new NOX::StatusTest::Combo(NOX::StatusTest::Combo::OR));
      tests->addStatusTest(Teuchos::rcp(new NOX::StatusTest::FiniteValue));
      tests->addStatusTest(Teuchos::rcp(new NOX::StatusTest::NormF(
        parameters.tolerance * F_scale, NOX::StatusTest::NormF::Unscaled)));
      tests->addStatusTest(Teuchos::rcp(
        new NOX::StatusTest::MaxIters(int(parameters.max_newton_iterations))));

      auto solver = NOX::Solver::buildSolver(group, tests, params);
      NOX::StatusTest::StatusType status = NOX::StatusTest::Failed;
      try
        {
          status = solver->solve();
        }
      catch (const char *message)
        {
          report.failure = std::string("NOX: ") + message;
        }
      catch (const std::exception &e)
        {
          report.failure = std::string("NOX: ") + e.what();
        }

      if (linear_system->getNumLinearSolves() > 0)
        state.data->last_linear_iterations =
          linear_system->getLinearItersLastSolve();
      report.newton_iterations     = solver->getNumIterations();
      report.linear_iterations     = linear_system->getLinearItersTotal();
      report.residual_evaluations  = residual->system.evaluations;
      report.preconditioner_builds = state.n_builds() - builds_before;
      report.preconditioner_compositions =
        state.data->compositions - compositions_before;
      report.matrix_free_fallbacks = jacobian->fell_back_to_matrix_free();
      const NOX::Abstract::Group &solution = solver->getSolutionGroup();
      report.relative_residual =
        solution.isF() ? solution.getNormF() / F_scale : NAN;
      report.converged = report.failure.empty() &&
                         status == NOX::StatusTest::Converged &&
                         std::isfinite(report.relative_residual);
      if (!report.converged && report.failure.empty())
        {
          std::ostringstream message;
          message << std::setprecision(2)
                  << "Newton did not reach ||F|| / F_scale < "
                  << parameters.tolerance << " in " << report.newton_iterations
                  << " iterations (||F|| / F_scale = "
                  << report.relative_residual << ")";
          report.failure = message.str();
        }
      const Epetra_Vector &solution_x =
        dynamic_cast<const NOX::Epetra::Vector &>(solution.getX())
          .getEpetraVector();
      for (int i = 0; i < map.NumMyElements(); ++i)
        x[i] = solution_x[i];
      return report;
    }
  } // namespace solvers
} // namespace gmpm
