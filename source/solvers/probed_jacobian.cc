#include <gmpm/solvers/probed_jacobian.h>

#include <deal.II/base/exceptions.h>
#include <deal.II/base/mpi.h>

#include <EpetraExt_MatrixMatrix.h>
#include <Epetra_CrsMatrix.h>
#include <Epetra_Map.h>
#include <Epetra_MpiComm.h>
#include <Epetra_Vector.h>
#include <algorithm>
#include <boost/serialization/utility.hpp>
#include <boost/serialization/vector.hpp>
#include <cmath>
#include <map>

namespace gmpm
{
  namespace solvers
  {
    ProbedJacobian::ProbedJacobian(NonlinearSystem           &system,
                                   const std::vector<double> &x,
                                   const std::vector<double> &F0,
                                   const double               b,
                                   const double               v_char,
                                   const MPI_Comm             communicator)
      : comm(std::make_unique<Epetra_MpiComm>(communicator))
      , map(std::make_unique<Epetra_Map>(-1,
                                         int(system.n_local_unknowns()),
                                         0,
                                         *comm))
    {
      using Entry                      = NonlinearSystem::MatrixEntry;
      const unsigned int     n_colours = system.n_colours();
      const int              n         = map->NumMyElements();
      const int              first     = map->MinMyGID();
      const std::vector<int> n_rows =
        dealii::Utilities::MPI::all_gather(communicator, n);
      std::vector<std::int64_t> first_row(n_rows.size() + 1, 0);
      for (unsigned int r = 0; r < n_rows.size(); ++r)
        first_row[r + 1] = first_row[r] + n_rows[r];
      const unsigned int this_rank =
        dealii::Utilities::MPI::this_mpi_process(communicator);

      // A row has at most one entry per colour: entry (i, c) of the
      // table, -1 where there is none. Rows of other ranks are sent to
      // them as (row, column, colour) and value.
      std::vector<int>    column(std::size_t(n) * n_colours, -1);
      std::vector<double> value(column.size(), 0.);
      using Packed = std::pair<std::vector<std::int64_t>, std::vector<double>>;
      std::map<unsigned int, Packed> outgoing;
      const auto                     store = [&](const std::int64_t row,
                             const std::int64_t col,
                             const unsigned int c,
                             const double       v) {
        const std::size_t k = std::size_t(row - first) * n_colours + c;
        column[k] = int(col);
        value[k]  = v;
      };
      std::vector<Entry> entries;
      for_each_probe(
        system,
        x,
        F0,
        b,
        v_char,
        communicator,
        [&](const unsigned int c, const std::vector<double> &D) {
          entries.clear();
          system.jacobian_entries(c, D.data(), entries);
          for (const Entry &e : entries)
            if (e.row >= first && e.row < first + n)
              store(e.row, e.column, c, e.value);
            else
              {
                const unsigned int owner =
                  std::upper_bound(first_row.begin(), first_row.end(), e.row) -
                  first_row.begin() - 1;
                AssertThrow(owner != this_rank, dealii::ExcInternalError());
                Packed &p = outgoing[owner];
                p.first.insert(p.first.end(), {e.row, e.column, c});
                p.second.push_back(e.value);
              }
        });
      for (const auto &[rank, p] :
           dealii::Utilities::MPI::some_to_some(communicator, outgoing))
        for (unsigned int k = 0; k < p.second.size(); ++k)
          store(p.first[3 * k],
                p.first[3 * k + 1],
                p.first[3 * k + 2],
                p.second[k]);

      // The diagonal takes the fallback where probing gives a non-positive
      // or non-finite entry, as in probe_diagonal().
      std::vector<int> per_row(n, 0);
      for (int i = 0; i < n; ++i)
        {
          bool has_diagonal = false;
          for (unsigned int c = 0; c < n_colours; ++c)
            {
              const std::size_t k = std::size_t(i) * n_colours + c;
              if (column[k] < 0)
                continue;
              ++per_row[i];
              if (column[k] == first + i)
                {
                  has_diagonal = true;
                  if (!(value[k] > 0) || !std::isfinite(value[k]))
                    value[k] = system.fallback_diagonal(i);
                }
              else if (!std::isfinite(value[k]))
                value[k] = 0;
            }
          if (!has_diagonal)
            ++per_row[i];
        }
      jacobian =
        std::make_unique<Epetra_CrsMatrix>(Copy, *map, per_row.data(), true);
      std::vector<int>    row_columns;
      std::vector<double> row_values;
      for (int i = 0; i < n; ++i)
        {
          row_columns.clear();
          row_values.clear();
          for (unsigned int c = 0; c < n_colours; ++c)
            {
              const std::size_t k = std::size_t(i) * n_colours + c;
              if (column[k] >= 0)
                {
                  row_columns.push_back(column[k]);
                  row_values.push_back(value[k]);
                }
            }
          if (std::find(row_columns.begin(), row_columns.end(), first + i) ==
              row_columns.end())
            {
              row_columns.push_back(first + i);
              row_values.push_back(system.fallback_diagonal(i));
            }
          const int ierr = jacobian->InsertGlobalValues(first + i,
                                                        row_columns.size(),
                                                        row_values.data(),
                                                        row_columns.data());
          AssertThrow(ierr >= 0, dealii::ExcInternalError());
        }
      jacobian->FillComplete();
    }


