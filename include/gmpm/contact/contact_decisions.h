#ifndef gmpm_contact_contact_decisions_h
#define gmpm_contact_contact_decisions_h

#include <deal.II/base/exceptions.h>

#include <vector>

namespace gmpm
{
  using namespace dealii;

  /**
   * The yes/no decisions of the contact and wall corrections in one
   * evaluation: approach or not (49), slip or stick (52)-(54), bond holds
   * or not (12). The corrections are piecewise linear in the trial
   * momentum; recording the decisions at a Newton iterate and replaying
   * them at perturbed states makes the finite-difference J r of Eq. (101)
   * the derivative of the branch the iterate is on, instead of a mixture
   * of two branches when a perturbation crosses a switch.
   */
  class ContactDecisions
  {
  public:
    enum class Mode
    {
      record,
      replay
    };

    /** Begin an evaluation: record afresh, or replay from the start. */
    void
    start(const Mode new_mode)
    {
      mode   = new_mode;
      cursor = 0;
      if (mode == Mode::record)
        decisions.clear();
    }

    /** The decision to take where the correction computed @p computed. */
    bool
    operator()(const bool computed)
    {
      if (mode == Mode::record)
        {
          decisions.push_back(computed);
          return computed;
        }
      AssertThrow(cursor < decisions.size(),
                  ExcMessage("Internal error: more contact decisions replayed "
                             "than recorded."));
      return decisions[cursor++];
    }

  private:
    Mode              mode = Mode::record;
    std::vector<bool> decisions;
    std::size_t       cursor = 0;
  };


  /** The decision @p computed, recorded or replayed by @p decisions when
   *  there are decisions to keep. */
  inline bool
  decide(ContactDecisions *decisions, const bool computed)
  {
    return decisions ? (*decisions)(computed) : computed;
  }
} // namespace gmpm

#endif
