#pragma once
// Linear and mixed-integer programs as plain data, and the two ways recur solves them: an
// incremental LP for column generation (ColumnLp, on CLP) and a MILP solve with a time limit
// (solve_mip, on CBC). The solver is a dependency, not a project: this header is the whole
// interface, and COIN-OR's headers never leave lp/*.cpp (DESIGN.md, "Dependencies").
#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

namespace recur::lp {

inline constexpr double kInfinity = 1e30;

/// One sparse column: objective coefficient, bounds, integrality and its row entries (solve_lp
/// and exact_vertex sum repeated rows; the other solvers want each row once).
struct Column {
  double cost = 0;
  double lower = 0;
  double upper = kInfinity;
  bool integer = false;
  std::vector<int> rows;
  std::vector<double> values;
};

/// A row's bounds: lower <= a.x <= upper (use -kInfinity / kInfinity for one-sided rows).
struct Row {
  double lower = -kInfinity;
  double upper = kInfinity;
};

/// min cost.x subject to the rows and the column bounds.
struct LinearProgram {
  std::vector<Row> rows;
  std::vector<Column> columns;
  int add_row(double lower, double upper);
  int add_column(Column column);
};

enum class Status {
  Optimal,     ///< solved to optimality (MILP: proven optimal)
  Feasible,    ///< MILP: a solution was found, a limit stopped the proof
  Infeasible,  ///< proven infeasible
  Unbounded,
  Limit,       ///< a limit stopped the solve before any solution
  Error,
};

const char* to_string(Status status);

/// Result of an LP solve: primal values, row duals (d_j = c_j - y.A_j; >= rows have
/// y >= 0 and <= rows y <= 0 in a minimisation) and the objective.
/// Where a variable (column, or a row's activity) sits in the final simplex basis.
enum class BasisStatus : int8_t { Basic, AtLower, AtUpper, Free, Other };

struct LpSolution {
  Status status = Status::Error;
  double objective = 0;
  std::vector<double> primal;
  std::vector<double> duals;
  /// solve_lp only: the final basis, per column and per row.
  std::vector<BasisStatus> column_basis, row_basis;
};

/// Solves the program as an LP (integrality is ignored) from scratch with CLP's simplex.
LpSolution solve_lp(const LinearProgram& program);

/// The vertex of `solution`'s final basis recomputed in exact rational arithmetic (GMP), each
/// of the program's doubles read as the shortest decimal that rounds to it (0.1 as 1/10, so
/// that decimal data keep their decimal relations): whether that vertex is
/// feasible, whether the basis is optimal (its duals feasible), and its objective value's sign.
struct ExactVertex {
  bool feasible = false;
  bool optimal = false;
  int objective_sign = 0;  ///< -1, 0 or 1, exactly
  double objective = 0;    ///< rounded
};

/// nullopt when the basis is not a vertex (superbasic variables), singular, or has more than
/// `max_size` non-basic rows (the dense rational elimination is cubic).
std::optional<ExactVertex> exact_vertex(const LinearProgram& program, const LpSolution& solution,
                                        size_t max_size = 300);

/// An LP that grows by rows and columns and is re-solved warm (the restricted master
/// problem of column generation). Not copyable; one per solve.
class ColumnLp {
 public:
  ColumnLp();
  ~ColumnLp();
  ColumnLp(const ColumnLp&) = delete;
  ColumnLp& operator=(const ColumnLp&) = delete;

  /// A row with entries in columns already solved over (every column added before the last
  /// solve()); columns added later give their own entries in it.
  int add_row(double lower, double upper, const std::vector<int>& columns = {},
              const std::vector<double>& values = {});
  /// Columns are buffered and enter the LP at the next solve().
  int add_column(const Column& column);
  /// Changes a column's bounds (a column already solved over, or a buffered one).
  void set_column_bounds(int column, double lower, double upper);
  int rows() const;
  int columns() const;
  /// Re-optimises from the last basis; `time_limit_s` <= 0 means none.
  LpSolution solve(double time_limit_s);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// Options of a MILP solve.
struct MipOptions {
  double time_limit_s = 0;  ///< 0 = none
  double relative_gap = 0;  ///< stop once (incumbent - bound) / |incumbent| <= this
  int threads = 1;
  /// A feasible solution to start from (empty: none); CBC then only looks for better ones.
  std::vector<double> start;
};

struct MipSolution {
  Status status = Status::Error;
  double objective = 0;   ///< of the best solution (when there is one)
  double best_bound = 0;  ///< proven lower bound on the optimum
  std::vector<double> values;
};

/// Solves the program with integrality (CBC: presolve, cuts, heuristics, branch and bound).
MipSolution solve_mip(const LinearProgram& program, const MipOptions& options);

}  // namespace recur::lp
