// solve_lp on CLP's ClpSimplex: the plain-data program is loaded column-wise in one call and
// solved once (the multi-objective LPs of model checking are built whole, then solved).
#include <algorithm>
#include <coin/ClpSimplex.hpp>
#include <utility>

#include "recur/lp/linear_program.h"

namespace recur::lp {

LpSolution solve_lp(const LinearProgram& program) {
  const int ncols = static_cast<int>(program.columns.size());
  const int nrows = static_cast<int>(program.rows.size());
  std::vector<CoinBigIndex> starts(static_cast<size_t>(ncols) + 1, 0);
  std::vector<int> index;
  std::vector<double> value, col_lo, col_hi, cost, row_lo, row_hi;
  col_lo.reserve(static_cast<size_t>(ncols));
  col_hi.reserve(static_cast<size_t>(ncols));
  cost.reserve(static_cast<size_t>(ncols));
  for (int j = 0; j < ncols; ++j) {
    const Column& c = program.columns[static_cast<size_t>(j)];
    // Entries of one row are summed (CLP wants each row once per column).
    std::vector<std::pair<int, double>> entries;
    entries.reserve(c.rows.size());
    for (size_t e = 0; e < c.rows.size(); ++e) entries.emplace_back(c.rows[e], c.values[e]);
    std::sort(entries.begin(), entries.end(),
              [](const auto& a, const auto& b) { return a.first < b.first; });
    for (size_t e = 0; e < entries.size(); ++e) {
      if (e > 0 && entries[e].first == entries[e - 1].first) {
        value.back() += entries[e].second;
      } else {
        index.push_back(entries[e].first);
        value.push_back(entries[e].second);
      }
    }
    starts[static_cast<size_t>(j) + 1] = static_cast<CoinBigIndex>(index.size());
    col_lo.push_back(c.lower);
    col_hi.push_back(c.upper);
    cost.push_back(c.cost);
  }
  row_lo.reserve(static_cast<size_t>(nrows));
  row_hi.reserve(static_cast<size_t>(nrows));
  for (const Row& r : program.rows) {
    row_lo.push_back(r.lower);
    row_hi.push_back(r.upper);
  }
  ClpSimplex clp;
  clp.setLogLevel(0);
  clp.setOptimizationDirection(1);
  clp.loadProblem(ncols, nrows, starts.data(), index.data(), value.data(), col_lo.data(),
                  col_hi.data(), cost.data(), row_lo.data(), row_hi.data());
  clp.initialSolve();
  LpSolution out;
  switch (clp.status()) {
    case 0:
      out.status = Status::Optimal;
      break;
    case 1:
      out.status = Status::Infeasible;
      break;
    case 2:
      out.status = Status::Unbounded;
      break;
    case 3:
      out.status = Status::Limit;
      break;
    default:
      out.status = Status::Error;
      break;
  }
  out.objective = clp.objectiveValue();
  const double* x = clp.primalColumnSolution();
  const double* y = clp.dualRowSolution();
  out.primal.assign(x, x + ncols);
  out.duals.assign(y, y + nrows);
  auto basis = [](ClpSimplex::Status st) {
    switch (st) {
      case ClpSimplex::basic:
        return BasisStatus::Basic;
      case ClpSimplex::atLowerBound:
      case ClpSimplex::isFixed:
        return BasisStatus::AtLower;
      case ClpSimplex::atUpperBound:
        return BasisStatus::AtUpper;
      case ClpSimplex::isFree:
        return BasisStatus::Free;
      default:
        return BasisStatus::Other;
    }
  };
  for (int j = 0; j < ncols; ++j) out.column_basis.push_back(basis(clp.getColumnStatus(j)));
  for (int i = 0; i < nrows; ++i) out.row_basis.push_back(basis(clp.getRowStatus(i)));
  return out;
}

}  // namespace recur::lp
