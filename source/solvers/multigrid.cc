#include <gmpm/solvers/incomplete_lu.h>
#include <gmpm/solvers/multigrid.h>

#include <deal.II/base/exceptions.h>
#include <deal.II/base/mpi.h>

#include <Amesos.h>
#include <Amesos_BaseSolver.h>
#include <EpetraExt_MatrixMatrix.h>
#include <Epetra_CrsMatrix.h>
#include <Epetra_Import.h>
#include <Epetra_LinearProblem.h>
#include <Epetra_Map.h>
#include <Epetra_MpiComm.h>
#include <Epetra_MultiVector.h>
#include <Epetra_Operator.h>
#include <Epetra_Vector.h>
#include <Ifpack_Chebyshev.h>
#include <Teuchos_ParameterList.hpp>
#include <algorithm>
#include <array>
#include <boost/serialization/utility.hpp>
#include <boost/serialization/vector.hpp>
#include <cmath>
#include <ml_MultiLevelPreconditioner.h>

namespace gmpm
{
  namespace solvers
  {
    using Location = NonlinearSystem::Location;
    using Lattice  = NonlinearSystem::Lattice;


    std::unique_ptr<Epetra_Operator>
    algebraic_multigrid(const ProbedJacobian  &jacobian,
                        const NonlinearSystem &system)
    {
      const Lattice          lattice = system.lattice();
      const unsigned int     dim     = lattice.dim;
      Teuchos::ParameterList list;
      ML_Epetra::SetDefaults("SA", list);
      list.set("ML output", 0);
      list.set("PDE equations", int(system.unknowns_per_node()));
      list.set("max levels", 10);
      list.set("aggregation: type", "Uncoupled");
      list.set("smoother: type", "Chebyshev");
      list.set("smoother: sweeps", 3);
      list.set("smoother: pre or post", "both");
      list.set("coarse: type", "Amesos-KLU");
      list.set("coarse: max size", 200);

      // Rigid-body modes: dim translations and the rotations x_a e_b - x_b
      // e_a, a < b, at the node positions (not a null space across a
      // periodic side).
      const bool          periodic = std::any_of(lattice.periodic.begin(),
                                        lattice.periodic.begin() + dim,
                                        [](const bool p) { return p; });
      const unsigned int  n        = system.n_local_unknowns();
      const unsigned int  n_modes  = periodic ? dim : (dim == 2 ? 3 : 6);
      std::vector<double> modes(std::size_t(n) * n_modes, 0.);
      for (unsigned int i = 0; i < n; ++i)
        {
          const Location l                        = system.location(i);
          modes[std::size_t(l.component) * n + i] = 1;
          unsigned int m                          = dim;
          for (unsigned int a = 0; a < dim && !periodic; ++a)
            for (unsigned int b = a + 1; b < dim; ++b, ++m)
              {
                const double x_a = l.node[a] * lattice.spacing[a];
                const double x_b = l.node[b] * lattice.spacing[b];
                if (l.component == b)
                  modes[std::size_t(m) * n + i] = x_a;
                else if (l.component == a)
                  modes[std::size_t(m) * n + i] = -x_b;
              }
        }
      list.set("null space: type", "pre-computed");
      list.set("null space: dimension", int(n_modes));
      list.set("null space: vectors", modes.data());
      // ML copies the null space while it builds the hierarchy.
      return std::make_unique<ML_Epetra::MultiLevelPreconditioner>(
        jacobian.matrix(), list, true);
    }


    namespace
    {
      /** The location of location_key() @p k. */
      Location
      location(std::int64_t k, const Lattice &lattice)
      {
        Location l;
        l.component = k % lattice.dim;
        k /= lattice.dim;
        for (int d = 2; d >= 0; --d)
          {
            l.node[d] = k % (lattice.n_cells[d] + 1);
            k /= (lattice.n_cells[d] + 1);
          }
        l.block = k;
        return l;
      }
    } // namespace


