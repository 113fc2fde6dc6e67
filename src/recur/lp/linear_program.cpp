#include "recur/lp/linear_program.h"

#include <utility>

namespace recur::lp {

int LinearProgram::add_row(double lower, double upper) {
  rows.push_back({lower, upper});
  return static_cast<int>(rows.size()) - 1;
}

int LinearProgram::add_column(Column column) {
  columns.push_back(std::move(column));
  return static_cast<int>(columns.size()) - 1;
}

const char* to_string(Status status) {
  switch (status) {
    case Status::Optimal: return "optimal";
    case Status::Feasible: return "feasible";
    case Status::Infeasible: return "infeasible";
    case Status::Unbounded: return "unbounded";
    case Status::Limit: return "limit";
    case Status::Error: return "error";
  }
  return "error";
}

}  // namespace recur::lp
