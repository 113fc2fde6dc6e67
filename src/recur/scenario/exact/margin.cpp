#include "recur/scenario/exact/margin.h"

#include <string>

#include "recur/base/error.h"

namespace recur::scenario {

PlanProblem with_margin(const PlanProblem& problem, int k) {
  if (k < 0) throw Error::usage("error: --margin must not be negative, not " + std::to_string(k));
  PlanProblem out = problem;
  if (k == 0) return out;
  // A start state's charges would need the same shift; replanning does not take a margin.
  if (problem.initial) throw Error::unsupported("a margin on a problem with a start state");
  const std::string m = "--margin " + std::to_string(k);
  for (PlanRoom& r : out.rooms) {
    const std::string& name = problem.places[static_cast<size_t>(r.place)].name;
    const int64_t t = static_cast<int64_t>(r.threshold) - static_cast<int64_t>(k) * r.rate;
    if (t < 1)
      throw Error::input("error: " + m + " leaves room " + name + " no contamination to spare: " +
                         "threshold " + std::to_string(r.threshold) + " - " + std::to_string(k) +
                         " * rate " + std::to_string(r.rate) + " < 1");
    if (r.omega && *r.omega >= t)
      throw Error::input("error: " + m + ": room " + name + " starts at its omega " +
                         std::to_string(*r.omega) + ", already within " + std::to_string(k) +
                         " steps of its threshold " + std::to_string(r.threshold));
    r.threshold = static_cast<int>(t);
  }
  for (PlanRobot& b : out.robots) {
    const int64_t shift = static_cast<int64_t>(k) * b.discharge;
    if (b.capacity - shift < 1)
      throw Error::input("error: " + m + " leaves robot " + b.name + " no usable charge: " +
                         "capacity " + std::to_string(b.capacity) + " - " + std::to_string(k) +
                         " * discharge " + std::to_string(b.discharge) + " < 1");
    if (b.omega && *b.omega - shift < 1)
      throw Error::input("error: " + m + ": robot " + b.name + " starts at its omega " +
                         std::to_string(*b.omega) + ", already within " + std::to_string(k) +
                         " steps of an empty battery");
    b.capacity -= static_cast<int>(shift);
    if (b.omega) *b.omega -= static_cast<int>(shift);
  }
  return out;
}

}  // namespace recur::scenario