    Prolongation
    prolongation(const std::vector<Location> &fine,
                 const Lattice               &lattice,
                 const Epetra_Map            &row_map,
                 const std::vector<bool>     &fixed)
    {
      Prolongation result;
      Lattice     &coarse_lattice = result.lattice;
      coarse_lattice              = lattice;
      for (unsigned int d = 0; d < lattice.dim; ++d)
        {
          if (lattice.periodic[d] && lattice.n_cells[d] % 2 != 0)
            return result;
          coarse_lattice.n_cells[d] = (lattice.n_cells[d] + 1) / 2;
          coarse_lattice.spacing[d] = 2 * lattice.spacing[d];
        }

      // The coarse nodes a fine node interpolates from, Q1: per direction
      // node i/2 with weight 1 if i is even, else (i -+ 1)/2 with 1/2 each;
      // at most 2^dim of them, direction 0 varying slowest.
      struct Weight
      {
        std::int64_t key;
        double       weight;
      };
      struct Interpolation
      {
        std::array<Weight, 8> weights;
        unsigned int          n = 0;
      };
      const auto interpolation = [&](const Location &f) {
        std::array<Location, 8> nodes{{f}};
        std::array<double, 8>   weights{{1.}};
        unsigned int            n = 1;
        for (unsigned int d = 0; d < lattice.dim; ++d)
          {
            const unsigned int i    = f.node[d];
            const unsigned int m    = coarse_lattice.n_cells[d];
            const unsigned int j[2] = {i / 2, (i + 1) / 2};
            const unsigned int n_j  = i % 2 == 0 ? 1 : 2;
            const double       w    = i % 2 == 0 ? 1. : 0.5;
            for (unsigned int k = n; k-- > 0;)
              for (unsigned int s = n_j; s-- > 0;)
                {
                  Location c           = nodes[k];
                  c.node[d]            = lattice.periodic[d] ? j[s] % m : j[s];
                  nodes[k * n_j + s]   = c;
                  weights[k * n_j + s] = weights[k] * w;
                }
            n *= n_j;
          }
        Interpolation result;
        result.n = n;
        for (unsigned int k = 0; k < n; ++k)
          result.weights[k] = {location_key(nodes[k], coarse_lattice),
                               weights[k]};
        return result;
      };

      // The coarse unknowns this rank refers to; 1 marks the coincident
      // fine unknown (which decides the owner), 0 any other reference.
      std::vector<Interpolation>                rows(fine.size());
      std::vector<std::pair<std::int64_t, int>> referenced;
      referenced.reserve(fine.size() << lattice.dim);
      for (unsigned int i = 0; i < fine.size(); ++i)
        if (fixed.empty() || !fixed[i])
          {
            rows[i] = interpolation(fine[i]);
            for (unsigned int k = 0; k < rows[i].n; ++k)
              referenced.emplace_back(rows[i].weights[k].key,
                                      rows[i].weights[k].weight == 1 ? 1 : 0);
          }
      std::sort(referenced.begin(), referenced.end(), [](auto &a, auto &b) {
        return a.first < b.first || (a.first == b.first && a.second > b.second);
      });
      referenced.erase(std::unique(referenced.begin(),
                                   referenced.end(),
                                   [](auto &a, auto &b) {
                                     return a.first == b.first;
                                   }),
                       referenced.end());

      // Owners and global numbers: every rank sees every rank's references
      // (the coarse levels are a quarter of the fine one in 2D and an
      // eighth in 3D, so this costs less than the fine operator).
      const MPI_Comm communicator =
        dynamic_cast<const Epetra_MpiComm &>(row_map.Comm()).Comm();
      const std::vector<std::vector<std::pair<std::int64_t, int>>> all =
        dealii::Utilities::MPI::all_gather(communicator, referenced);
      struct Owner
      {
        std::int64_t key;
        int          coincident;
        unsigned int rank;
      };
      std::vector<Owner> owners;
      for (unsigned int r = 0; r < all.size(); ++r)
        for (const auto &[k, coincident] : all[r])
          owners.push_back({k, coincident, r});
      // Per key: the coincident reference first, else the lowest rank.
      std::sort(owners.begin(), owners.end(), [](auto &a, auto &b) {
        return a.key < b.key ||
               (a.key == b.key &&
                (a.coincident > b.coincident ||
                 (a.coincident == b.coincident && a.rank < b.rank)));
      });
      owners.erase(std::unique(owners.begin(),
                               owners.end(),
                               [](auto &a, auto &b) { return a.key == b.key; }),
                   owners.end());
      std::stable_sort(owners.begin(), owners.end(), [](auto &a, auto &b) {
        return a.rank < b.rank;
      });
      const unsigned int this_rank =
        dealii::Utilities::MPI::this_mpi_process(communicator);
      std::vector<std::pair<std::int64_t, int>> global_index;
      global_index.reserve(owners.size());
      int n_owned = 0;
      for (unsigned int k = 0; k < owners.size(); ++k)
        {
          global_index.emplace_back(owners[k].key, int(k));
          if (owners[k].rank == this_rank)
            {
              ++n_owned;
              result.coarse.push_back(location(owners[k].key, coarse_lattice));
            }
        }
      std::sort(global_index.begin(), global_index.end());
      const auto index_of = [&](const std::int64_t k) {
        return std::lower_bound(global_index.begin(),
                                global_index.end(),
                                std::make_pair(k, -1))
          ->second;
      };

      const Epetra_Map coarse_map(-1, n_owned, 0, row_map.Comm());
      result.matrix =
        std::make_shared<Epetra_CrsMatrix>(Copy, row_map, 1 << lattice.dim);
      std::vector<int>    columns;
      std::vector<double> values;
      for (unsigned int i = 0; i < fine.size(); ++i)
        {
          columns.clear();
          values.clear();
          for (unsigned int k = 0; k < rows[i].n; ++k)
            {
              columns.push_back(index_of(rows[i].weights[k].key));
              values.push_back(rows[i].weights[k].weight);
            }
          const int ierr = result.matrix->InsertGlobalValues(row_map.GID(i),
                                                             columns.size(),
                                                             values.data(),
                                                             columns.data());
          AssertThrow(ierr >= 0, dealii::ExcInternalError());
        }
      result.matrix->FillComplete(coarse_map, row_map);
      return result;
    }


