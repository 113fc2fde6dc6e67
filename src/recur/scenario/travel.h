#pragma once
// Travel time on doors: a door that takes N > 1 steps becomes a chain of N-1 transit places
// joined by one-step doors. Every method then plans travel time as ordinary moves.
#include <cstdint>
#include <optional>
#include <string>

#include "recur/scenario/scenario.h"

namespace recur::scenario {

/// The name of the k-th transit place (1-based) of a door from `from` to `to`: "from~to.k".
std::string transit_name(const std::string& from, const std::string& to, uint32_t k);

/// Steps to cross a door of `length_m` metres at `speed_mps` with steps of `step_minutes`:
/// ceil(length / (speed * step)), at least 1. A quotient within 1e-9 of a whole number counts
/// as that number, so that 60 m at 1 m/s in 1 min steps is 1 step, not 2 by rounding.
uint64_t travel_steps(double length_m, double speed_mps, int64_t step_minutes);

/// Expands every Travel of s with more than one step: adds its transit rooms after the
/// file's rooms (so the file's rooms keep their indices), re-indexes the places (chargers
/// after the first move up), renumbers the doors and robots' starts, and adds the chain's
/// doors. The caller has checked that the transit names are free.
void add_transit_places(Scenario& s);

}  // namespace recur::scenario
