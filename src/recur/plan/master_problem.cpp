#include "recur/plan/master_problem.h"

#include <algorithm>
#include <cmath>

namespace recur::plan {

using scenario::PlanProblem;

namespace {

constexpr int kConvexity = 0, kWindow = 1, kOccupancy = 2, kSwap = 3, kLink = 4, kCut = 5;

uint64_t path_hash(int robot, const RobotPath& path) {
  uint64_t h = 1469598103934665603ULL ^ static_cast<uint64_t>(robot);
  auto mix = [&](uint64_t v) { h = (h ^ v) * 1099511628211ULL; };
  mix(static_cast<uint64_t>(path.start_charge));
  for (int p : path.place) mix(static_cast<uint64_t>(p) + 7);
  return h;
}

bool conflicts(const RobotPath& a, const RobotPath& b, int T) {
  for (int t = 1; t < T; ++t)
    if (a.place[t] == b.place[t]) return true;
  for (int t = 0; t < T; ++t)
    if (a.place[t] != a.place[t + 1] && a.place[t] == b.place[t + 1] &&
        a.place[t + 1] == b.place[t])
      return true;
  return false;
}

}  // namespace

MasterProblem::MasterProblem(const PlanProblem& problem, RoomCover cover, double penalty,
                             std::vector<VisitCut> cuts)
    : problem_(problem), cover_(std::move(cover)), penalty_(penalty), cuts_(std::move(cuts)) {
  const int k = static_cast<int>(problem.robots.size());
  const int T = problem.period;
  const int P = static_cast<int>(problem.places.size());
  auto add_row = [&](double lo, double hi, int kind) {
    mirror_.add_row(lo, hi);
    row_kind_.push_back(kind);
    return lp_.add_row(lo, hi);
  };
  for (int r = 0; r < k; ++r) add_row(1, 1, kConvexity);
  window_of_room_.assign(problem.rooms.size(), {});
  presence_row_.assign(static_cast<size_t>(T + 1) * P, -1);
  arrival_row_.assign(static_cast<size_t>(T + 1) * P, -1);
  for (size_t w = 0; w < cover_.windows.size(); ++w) {
    window_row_.push_back(add_row(1, lp::kInfinity, kWindow));
    window_of_room_[cover_.windows[w].room].push_back(static_cast<int>(w));
  }
  // Link rows and columns for every (room, step) some window counts.
  std::vector<lp::Column> link_columns;
  for (size_t w = 0; w < cover_.windows.size(); ++w) {
    const CoverWindow& win = cover_.windows[w];
    const int pj = problem.rooms[win.room].place;
    for (size_t i = 0; i < win.steps.size(); ++i) {
      const size_t key = static_cast<size_t>(win.steps[i]) * P + pj;
      std::vector<int>& index = i == 0 ? presence_row_ : arrival_row_;
      if (index[key] < 0) {
        index[key] = add_row(-lp::kInfinity, 0, kLink);
        lp::Column c;
        c.upper = 1;
        c.rows = {index[key]};
        c.values = {1.0};
        link_columns.push_back(std::move(c));
      }
    }
  }
  // Each link row has exactly one link column, created in row order: find it by row.
  std::vector<int> link_of_row(row_kind_.size(), -1);
  for (size_t c = 0; c < link_columns.size(); ++c)
    link_of_row[link_columns[c].rows.front()] = static_cast<int>(c);
  for (size_t w = 0; w < cover_.windows.size(); ++w) {
    const CoverWindow& win = cover_.windows[w];
    const int pj = problem.rooms[win.room].place;
    for (size_t i = 0; i < win.steps.size(); ++i) {
      const size_t key = static_cast<size_t>(win.steps[i]) * P + pj;
      const int row = (i == 0 ? presence_row_ : arrival_row_)[key];
      lp::Column& c = link_columns[link_of_row[row]];
      c.rows.push_back(window_row_[w]);
      c.values.push_back(1.0);
    }
  }
  for (lp::Column& c : link_columns) {
    static_columns_.push_back(lp_.add_column(c));
    mirror_.add_column(std::move(c));
    paths_.push_back({-1, RobotPath{}});
  }
  for (size_t w = 0; w < cover_.windows.size(); ++w) {
    lp::Column a;
    a.cost = penalty_;
    a.rows = {window_row_[w]};
    a.values = {1.0};
    artificial_column_.push_back(lp_.add_column(a));
    mirror_.add_column(a);
    paths_.push_back({-1, RobotPath{}});
  }
  // A robot without a path: keeps the LP feasible when the occupancy and swap rows rule out
  // every path generated so far for some robot; pricing then finds compatible ones.
  for (int r = 0; r < k; ++r) {
    lp::Column a;
    a.cost = penalty_ * static_cast<double>(cover_.windows.size() + 1);
    a.rows = {r};
    a.values = {1.0};
    lp_.add_column(a);
    mirror_.add_column(a);
    paths_.push_back({-1, RobotPath{}});
  }
  // Visit cuts, each with an artificial column (like the windows') that keeps the LP feasible
  // before the paths that meet it are generated.
  cuts_of_place_.assign(P, {});
  for (size_t c = 0; c < cuts_.size(); ++c) {
    const double rhs = static_cast<double>(cuts_[c].rhs);
    cut_row_.push_back(add_row(rhs, lp::kInfinity, kCut));
    cuts_of_place_[problem.rooms[cuts_[c].room].place].push_back(static_cast<int>(c));
    lp::Column a;
    a.cost = penalty_;
    a.rows = {cut_row_.back()};
    a.values = {1.0};
    lp_.add_column(a);
    mirror_.add_column(a);
    paths_.push_back({-1, RobotPath{}});
  }
}

std::vector<double> MasterProblem::entries_for(const RobotPath& path,
                                               std::vector<int>& rows) const {
  std::vector<double> values;
  const int T = problem_.period;
  const int P = static_cast<int>(problem_.places.size());
  for (int t = 1; t <= T; ++t) {
    const size_t key = static_cast<size_t>(t) * P + path.place[t];
    if (presence_row_[key] >= 0) {
      rows.push_back(presence_row_[key]);
      values.push_back(-1.0);
    }
    if (path.place[t - 1] != path.place[t] && arrival_row_[key] >= 0) {
      rows.push_back(arrival_row_[key]);
      values.push_back(-1.0);
    }
  }
  if (!cuts_.empty()) {
    // A cut row counts a * arrivals + b * steps of the path in the cut's room.
    std::vector<int> arrivals(P, 0), steps(P, 0);
    for (int t = 1; t <= T; ++t) {
      ++steps[path.place[t]];
      if (path.place[t - 1] != path.place[t]) ++arrivals[path.place[t]];
    }
    for (int p = 0; p < P; ++p)
      for (int c : cuts_of_place_[p]) {
        const double v =
            static_cast<double>(cuts_[c].arrivals * arrivals[p] + cuts_[c].presence * steps[p]);
        if (v == 0) continue;
        rows.push_back(cut_row_[c]);
        values.push_back(v);
      }
  }
  for (int t = 0; t <= T; ++t) {
    auto o = occupancy_row_.find({t, path.place[t]});
    if (o != occupancy_row_.end()) {
      rows.push_back(o->second);
      values.push_back(1.0);
    }
    if (t < T && path.place[t] != path.place[t + 1]) {
      const int a = std::min(path.place[t], path.place[t + 1]);
      const int b = std::max(path.place[t], path.place[t + 1]);
      auto sw = swap_row_.find({t, a * P + b});
      if (sw != swap_row_.end()) {
        rows.push_back(sw->second);
        values.push_back(1.0);
      }
    }
  }
  return values;
}

MasterProblem::PathColumn MasterProblem::add_path(int robot, const RobotPath& path) {
  const uint64_t key = path_hash(robot, path);
  // A hash is not a proof of equality: a different path with the same hash is added.
  for (auto [it, end] = column_of_hash_.equal_range(key); it != end; ++it) {
    const auto& [r, known] = paths_[it->second];
    if (r == robot && known.start_charge == path.start_charge && known.place == path.place)
      return {it->second, false};
  }
  lp::Column c;
  c.cost = static_cast<double>(path.energy);
  c.upper = 1;
  c.integer = true;
  c.rows.push_back(robot);
  c.values.push_back(1.0);
  const std::vector<double> more = entries_for(path, c.rows);
  c.values.insert(c.values.end(), more.begin(), more.end());
  const int column = lp_.add_column(c);
  mirror_.add_column(std::move(c));
  paths_.push_back({robot, path});
  column_of_hash_.emplace(key, column);
  for (int f : fixed_)
    if (paths_[f].first == robot || conflicts(paths_[f].second, path, problem_.period)) {
      lp_.set_column_bounds(column, 0, 0);
      switched_off_.push_back(column);
      break;
    }
  return {column, true};
}

lp::LpSolution MasterProblem::solve_lp(double time_limit_s) {
  lp::LpSolution s = lp_.solve(time_limit_s);
  duals_ = s.duals;
  for (size_t i = 0; i < duals_.size(); ++i) {
    if (row_kind_[i] == kWindow || row_kind_[i] == kCut) duals_[i] = std::max(0.0, duals_[i]);
    if (row_kind_[i] == kOccupancy || row_kind_[i] == kSwap || row_kind_[i] == kLink)
      duals_[i] = std::min(0.0, duals_[i]);
  }
  return s;
}

int MasterProblem::separate(const std::vector<double>& values, double tolerance) {
  const int T = problem_.period;
  const int P = static_cast<int>(problem_.places.size());
  std::map<std::pair<int, int>, double> occupancy, swaps;
  for (size_t col = 0; col < paths_.size() && col < values.size(); ++col) {
    if (paths_[col].first < 0 || values[col] <= tolerance) continue;
    const RobotPath& path = paths_[col].second;
    for (int t = 1; t < T; ++t) {
      occupancy[std::make_pair(t, path.place[t])] += values[col];
      if (path.place[t] != path.place[t + 1]) {
        const int a = std::min(path.place[t], path.place[t + 1]);
        const int b = std::max(path.place[t], path.place[t + 1]);
        swaps[std::make_pair(t, a * P + b)] += values[col];
      }
    }
    if (path.place[0] != path.place[1]) {
      const int a = std::min(path.place[0], path.place[1]);
      const int b = std::max(path.place[0], path.place[1]);
      swaps[std::make_pair(0, a * P + b)] += values[col];
    }
  }
  int added = 0;
  auto add = [&](std::map<std::pair<int, int>, int>& index, const std::pair<int, int>& key,
                 int kind) {
    if (index.count(key)) return;
    std::vector<int> cols;
    std::vector<double> ones;
    for (size_t col = 0; col < paths_.size(); ++col) {
      if (paths_[col].first < 0) continue;
      const RobotPath& path = paths_[col].second;
      const int t = key.first;
      bool hit;
      if (kind == kOccupancy) {
        hit = path.place[t] == key.second;
      } else {
        const int a = std::min(path.place[t], path.place[t + 1]);
        const int b = std::max(path.place[t], path.place[t + 1]);
        hit = a != b && a * P + b == key.second;
      }
      if (hit) {
        cols.push_back(static_cast<int>(col));
        ones.push_back(1.0);
      }
    }
    const int row = lp_.add_row(-lp::kInfinity, 1, cols, ones);
    mirror_.add_row(-lp::kInfinity, 1);
    for (size_t i = 0; i < cols.size(); ++i) {
      mirror_.columns[cols[i]].rows.push_back(row);
      mirror_.columns[cols[i]].values.push_back(1.0);
    }
    row_kind_.push_back(kind);
    index[key] = row;
    ++added;
  };
  for (const auto& [key, sum] : occupancy)
    if (sum > 1 + tolerance) add(occupancy_row_, key, kOccupancy);
  for (const auto& [key, sum] : swaps)
    if (sum > 1 + tolerance) add(swap_row_, key, kSwap);
  return added;
}

void MasterProblem::prices(StepPrices& out) const {
  out.clear();
  const int P = out.places;
  if (duals_.empty()) return;
  // A path's entry in a link row is -1, so its reduced cost gains the row's dual (<= 0).
  for (size_t key = 0; key < presence_row_.size(); ++key) {
    if (presence_row_[key] >= 0) out.at[key] += duals_[presence_row_[key]];
    if (arrival_row_[key] >= 0) out.arrive[key] += duals_[arrival_row_[key]];
  }
  const int T = problem_.period;
  for (size_t c = 0; c < cuts_.size(); ++c) {
    const double y = duals_[cut_row_[c]];
    if (y == 0) continue;
    const int pj = problem_.rooms[cuts_[c].room].place;
    for (int t = 1; t <= T; ++t) {
      out.at[static_cast<size_t>(t) * P + pj] -= y * static_cast<double>(cuts_[c].presence);
      out.arrive[static_cast<size_t>(t) * P + pj] -= y * static_cast<double>(cuts_[c].arrivals);
    }
  }
  for (const auto& [key, row] : occupancy_row_)
    out.at[static_cast<size_t>(key.first) * P + key.second] -= duals_[row];
  for (const auto& [key, row] : swap_row_) {
    const int a = key.second / P, b = key.second % P;
    const auto& da = problem_.doors[a];
    const auto& db = problem_.doors[b];
    const size_t base = static_cast<size_t>(key.first) * out.door_slots;
    const auto ia = std::find(da.begin(), da.end(), b) - da.begin();
    const auto ib = std::find(db.begin(), db.end(), a) - db.begin();
    out.move[base + out.door_offset[a] + ia] -= duals_[row];
    out.move[base + out.door_offset[b] + ib] -= duals_[row];
  }
}

double MasterProblem::row_sum_duals() const {
  double sum = 0;
  for (size_t i = 0; i < duals_.size(); ++i)
    if (row_kind_[i] == kWindow || row_kind_[i] == kOccupancy || row_kind_[i] == kSwap)
      sum += duals_[i];  // each of these rows has the bound 1; link rows have 0
  for (size_t c = 0; c < cuts_.size(); ++c)
    sum += duals_[cut_row_[c]] * static_cast<double>(cuts_[c].rhs);
  return sum;
}

double MasterProblem::lagrangian_bound(const std::vector<double>& cheapest) const {
  double sum = row_sum_duals();
  // A margin for rounding (docs/large-scale-method.md, "Sound rounding"): every dual enters
  // at most 2T + 1 prices of each robot's programme, and each price is added at most once
  // per step, so k * 1e-9 of these magnitudes bounds the floating-point error for T < 1e6.
  double magnitude = 1;
  for (size_t i = 0; i < duals_.size(); ++i) {
    double rhs = 1;
    if (row_kind_[i] == kCut) rhs = 0;  // counted below with its right-hand side
    magnitude += std::abs(duals_[i]) * (rhs + 2.0 * problem_.period + 1);
  }
  for (size_t c = 0; c < cuts_.size(); ++c)
    magnitude += std::abs(duals_[cut_row_[c]]) *
                 static_cast<double>(cuts_[c].rhs +
                                     (cuts_[c].arrivals + cuts_[c].presence) * 2 * problem_.period);
  for (double c : cheapest) {
    sum += c;
    magnitude += std::abs(c);
  }
  // The link columns live in [0, 1]: each adds its reduced cost where that is negative.
  for (int col : static_columns_) {
    const lp::Column& c = mirror_.columns[col];
    double rc = c.cost;
    for (size_t i = 0; i < c.rows.size(); ++i) rc -= duals_[c.rows[i]] * c.values[i];
    sum += std::min(0.0, rc);
  }
  return sum - 1e-9 * static_cast<double>(problem_.robots.size()) * magnitude;
}

void MasterProblem::fix(int column) {
  const int robot = paths_[column].first;
  const RobotPath& path = paths_[column].second;
  fixed_.push_back(column);
  for (size_t c = 0; c < paths_.size(); ++c) {
    const int r = paths_[c].first;
    if (r < 0 || static_cast<int>(c) == column) continue;
    if (r == robot || conflicts(paths_[c].second, path, problem_.period)) {
      lp_.set_column_bounds(static_cast<int>(c), 0, 0);
      switched_off_.push_back(static_cast<int>(c));
    }
  }
}

bool MasterProblem::conflict_free(const std::vector<int>& columns) const {
  for (size_t a = 0; a < columns.size(); ++a)
    for (size_t b = a + 1; b < columns.size(); ++b)
      if (conflicts(paths_[columns[a]].second, paths_[columns[b]].second, problem_.period))
        return false;
  return true;
}

void MasterProblem::undo_fixing() {
  for (int c : switched_off_) lp_.set_column_bounds(c, 0, 1);
  switched_off_.clear();
  fixed_.clear();
}

void MasterProblem::forbid_fixed(StepPrices& prices) const {
  for (int column : fixed_) forbid_path(problem_, paths_[column].second, prices);
}

void MasterProblem::complete_links(std::vector<double>& values) const {
  values.resize(mirror_.columns.size(), 0.0);
  std::vector<double> activity(mirror_.rows.size(), 0.0);
  for (size_t c = 0; c < paths_.size(); ++c) {
    if (paths_[c].first < 0 || values[c] == 0) continue;
    const lp::Column& col = mirror_.columns[c];
    for (size_t i = 0; i < col.rows.size(); ++i) activity[col.rows[i]] += col.values[i] * values[c];
  }
  // A link row reads u - (robots there) <= 0: u may be 1 where the paths give -1 or less.
  for (int c : static_columns_) {
    const int row = mirror_.columns[c].rows.front();
    values[c] = activity[row] <= -1 + 1e-9 ? 1.0 : 0.0;
  }
}

lp::LinearProgram MasterProblem::as_mip() const { return mirror_; }

std::vector<int> MasterProblem::chosen(const std::vector<double>& values) const {
  std::vector<int> out(problem_.robots.size(), -1);
  for (size_t col = 0; col < paths_.size() && col < values.size(); ++col)
    if (paths_[col].first >= 0 && values[col] > 0.5) out[paths_[col].first] = static_cast<int>(col);
  return out;
}

double MasterProblem::uncovered(const std::vector<double>& values) const {
  double sum = 0;
  for (int col : artificial_column_)
    if (col < static_cast<int>(values.size())) sum += values[col];
  return sum;
}

std::vector<int> MasterProblem::uncovered_windows(const std::vector<double>& values) const {
  std::vector<int> out;
  for (size_t w = 0; w < artificial_column_.size(); ++w)
    if (artificial_column_[w] < static_cast<int>(values.size()) &&
        values[artificial_column_[w]] > 1e-6)
      out.push_back(static_cast<int>(w));
  return out;
}

}  // namespace recur::plan