    namespace
    {
      /**
       * Largest eigenvalue of D^-1 A by 10 power iterations from a start
       * vector that depends on the global index only (so the same on any
       * number of ranks).
       */
      double
      largest_eigenvalue(const Epetra_CrsMatrix &A)
      {
        Epetra_Vector inverse_diagonal(A.RowMap()), v(A.RowMap()),
          w(A.RowMap());
        A.ExtractDiagonalCopy(inverse_diagonal);
        inverse_diagonal.Reciprocal(inverse_diagonal);
        for (int i = 0; i < v.MyLength(); ++i)
          v[i] = 1. + 0.5 * std::sin(1.3 * A.RowMap().GID(i));
        double lambda = 0;
        for (unsigned int k = 0; k < 10; ++k)
          {
            double norm;
            v.Norm2(&norm);
            v.Scale(1. / norm);
            A.Multiply(false, v, w);
            w.Multiply(1., inverse_diagonal, w, 0.);
            v.Dot(w, &lambda);
            v = w;
          }
        return lambda;
      }


      /**
       * The V-cycle: level l has the operator A_l, weighted Jacobi sweeps
       * and the prolongation from level l + 1; the last level is solved
       * directly.
       */
      class GeometricMultigrid : public Epetra_Operator
      {
      public:
        GeometricMultigrid(const ProbedJacobian               &jacobian,
                           const NonlinearSystem              &system,
                           const unsigned int                  max_levels,
                           const parameters::MultigridSmoother smoother,
                           const unsigned int                  fill_level)
          : fine(jacobian.matrix())
        {
          std::vector<Location> locations(system.n_local_unknowns());
          for (unsigned int i = 0; i < locations.size(); ++i)
            locations[i] = system.location(i);
          Lattice lattice = system.lattice();
          levels.emplace_back();
          levels[0].A = without_fixed_columns(fine, fixed);
          while (levels.size() < max_levels &&
                 operator_of(levels.size() - 1).NumGlobalRows() > 500)
            {
              const Epetra_CrsMatrix &A = operator_of(levels.size() - 1);
              Prolongation            P =
                prolongation(locations,
                             lattice,
                             A.RowMap(),
                             levels.size() == 1 ? fixed : std::vector<bool>());
              if (!P.matrix)
                break;
              auto AP = std::make_shared<Epetra_CrsMatrix>(Copy, A.RowMap(), 0);
              EpetraExt::MatrixMatrix::Multiply(
                A, false, *P.matrix, false, *AP);
              Level coarse;
              coarse.A =
                std::make_shared<Epetra_CrsMatrix>(Copy,
                                                   P.matrix->DomainMap(),
                                                   0);
              EpetraExt::MatrixMatrix::Multiply(
                *P.matrix, true, *AP, false, *coarse.A);
              levels.back().P = P.matrix;
              levels.push_back(coarse);
              locations = std::move(P.coarse);
              lattice   = P.lattice;
            }
          for (unsigned int l = 0; l + 1 < levels.size(); ++l)
            if (smoother == parameters::MultigridSmoother::incomplete_lu)
              levels[l].incomplete_lu =
                incomplete_lu(operator_of(l), fill_level);
            else
              {
                Level       &level  = levels[l];
                const double lambda = largest_eigenvalue(operator_of(l));
                for (const bool zero_start : {true, false})
                  {
                    auto smoother =
                      std::make_shared<Ifpack_Chebyshev>(&operator_of(l));
                    Teuchos::ParameterList list;
                    list.set("chebyshev: degree", 2);
                    list.set("chebyshev: max eigenvalue", 1.1 * lambda);
                    list.set("chebyshev: ratio eigenvalue", 7.);
                    list.set("chebyshev: zero starting solution", zero_start);
                    smoother->SetParameters(list);
                    smoother->Initialize();
                    smoother->Compute();
                    (zero_start ? level.pre_smoother : level.post_smoother) =
                      smoother;
                  }
              }
          for (unsigned int l = 0; l + 1 < levels.size(); ++l)
            {
              Level      &level = levels[l];
              const auto &map   = operator_of(l).RowMap();
              level.r           = std::make_shared<Epetra_Vector>(map);
              level.z           = std::make_shared<Epetra_Vector>(map);
              level.b_coarse =
                std::make_shared<Epetra_Vector>(level.P->DomainMap());
              level.x_coarse =
                std::make_shared<Epetra_Vector>(level.P->DomainMap());
            }
          y_fixed    = std::make_unique<Epetra_Vector>(fine.RowMap());
          defect     = std::make_unique<Epetra_Vector>(fine.RowMap());
          correction = std::make_unique<Epetra_Vector>(fine.RowMap());
          const Epetra_CrsMatrix &coarsest = operator_of(levels.size() - 1);
          coarse_x       = std::make_unique<Epetra_Vector>(coarsest.RowMap());
          coarse_b       = std::make_unique<Epetra_Vector>(coarsest.RowMap());
          coarse_problem = std::make_unique<Epetra_LinearProblem>(
            const_cast<Epetra_CrsMatrix *>(&coarsest),
            coarse_x.get(),
            coarse_b.get());
          Amesos factory;
          coarse_solver.reset(factory.Create("Amesos_Klu", *coarse_problem));
          AssertThrow(coarse_solver, dealii::ExcInternalError());
          coarse_solver->SymbolicFactorization();
          coarse_solver->NumericFactorization();
        }

