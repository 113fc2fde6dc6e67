// solve_mip on CBC through CbcMain (CBC's standard strategy: presolve, cut generators and
// primal heuristics, then branch and bound), which finds far better incumbents on set
// partitioning masters than a bare CbcModel::branchAndBound. CBC's messages are silenced:
// the library never prints.
#include <coin/CbcModel.hpp>
#include <coin/CbcSolver.hpp>
#include <coin/CoinPackedMatrix.hpp>
#include <coin/OsiClpSolverInterface.hpp>

#include <cmath>
#include <mutex>
#include <string>

#include "recur/lp/linear_program.h"

namespace recur::lp {

namespace {
// CbcMain keeps static state; one solve at a time.
std::mutex cbc_mutex;
}  // namespace

MipSolution solve_mip(const LinearProgram& program, const MipOptions& options) {
  const int n = static_cast<int>(program.columns.size());
  const int m = static_cast<int>(program.rows.size());
  CoinPackedMatrix matrix(true, 0, 0);  // column ordered
  matrix.setDimensions(m, 0);
  std::vector<double> col_lo(n), col_hi(n), cost(n), row_lo(m), row_hi(m);
  for (int j = 0; j < n; ++j) {
    const Column& c = program.columns[j];
    matrix.appendCol(static_cast<int>(c.rows.size()), c.rows.data(), c.values.data());
    col_lo[j] = c.lower;
    col_hi[j] = c.upper;
    cost[j] = c.cost;
  }
  for (int i = 0; i < m; ++i) {
    row_lo[i] = program.rows[i].lower;
    row_hi[i] = program.rows[i].upper;
  }
  OsiClpSolverInterface solver;
  solver.messageHandler()->setLogLevel(0);
  solver.loadProblem(matrix, col_lo.data(), col_hi.data(), cost.data(), row_lo.data(),
                     row_hi.data());
  for (int j = 0; j < n; ++j)
    if (program.columns[j].integer) solver.setInteger(j);

  std::lock_guard<std::mutex> lock(cbc_mutex);
  CbcModel model(solver);
  model.setLogLevel(0);
  model.messageHandler()->setLogLevel(0);
  CbcMain0(model);
  if (static_cast<int>(options.start.size()) == n) {
    // CbcMain reads a start by column name (its "mipstart"); name the columns for it.
    std::vector<std::pair<std::string, double>> start;
    for (int j = 0; j < n; ++j) {
      const std::string name = "x" + std::to_string(j);
      model.solver()->setColName(j, name);
      start.emplace_back(name, options.start[j]);
    }
    model.setMIPStart(start);
  }
  std::vector<std::string> args = {"recur", "-log", "0", "-slog", "0", "-timeMode", "elapsed"};
  if (options.time_limit_s > 0) {
    args.push_back("-seconds");
    args.push_back(std::to_string(options.time_limit_s));
  }
  if (options.relative_gap > 0) {
    args.push_back("-ratioGap");
    args.push_back(std::to_string(options.relative_gap));
  }
  if (options.threads > 1) {
    args.push_back("-threads");
    args.push_back(std::to_string(options.threads));
  }
  args.push_back("-solve");
  args.push_back("-quit");
  std::vector<const char*> argv;
  argv.reserve(args.size());
  for (const std::string& a : args) argv.push_back(a.c_str());
  CbcMain1(static_cast<int>(argv.size()), argv.data(), model);

  MipSolution out;
  out.best_bound = model.getBestPossibleObjValue();
  const double* best = model.bestSolution();
  if (best) {
    out.values.assign(best, best + n);
    out.objective = model.getObjValue();
    out.status = model.isProvenOptimal() ? Status::Optimal : Status::Feasible;
    if (out.status == Status::Optimal) out.best_bound = std::max(out.best_bound, out.objective);
  } else if (model.isProvenInfeasible()) {
    out.status = Status::Infeasible;
  } else {
    out.status = Status::Limit;
  }
  if (!std::isfinite(out.best_bound)) out.best_bound = -kInfinity;
  return out;
}

}  // namespace recur::lp
