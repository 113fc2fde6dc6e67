#pragma once
// Small POMDPs built by hand for the grid tests.
#include <cstdint>
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "recur/model/model.h"

namespace recur::test {

/// One state of a hand-built POMDP: its observation and its choices, each an action name
/// and a list of (successor, probability).
struct StateSpec {
  uint32_t obs;
  std::vector<std::pair<std::string, std::vector<std::pair<uint32_t, double>>>> choices;
};

/// A POMDP from state specs; state 0 (or `init`) is initial.
model::Model make_pomdp(const std::vector<StateSpec>& states, uint32_t init = 0);

/// A Bitset of size n with the given states set.
Bitset states_of(uint32_t n, const std::vector<uint32_t>& states);

/// A choice of a generated model: action name and (successor valuation, probability).
struct GenChoice {
  std::string action;
  std::vector<std::pair<std::vector<int>, double>> trans;
};

/// A POMDP explored as PRISM's explicit engine builds it: breadth-first from `init` in the
/// order `choices` lists choices and updates, duplicate successors merged, deadlocks given a
/// self-loop, states then sorted by valuation. Observation = values of the observable
/// variables; `unobservation` receives PRISM's unobservation index per state. `states`
/// receives the valuation of each (sorted) state.
model::Model generate_pomdp(const std::vector<int>& init,
                            const std::function<std::vector<GenChoice>(const std::vector<int>&)>& choices,
                            const std::vector<bool>& observable, std::vector<uint32_t>& unobservation,
                            std::vector<std::vector<int>>& states);

/// The case study's reduced.prism (/work/shared/case-study), generated as PRISM builds it:
/// breadth-first, PRISM's choice and update order, states sorted by (x, c, d1..d4, t).
/// Returns the model with reward structure "combined" and label "target" (t = T), and
/// PRISM's unobservation index per state in `unobservation`.
model::Model make_reduced_case_study(std::vector<uint32_t>& unobservation);

}  // namespace recur::test