        /**
         * The fixed unknowns y_f = b_f / A_ff first, then the V-cycle on
         * b - A y_f, whose fixed rows are zero.
         */
        int
        ApplyInverse(const Epetra_MultiVector &X,
                     Epetra_MultiVector       &Y) const override
        {
          Epetra_Vector &r = *defect, &z = *correction;
          for (int v = 0; v < X.NumVectors(); ++v)
            {
              const Epetra_Vector &b = *X(v);
              y_fixed->PutScalar(0.);
              for (int i = 0; i < b.MyLength(); ++i)
                if (fixed[i])
                  (*y_fixed)[i] = b[i] / fixed_diagonal[i];
              fixed_columns->Multiply(false, *y_fixed, r);
              r.Update(1., b, -1.);
              cycle(0, r, z);
              Y(v)->Update(1., *y_fixed, 1., z, 0.);
            }
          return 0;
        }

        int
        Apply(const Epetra_MultiVector &, Epetra_MultiVector &) const override
        {
          return -1;
        }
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
          return "gmpm geometric multigrid";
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
          return fine.Comm();
        }
        const Epetra_Map &
        OperatorDomainMap() const override
        {
          return fine.OperatorDomainMap();
        }
        const Epetra_Map &
        OperatorRangeMap() const override
        {
          return fine.OperatorRangeMap();
        }

