#include "recur/solve/exact/linear_solve.h"

#include "recur/base/error.h"

namespace recur::solve::exact {

QVec solve_fixed_point(std::vector<QRow> rows, QVec b) {
  const auto n = static_cast<uint32_t>(rows.size());
  RECUR_REQUIRE(b.size() == n, "solve_fixed_point: sizes differ");
  // Rows that mention each unknown (may hold stale entries; checked on use).
  std::vector<std::vector<uint32_t>> users(n);
  for (uint32_t i = 0; i < n; ++i)
    for (const auto& [j, v] : rows[i]) users[j].push_back(i);
  std::vector<bool> gone(n, false);
  for (uint32_t s = 0; s < n; ++s) {
    QRow& rs = rows[s];
    auto self = rs.find(s);
    if (self != rs.end()) {
      Rational d = Rational(1) - self->second;
      if (d.is_zero())
        throw Error::unsupported(
            "a singular linear system in exact mode (a set of states that never "
            "leaves itself)");
      rs.erase(self);
      for (auto& [j, v] : rs) v /= d;
      b[s] /= d;
    }
    gone[s] = true;
    std::vector<uint32_t> us;
    us.swap(users[s]);
    for (uint32_t t : us) {
      if (gone[t]) continue;
      auto it = rows[t].find(s);
      if (it == rows[t].end()) continue;  // a duplicate or stale entry
      Rational f = std::move(it->second);
      rows[t].erase(it);
      b[t] += f * b[s];
      for (const auto& [j, v] : rs) {
        auto [pos, inserted] = rows[t].try_emplace(j);
        pos->second += f * v;
        if (inserted) users[j].push_back(t);
      }
    }
  }
  // Row s now mentions only unknowns eliminated after s.
  QVec x(n);
  for (uint32_t s = n; s-- > 0;) {
    Rational v = b[s];
    for (const auto& [j, a] : rows[s]) v += a * x[j];
    x[s] = std::move(v);
  }
  return x;
}

}  // namespace recur::solve::exact
