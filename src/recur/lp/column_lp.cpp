// ColumnLp on CLP's ClpSimplex: columns are buffered and added in one batch per solve, and
// the LP is re-optimised from the previous basis (primal simplex after new columns, dual
// simplex after new rows), which is what makes column generation cheap per iteration.
#include <coin/ClpSimplex.hpp>

#include "recur/lp/linear_program.h"

namespace recur::lp {

struct PendingRow {
  Row bounds;
  std::vector<int> columns;
  std::vector<double> values;
};

struct ColumnLp::Impl {
  ClpSimplex clp;
  std::vector<PendingRow> pending_rows;
  std::vector<Column> pending_columns;
  int rows = 0, columns = 0;
  bool solved_once = false;
  bool rows_added = false;
};

ColumnLp::ColumnLp() : impl_(std::make_unique<Impl>()) {
  impl_->clp.setLogLevel(0);
  impl_->clp.setOptimizationDirection(1);
}

ColumnLp::~ColumnLp() = default;

int ColumnLp::add_row(double lower, double upper, const std::vector<int>& columns,
                      const std::vector<double>& values) {
  impl_->pending_rows.push_back({{lower, upper}, columns, values});
  return impl_->rows++;
}

int ColumnLp::add_column(const Column& column) {
  impl_->pending_columns.push_back(column);
  return impl_->columns++;
}

void ColumnLp::set_column_bounds(int column, double lower, double upper) {
  Impl& m = *impl_;
  const int solved = m.clp.numberColumns();
  if (column < solved) {
    m.clp.setColumnBounds(column, lower, upper);
    m.rows_added = true;  // the basis may be primal infeasible now: dual simplex next
  } else {
    m.pending_columns[column - solved].lower = lower;
    m.pending_columns[column - solved].upper = upper;
  }
}

int ColumnLp::rows() const { return impl_->rows; }
int ColumnLp::columns() const { return impl_->columns; }

LpSolution ColumnLp::solve(double time_limit_s) {
  Impl& m = *impl_;
  if (!m.pending_rows.empty()) {
    const int n = static_cast<int>(m.pending_rows.size());
    std::vector<double> lo(n), hi(n);
    std::vector<CoinBigIndex> starts(n + 1, 0);
    std::vector<int> cols;
    std::vector<double> values;
    for (int i = 0; i < n; ++i) {
      const PendingRow& r = m.pending_rows[i];
      lo[i] = r.bounds.lower;
      hi[i] = r.bounds.upper;
      cols.insert(cols.end(), r.columns.begin(), r.columns.end());
      values.insert(values.end(), r.values.begin(), r.values.end());
      starts[i + 1] = static_cast<CoinBigIndex>(cols.size());
    }
    m.clp.addRows(n, lo.data(), hi.data(), starts.data(), cols.data(), values.data());
    m.pending_rows.clear();
    m.rows_added = true;
  }
  if (!m.pending_columns.empty()) {
    const int n = static_cast<int>(m.pending_columns.size());
    std::vector<double> lo(n), hi(n), cost(n);
    std::vector<CoinBigIndex> starts(n + 1, 0);
    std::vector<int> rows;
    std::vector<double> values;
    for (int j = 0; j < n; ++j) {
      const Column& c = m.pending_columns[j];
      lo[j] = c.lower;
      hi[j] = c.upper;
      cost[j] = c.cost;
      rows.insert(rows.end(), c.rows.begin(), c.rows.end());
      values.insert(values.end(), c.values.begin(), c.values.end());
      starts[j + 1] = static_cast<CoinBigIndex>(rows.size());
    }
    m.clp.addColumns(n, lo.data(), hi.data(), cost.data(), starts.data(), rows.data(),
                     values.data());
    m.pending_columns.clear();
  }
  m.clp.setMaximumSeconds(time_limit_s > 0 ? time_limit_s : -1);
  if (!m.solved_once)
    m.clp.initialSolve();
  else if (m.rows_added)
    m.clp.dual();
  else
    m.clp.primal();
  m.solved_once = true;
  m.rows_added = false;

  LpSolution out;
  switch (m.clp.status()) {
    case 0: out.status = Status::Optimal; break;
    case 1: out.status = Status::Infeasible; break;
    case 2: out.status = Status::Unbounded; break;
    case 3: out.status = Status::Limit; break;
    default: out.status = Status::Error; break;
  }
  out.objective = m.clp.objectiveValue();
  const double* x = m.clp.primalColumnSolution();
  const double* y = m.clp.dualRowSolution();
  out.primal.assign(x, x + m.clp.numberColumns());
  out.duals.assign(y, y + m.clp.numberRows());
  return out;
}

}  // namespace recur::lp