      private:
        struct Level
        {
          /** A_l; on the finest level the probed Jacobian without the
           *  columns of the fixed unknowns. */
          std::shared_ptr<Epetra_CrsMatrix> A;
          std::shared_ptr<Epetra_CrsMatrix> P;
          std::shared_ptr<Ifpack_Chebyshev> pre_smoother, post_smoother;
          /** With the incomplete LU smoother, in place of the two. */
          std::shared_ptr<Epetra_Operator> incomplete_lu;
          /** Scratch of cycle(): a defect and a correction on this level,
           *  the defect and correction on the next coarser one. */
          std::shared_ptr<Epetra_Vector> r, z, b_coarse, x_coarse;
        };

        const Epetra_CrsMatrix &
        operator_of(const unsigned int l) const
        {
          return *levels[l].A;
        }

        /**
         * Find the fixed unknowns of @p A: rows with the diagonal entry
         * alone (nodes held by a wall, whose velocity the simplified
         * residual sets without the others), and return A without their
         * columns off the diagonal. The V-cycle then works on the
         * unknowns that are free, and A stays as symmetric as the free
         * part of it is. The columns of the fixed unknowns are kept in
         * fixed_columns, which takes the fixed velocities out of the
         * right-hand side at the cost of their few entries.
         */
        std::shared_ptr<Epetra_CrsMatrix>
        without_fixed_columns(const Epetra_CrsMatrix &A,
                              std::vector<bool>      &fixed_rows)
        {
          const int n = A.NumMyRows();
          fixed_rows.assign(n, false);
          fixed_diagonal.assign(n, 0.);
          Epetra_Vector is_fixed(A.RowMap());
          for (int i = 0; i < n; ++i)
            {
              int     entries;
              double *values;
              int    *columns;
              A.ExtractMyRowView(i, entries, values, columns);
              double diagonal = 0, off_diagonal = 0;
              for (int k = 0; k < entries; ++k)
                if (A.GCID(columns[k]) == A.GRID(i))
                  diagonal = values[k];
                else
                  off_diagonal = std::max(off_diagonal, std::abs(values[k]));
              fixed_rows[i]     = off_diagonal <= 1e-12 * std::abs(diagonal);
              fixed_diagonal[i] = diagonal;
              is_fixed[i]       = fixed_rows[i] ? 1. : 0.;
            }
          Epetra_Vector column_fixed(A.ColMap());
          column_fixed.Import(is_fixed,
                              Epetra_Import(A.ColMap(), A.RowMap()),
                              Insert);
          auto result = std::make_shared<Epetra_CrsMatrix>(Copy,
                                                           A.RowMap(),
                                                           A.ColMap(),
                                                           A.MaxNumEntries());
          fixed_columns =
            std::make_unique<Epetra_CrsMatrix>(Copy, A.RowMap(), A.ColMap(), 0);
          std::vector<double> kept_values, fixed_values;
          std::vector<int>    kept_columns, fixed_column_indices;
          for (int i = 0; i < n; ++i)
            {
              int     entries;
              double *values;
              int    *columns;
              A.ExtractMyRowView(i, entries, values, columns);
              kept_values.clear();
              kept_columns.clear();
              fixed_values.clear();
              fixed_column_indices.clear();
              for (int k = 0; k < entries; ++k)
                {
                  if (column_fixed[columns[k]] == 0 ||
                      A.GCID(columns[k]) == A.GRID(i))
                    {
                      kept_values.push_back(values[k]);
                      kept_columns.push_back(columns[k]);
                    }
                  if (column_fixed[columns[k]] != 0)
                    {
                      fixed_values.push_back(values[k]);
                      fixed_column_indices.push_back(columns[k]);
                    }
                }
              result->InsertMyValues(i,
                                     kept_values.size(),
                                     kept_values.data(),
                                     kept_columns.data());
              fixed_columns->InsertMyValues(i,
                                            fixed_values.size(),
                                            fixed_values.data(),
                                            fixed_column_indices.data());
            }
          result->FillComplete(A.DomainMap(), A.RangeMap());
          fixed_columns->FillComplete(A.DomainMap(), A.RangeMap());
          return result;
        }

