// exact_vertex: the floating-point simplex names a basis; here the basis's vertex and duals are
// solved again over the rationals (dense Gaussian elimination on the non-basic rows), so that
// feasibility, optimality and the objective's sign are known exactly for the program as given.
#include <gmpxx.h>

#include <charconv>
#include <string>

#include "recur/lp/linear_program.h"

namespace recur::lp {

namespace {

using Matrix = std::vector<std::vector<mpq_class>>;

// The shortest decimal that rounds to x, as a rational: 0.1 is read as 1/10, not as the binary
// fraction nearest to it, so that data written in decimal (probabilities, bounds) keep the
// relations they have in decimal (0.6 * 0.2 + 0.5 * 0.8 = 0.52).
mpq_class decimal(double x) {
  char buf[64];
  auto res = std::to_chars(buf, buf + sizeof buf, x);
  std::string text(buf, res.ptr);
  bool negative = false;
  size_t i = 0;
  if (i < text.size() && text[i] == '-') {
    negative = true;
    ++i;
  }
  std::string digits;
  long exponent = 0;
  for (; i < text.size() && text[i] != 'e'; ++i) {
    if (text[i] == '.') continue;
    digits += text[i];
    if (text.find('.') != std::string::npos && i > text.find('.')) --exponent;
  }
  if (i < text.size()) exponent += std::stol(text.substr(i + 1));
  mpq_class q(mpz_class(digits.empty() ? "0" : digits, 10));
  mpz_class ten = 10, power;
  mpz_pow_ui(power.get_mpz_t(), ten.get_mpz_t(),
             static_cast<unsigned long>(exponent < 0 ? -exponent : exponent));
  if (exponent < 0)
    q /= power;
  else
    q *= power;
  q.canonicalize();
  return negative ? mpq_class(-q) : q;
}

// Solves a x = b in place (a is k x k); false if singular.
bool gauss(Matrix a, std::vector<mpq_class>& b) {
  const size_t k = b.size();
  for (size_t c = 0; c < k; ++c) {
    size_t p = c;
    while (p < k && sgn(a[p][c]) == 0) ++p;
    if (p == k) return false;
    std::swap(a[p], a[c]);
    std::swap(b[p], b[c]);
    for (size_t r = 0; r < k; ++r) {
      if (r == c || sgn(a[r][c]) == 0) continue;
      const mpq_class f = a[r][c] / a[c][c];
      for (size_t j = c; j < k; ++j)
        if (sgn(a[c][j]) != 0) a[r][j] -= f * a[c][j];
      b[r] -= f * b[c];
    }
  }
  for (size_t r = 0; r < k; ++r) b[r] /= a[r][r];
  return true;
}

bool finite(double x) { return x > -kInfinity && x < kInfinity; }

}  // namespace

std::optional<ExactVertex> exact_vertex(const LinearProgram& program, const LpSolution& solution,
                                        size_t max_size) {
  const size_t n = program.columns.size(), m = program.rows.size();
  if (solution.column_basis.size() != n || solution.row_basis.size() != m) return std::nullopt;
  std::vector<int> row_at(m, -1), col_at(n, -1);  // local index of non-basic rows / basic columns
  std::vector<size_t> rows, cols;
  for (size_t i = 0; i < m; ++i) {
    const BasisStatus st = solution.row_basis[i];
    if (st == BasisStatus::Basic) continue;
    if (st != BasisStatus::AtLower && st != BasisStatus::AtUpper) return std::nullopt;
    row_at[i] = static_cast<int>(rows.size());
    rows.push_back(i);
  }
  std::vector<mpq_class> x(n);
  for (size_t j = 0; j < n; ++j) {
    const Column& c = program.columns[j];
    switch (solution.column_basis[j]) {
      case BasisStatus::Basic:
        col_at[j] = static_cast<int>(cols.size());
        cols.push_back(j);
        break;
      case BasisStatus::AtLower:
        if (!finite(c.lower)) return std::nullopt;
        x[j] = decimal(c.lower);
        break;
      case BasisStatus::AtUpper:
        if (!finite(c.upper)) return std::nullopt;
        x[j] = decimal(c.upper);
        break;
      case BasisStatus::Free:
        x[j] = 0;
        break;
      case BasisStatus::Other:
        return std::nullopt;
    }
  }
  const size_t k = rows.size();
  if (cols.size() != k || k > max_size) return std::nullopt;
  // Primal: A[rows, cols] x_B = bound(rows) - A[rows, non-basic] x_N.
  Matrix a(k, std::vector<mpq_class>(k));
  std::vector<mpq_class> rhs(k);
  for (size_t r = 0; r < k; ++r) {
    const Row& row = program.rows[rows[r]];
    rhs[r] = decimal(solution.row_basis[rows[r]] == BasisStatus::AtLower ? row.lower : row.upper);
    if (!finite(solution.row_basis[rows[r]] == BasisStatus::AtLower ? row.lower : row.upper))
      return std::nullopt;
  }
  for (size_t j = 0; j < n; ++j) {
    const Column& c = program.columns[j];
    for (size_t e = 0; e < c.rows.size(); ++e) {
      const int r = row_at[static_cast<size_t>(c.rows[e])];
      if (r < 0) continue;
      if (col_at[j] >= 0)
        a[static_cast<size_t>(r)][static_cast<size_t>(col_at[j])] += decimal(c.values[e]);
      else if (sgn(x[j]) != 0)
        rhs[static_cast<size_t>(r)] -= decimal(c.values[e]) * x[j];
    }
  }
  std::vector<mpq_class> xb = rhs;
  if (!gauss(a, xb)) return std::nullopt;
  for (size_t c = 0; c < k; ++c) x[cols[c]] = xb[c];

  ExactVertex out;
  out.feasible = true;
  std::vector<mpq_class> activity(m);
  mpq_class objective = 0;
  for (size_t j = 0; j < n; ++j) {
    const Column& c = program.columns[j];
    if (finite(c.lower) && x[j] < decimal(c.lower)) out.feasible = false;
    if (finite(c.upper) && x[j] > decimal(c.upper)) out.feasible = false;
    if (sgn(x[j]) == 0) continue;
    objective += decimal(c.cost) * x[j];
    for (size_t e = 0; e < c.rows.size(); ++e)
      activity[static_cast<size_t>(c.rows[e])] += decimal(c.values[e]) * x[j];
  }
  for (size_t i = 0; i < m; ++i) {
    if (finite(program.rows[i].lower) && activity[i] < decimal(program.rows[i].lower))
      out.feasible = false;
    if (finite(program.rows[i].upper) && activity[i] > decimal(program.rows[i].upper))
      out.feasible = false;
  }
  out.objective_sign = sgn(objective);
  out.objective = objective.get_d();

  // Dual: y on the non-basic rows with y.A[rows, cols] = c_B; then the signs of y and of the
  // reduced costs c_j - y.A_j decide optimality (a minimisation).
  Matrix at(k, std::vector<mpq_class>(k));
  for (size_t r = 0; r < k; ++r)
    for (size_t c = 0; c < k; ++c) at[c][r] = a[r][c];
  std::vector<mpq_class> y(k);
  for (size_t c = 0; c < k; ++c) y[c] = decimal(program.columns[cols[c]].cost);
  if (!gauss(at, y)) return out;
  out.optimal = true;
  for (size_t r = 0; r < k; ++r) {
    const Row& row = program.rows[rows[r]];
    if (row.lower == row.upper) continue;
    const bool at_lower = solution.row_basis[rows[r]] == BasisStatus::AtLower;
    if ((at_lower && sgn(y[r]) < 0) || (!at_lower && sgn(y[r]) > 0)) out.optimal = false;
  }
  for (size_t j = 0; j < n && out.optimal; ++j) {
    if (col_at[j] >= 0) continue;
    const Column& c = program.columns[j];
    mpq_class d = decimal(c.cost);
    for (size_t e = 0; e < c.rows.size(); ++e) {
      const int r = row_at[static_cast<size_t>(c.rows[e])];
      if (r >= 0) d -= y[static_cast<size_t>(r)] * decimal(c.values[e]);
    }
    if (c.lower == c.upper) continue;
    switch (solution.column_basis[j]) {
      case BasisStatus::AtLower:
        out.optimal = sgn(d) >= 0;
        break;
      case BasisStatus::AtUpper:
        out.optimal = sgn(d) <= 0;
        break;
      default:
        out.optimal = sgn(d) == 0;
        break;
    }
  }
  return out;
}

}  // namespace recur::lp
