#include <gmpm/solvers/incomplete_lu.h>

#include <deal.II/base/exceptions.h>

#include <Epetra_CrsMatrix.h>
#include <Ifpack.h>
#include <Teuchos_ParameterList.hpp>

namespace gmpm
{
  namespace solvers
  {
    std::unique_ptr<Epetra_Operator>
    incomplete_lu(const ProbedJacobian &jacobian, const unsigned int fill_level)
    {
      return incomplete_lu(jacobian.matrix(), fill_level);
    }


    std::unique_ptr<Epetra_Operator>
    incomplete_lu(const Epetra_CrsMatrix &A, const unsigned int fill_level)
    {
      Ifpack                                 factory;
      std::unique_ptr<Ifpack_Preconditioner> ilu(
        factory.Create("ILU", const_cast<Epetra_CrsMatrix *>(&A), 0));
      AssertThrow(ilu, dealii::ExcInternalError());
      Teuchos::ParameterList list;
      list.set("fact: level-of-fill", int(fill_level));
      AssertThrow(ilu->SetParameters(list) == 0, dealii::ExcInternalError());
      AssertThrow(ilu->Initialize() == 0, dealii::ExcInternalError());
      AssertThrow(ilu->Compute() == 0,
                  dealii::ExcMessage(
                    "The incomplete LU factorization of a probed Jacobian "
                    "failed (a zero pivot)."));
      return ilu;
    }
  } // namespace solvers
} // namespace gmpm