        /** x = V-cycle on level l applied to b, from x = 0. */
        void
        cycle(const unsigned int   l,
              const Epetra_Vector &b,
              Epetra_Vector       &x) const
        {
          if (l + 1 == levels.size())
            {
              *coarse_b = b;
              coarse_solver->Solve();
              x = *coarse_x;
              return;
            }
          const Level            &level = levels[l];
          const Epetra_CrsMatrix &A     = operator_of(l);
          if (level.incomplete_lu)
            level.incomplete_lu->ApplyInverse(b, x);
          else
            level.pre_smoother->ApplyInverse(b, x);
          Epetra_Vector &r = *level.r;
          A.Multiply(false, x, r);
          r.Update(1., b, -1.);
          level.P->Multiply(true, r, *level.b_coarse);
          cycle(l + 1, *level.b_coarse, *level.x_coarse);
          level.P->Multiply(false, *level.x_coarse, r);
          x.Update(1., r, 1.);
          if (level.incomplete_lu)
            {
              // The post-smoothing x += ILU^-1 (b - A x).
              A.Multiply(false, x, r);
              r.Update(1., b, -1.);
              level.incomplete_lu->ApplyInverse(r, *level.z);
              x.Update(1., *level.z, 1.);
            }
          else
            level.post_smoother->ApplyInverse(b, x);
        }

        const Epetra_CrsMatrix &fine;
        /** The fixed unknowns (rows of the diagonal alone) and their
         *  diagonal entries. */
        std::vector<bool>   fixed;
        std::vector<double> fixed_diagonal;
        /** The entries of the fine operator in the fixed unknowns' columns. */
        std::unique_ptr<Epetra_CrsMatrix> fixed_columns;
        std::vector<Level>                levels;
        std::unique_ptr<Epetra_Vector>    coarse_x, coarse_b;
        /** Scratch of ApplyInverse(): the velocities of the fixed unknowns,
         *  the defect and the correction of the V-cycle. */
        std::unique_ptr<Epetra_Vector>        y_fixed, defect, correction;
        std::unique_ptr<Epetra_LinearProblem> coarse_problem;
        std::unique_ptr<Amesos_BaseSolver>    coarse_solver;
      };
    } // namespace


    std::unique_ptr<Epetra_Operator>
    geometric_multigrid(const ProbedJacobian               &jacobian,
                        const NonlinearSystem              &system,
                        const unsigned int                  max_levels,
                        const parameters::MultigridSmoother smoother,
                        const unsigned int                  fill_level)
    {
      return std::make_unique<GeometricMultigrid>(
        jacobian, system, max_levels, smoother, fill_level);
    }
  } // namespace solvers
} // namespace gmpm
