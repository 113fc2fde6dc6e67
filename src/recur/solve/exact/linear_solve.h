#pragma once
// Exact solution of x = b + A x (rational A, b) by Gaussian elimination in the form of state
// elimination: unknown s is removed by dividing its row by 1 - A(s,s) and substituting it into
// the rows that mention it; back substitution in reverse order then gives every x. The rows
// are sparse maps, so an acyclic or banded system stays sparse.
#include <cstdint>
#include <map>
#include <vector>

#include "recur/base/rational.h"

namespace recur::solve::exact {

using QVec = std::vector<Rational>;
using QRow = std::map<uint32_t, Rational>;

/// Solves x = b + A x for A given by rows (column < rows.size()). Returns nullopt-free:
/// throws Error{Unsupported} when I - A is singular (some set of unknowns never leaves
/// itself), which the callers' precomputations rule out.
QVec solve_fixed_point(std::vector<QRow> rows, QVec b);

}  // namespace recur::solve::exact