    ProbedJacobian::ProbedJacobian(
      const ProbedJacobian                            &uncorrected,
      const std::vector<NonlinearSystem::MatrixEntry> &correction,
      const std::vector<double>                       &mass)
      : comm(std::make_unique<Epetra_MpiComm>(*uncorrected.comm))
      , map(std::make_unique<Epetra_Map>(*uncorrected.map))
    {
      const int n     = map->NumMyElements();
      const int first = map->MinMyGID();
      AssertThrow(int(mass.size()) == n, dealii::ExcInternalError());
      // The Jacobian of the Newton residual (105) on the branch of C:
      // F = M v - C p(v) with p = M v - F_u, so J = M - C B, B = M - J_u.
      // Every row of J_u has its diagonal entry, so B is J_u negated with
      // M added to its diagonal, in place: the same entries a sparse sum
      // would give, without sorting and merging them again.
      Epetra_Vector M(*map);
      for (int i = 0; i < n; ++i)
        M[i] = mass[i];
      Epetra_CrsMatrix B(uncorrected.matrix());
      B.Scale(-1.);
      Epetra_Vector B_diagonal(*map);
      B.ExtractDiagonalCopy(B_diagonal);
      B_diagonal.Update(1., M, 1.);
      const int ierr = B.ReplaceDiagonalValues(B_diagonal);
      AssertThrow(ierr == 0, dealii::ExcInternalError());

      std::vector<int> per_row(n, 0);
      for (const auto &e : correction)
        {
          AssertThrow(e.row >= first && e.row < first + n,
                      dealii::ExcInternalError());
          ++per_row[e.row - first];
        }
      Epetra_CrsMatrix C(Copy, *map, per_row.data());
      for (const auto &e : correction)
        {
          int col = int(e.column);
          C.InsertGlobalValues(int(e.row), 1, &e.value, &col);
        }
      C.FillComplete(*map, *map);

      Epetra_CrsMatrix CB(Copy, *map, 0);
      EpetraExt::MatrixMatrix::Multiply(C, false, B, false, CB);
      // C B can lack the diagonal entry of a row (measured on the column
      // of prm/slow_compaction.prm), so M is added by a sparse sum.
      Epetra_CrsMatrix M_matrix(Copy, *map, 1, true);
      for (int i = 0; i < n; ++i)
        {
          int gid = first + i;
          M_matrix.InsertGlobalValues(gid, 1, &M[i], &gid);
        }
      M_matrix.FillComplete();
      Epetra_CrsMatrix *J = nullptr;
      EpetraExt::MatrixMatrix::Add(M_matrix, false, 1., CB, false, -1., J);
      J->FillComplete();
      jacobian.reset(J);
    }


    ProbedJacobian::~ProbedJacobian() = default;


    void
    ProbedJacobian::vmult(const std::vector<double> &src,
                          std::vector<double>       &dst) const
    {
      Epetra_Vector x(View, *map, const_cast<double *>(src.data()));
      dst.resize(src.size());
      Epetra_Vector y(View, *map, dst.data());
      jacobian->Multiply(false, x, y);
    }


    std::vector<double>
    ProbedJacobian::diagonal() const
    {
      Epetra_Vector d(*map);
      jacobian->ExtractDiagonalCopy(d);
      return std::vector<double>(d.Values(), d.Values() + d.MyLength());
    }


    std::int64_t
    ProbedJacobian::n_nonzeros() const
    {
      return jacobian->NumGlobalNonzeros();
    }


    const Epetra_CrsMatrix &
    ProbedJacobian::matrix() const
    {
      return *jacobian;
    }
  } // namespace solvers
} // namespace gmpm
