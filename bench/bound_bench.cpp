// The large-scale method's Lagrangian bound alone (subgradient.h) on a scenario: the bound
// after each improvement, with its step and time, for tuning the dual method.
// Usage: recur_bound_bench SCENARIO.yaml [seconds] [upper-bound] [warm [share]] [options]
// Options (experiments with the rows of row_cuts.h and count_rows.h, after the first run):
//   rows:N:M:K     N rounds of subset-row cut separation, at most K cuts, each robot pricing at
//                  most M exactly (select_row_cuts), each round as long as the first run,
//                  resumed from the best multipliers
//   rooms=R5,R15   with rows: only these rooms' cuts, carried by every robot
//   counts:S:O:M   capped count rows on each part's S farthest rooms, intervals from offset O,
//                  each robot carrying its own part's family and M - 1 more
//   scan           the Lagrangian value at the first run's multipliers with the new rows'
//                  multipliers all at mu, for a few mu
//   paths          each robot's distinct priced paths over the last 200 steps
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "bench_args.h"
#include "recur/plan/cover_windows.h"
#include "recur/plan/patrol.h"
#include "recur/plan/row_cuts.h"
#include "recur/plan/subgradient.h"
#include "recur/plan/visit_cuts.h"
#include "recur/plan/warm_start.h"

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr,
                 "usage: recur_bound_bench SCENARIO.yaml [seconds] [upper-bound] [warm [share]]\n");
    return 2;
  }
  const std::optional<recur::scenario::PlanProblem> read = recur::bench::read_problem(argv[1]);
  if (!read) return 2;
  const recur::scenario::PlanProblem& problem = *read;
  const recur::plan::RoomCover cover = recur::plan::cover_windows(problem);
  recur::plan::SubgradientOptions so;
  so.time_limit_s = argc > 2 ? std::atof(argv[2]) : 20;
  so.upper_bound = argc > 3 ? std::atof(argv[3]) : 0;
  so.threads = 2;
  so.cuts = recur::plan::visit_cuts(problem, cover);
  const auto t0 = std::chrono::steady_clock::now();
  // "warm": start from each robot alone with its patrol part's rooms (warm_start.h).
  if (argc > 4 && std::string(argv[4]) == "warm") {
    const recur::plan::PatrolPlan patrol = recur::plan::patrol_schedule(problem, cover);
    if (patrol.paths) {
      std::vector<double> upper;
      for (const auto& p : *patrol.paths) upper.push_back(static_cast<double>(p.energy));
      recur::plan::WarmStartOptions wo;
      wo.time_limit_s = (argc > 5 ? std::atof(argv[5]) : 0.25) * so.time_limit_s;
      wo.threads = so.threads;
      so.start = recur::plan::part_multipliers(problem, cover, so.cuts, patrol.owner, upper, wo);
      so.time_limit_s -= wo.time_limit_s;
      const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      std::printf("warm start from the patrols' parts in %.2f s\n", s);
    }
  }
  so.on_better = [&](int step, double bound) {
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::printf("step %5d  %7.2f s  bound %.2f\n", step, s, bound);
  };
  // scan: the Lagrangian value of options `o` at the multipliers `start` (one step, silent).
  auto value_at = [&](const recur::plan::SubgradientOptions& o, std::vector<double> start) {
    recur::plan::SubgradientOptions one = o;
    one.max_steps = 1;
    one.on_better = nullptr;
    one.on_step = nullptr;
    one.start = std::move(start);
    return recur::plan::subgradient_bound(problem, cover, one).bound;
  };
  std::vector<std::vector<recur::plan::RobotPath>> history;
  so.on_step = [&](const std::vector<recur::plan::RobotPath>& paths) {
    history.push_back(paths);
    if (history.size() > 200) history.erase(history.begin());
  };
  int rounds = 0, per_robot = 1, per_round = 10;
  recur::bench::colon_ints(argc, argv, "rows:", rounds, per_robot, per_round);
  std::string only_rooms;
  bool scan = false, paths_seen = false;
  for (int i = 2; i < argc; ++i) {
    const std::string a = argv[i];
    if (a.rfind("rooms=", 0) == 0) only_rooms = a.substr(6);
    if (a == "scan") scan = true;
    if (a == "paths") paths_seen = true;
  }
  int fam_size = 0, fam_offset = 0, fam_per_robot = 2;
  recur::bench::colon_ints(argc, argv, "counts:", fam_size, fam_offset, fam_per_robot);
  recur::plan::SubgradientResult sg = recur::plan::subgradient_bound(problem, cover, so);
  // counts:SIZE:OFFSET:M: capped count rows (count_rows.h) on each part's SIZE farthest rooms,
  // each robot carrying its own part's family and the M - 1 it touched most, for another run
  // as long as the first, resumed from its multipliers.
  if (fam_size > 0) {
    const recur::plan::PatrolPlan patrol = recur::plan::patrol_schedule(problem, cover);
    so.count_families =
        recur::plan::part_count_families(problem, cover, patrol.owner, fam_size, fam_offset);
    so.count_tracking.assign(problem.robots.size(), {});
    for (size_t b = 0; b < problem.robots.size(); ++b) {
      std::vector<std::pair<double, int>> touch;
      for (size_t f = 0; f < so.count_families.size(); ++f) {
        const auto& fam = so.count_families[f];
        double sum = 0;
        for (const auto& st : history)
          for (size_t i = 0; i < fam.intervals.size(); ++i)
            sum += recur::plan::count_visits(problem, fam, i, st[b]);
        const bool own = patrol.owner[problem.rooms[fam.rooms[0]].place] == static_cast<int>(b);
        touch.emplace_back(own ? -1e18 : -sum, static_cast<int>(f));
      }
      std::sort(touch.begin(), touch.end());
      for (size_t i = 0; i < touch.size() && static_cast<int>(i) < fam_per_robot; ++i)
        if (touch[i].first < 0) so.count_tracking[b].push_back(touch[i].second);
      std::printf("%s counts families", problem.robots[b].name.c_str());
      for (int f : so.count_tracking[b]) std::printf(" %d", f);
      std::printf("\n");
    }
    for (const auto& fam : so.count_families) {
      std::printf("family:");
      for (int j : fam.rooms)
        std::printf(" %s", problem.places[problem.rooms[j].place].name.c_str());
      for (const auto& [a, b] : fam.intervals) std::printf(" [%d,%d]", a, b);
      std::printf("\n");
    }
    so.start = sg.multipliers;
    if (scan) {
      size_t rows = 0;
      for (const auto& fam : so.count_families) rows += fam.intervals.size();
      for (double mu : {0.0, 0.5, 1.0, 2.0, 4.0, 8.0, 16.0, 32.0}) {
        std::vector<double> start = so.start;
        start.resize(sg.multipliers.size() + rows, mu);
        std::printf("  rho %.2f: value %.3f\n", mu, value_at(so, start));
      }
    }
    history.clear();
    const recur::plan::SubgradientResult next = recur::plan::subgradient_bound(problem, cover, so);
    std::printf("with count rows: bound %.2f (%d steps)\n", next.bound, next.steps);
    if (next.bound > sg.bound) sg = next;
  }
  for (int round = 0; round < rounds; ++round) {
    recur::plan::RowCutSelection pick;
    if (only_rooms.empty()) {
      pick = recur::plan::select_row_cuts(problem, cover, history,
                                          recur::plan::patrol_schedule(problem, cover).owner,
                                          per_robot, per_round);
    } else {  // rooms=A,B: the most violated cut of each, carried by every robot
      const std::string list = "," + only_rooms + ",";
      for (const auto& c : recur::plan::separate_row_cuts(problem, cover, history, {}, 1 << 20))
        if (list.find("," + problem.places[problem.rooms[c.room].place].name + ",") !=
                std::string::npos &&
            static_cast<int>(pick.cuts.size()) < per_round)
          pick.cuts.push_back(c);
      pick.tracking.assign(problem.robots.size(), {});
      for (auto& t : pick.tracking)
        for (size_t c = 0; c < pick.cuts.size() && static_cast<int>(c) < per_robot; ++c)
          t.push_back(static_cast<int>(c));
    }
    const auto& found = pick.cuts;
    for (const auto& c : found) {
      std::printf("row cut on %s, windows from steps",
                  problem.places[problem.rooms[c.room].place].name.c_str());
      for (int w : c.windows) std::printf(" %d", cover.windows[w].steps.front());
      std::printf("\n");
    }
    if (found.empty()) break;
    so.row_cuts = found;
    so.row_tracking = pick.tracking;
    for (size_t b = 0; b < so.row_tracking.size(); ++b) {
      std::printf("%s tracks", problem.robots[b].name.c_str());
      for (int c : so.row_tracking[b])
        std::printf(" %s", problem.places[problem.rooms[so.row_cuts[c].room].place].name.c_str());
      std::printf("\n");
    }
    const size_t old_size = sg.multipliers.size();
    so.start = sg.multipliers;
    so.start.resize(cover.windows.size() + so.cuts.size() + so.row_cuts.size(), 0.0);
    // scan: the Lagrangian value at the best multipliers with every row cut's at mu.
    if (scan) {
      for (double mu : {0.0, 0.25, 0.5, 1.0, 2.0, 4.0, 8.0, 16.0}) {
        std::vector<double> start = so.start;
        for (size_t c = old_size; c < start.size(); ++c) start[c] = mu;
        std::printf("  mu %.2f: value %.3f\n", mu, value_at(so, start));
      }
    }
    history.clear();
    recur::plan::SubgradientResult next = recur::plan::subgradient_bound(problem, cover, so);
    std::printf("round %d: %zu row cuts, bound %.2f (%d steps)\n", round + 1, so.row_cuts.size(),
                next.bound, next.steps);
    {
      const size_t base = cover.windows.size() + so.cuts.size();
      for (size_t c = 0; c < so.row_cuts.size(); ++c) {
        double lhs = 0;
        for (const auto& st : history)
          for (size_t b = 0; b < st.size(); ++b)
            lhs += recur::plan::row_cut_coefficient(problem, cover, so.row_cuts[c], st[b]);
        std::printf("  cut %zu mu %.3f (best) avg lhs %.3f\n", c,
                    next.multipliers.size() > base + c ? next.multipliers[base + c] : -1.0,
                    history.empty() ? 0.0 : lhs / history.size());
      }
    }
    if (next.bound > sg.bound || next.multipliers.size() != sg.multipliers.size())
      sg = next;
    else
      sg.multipliers.resize(so.start.size(), 0.0);
  }
  // paths: each robot's distinct paths over the last 200 steps, with their counts.
  if (paths_seen) {
    for (size_t b = 0; b < problem.robots.size(); ++b) {
      std::map<std::string, int> seen;
      for (const auto& step : history) {
        const auto& place = step[b].place;
        std::string desc = "E" + std::to_string(step[b].energy) + ":";
        for (int t = 0; t <= problem.period; ++t) {
          if (problem.places[place[t]].is_charger) continue;
          int e = t;
          while (e <= problem.period && !problem.places[place[e]].is_charger) ++e;
          std::string rooms;
          for (int u = t; u < e; ++u)
            if (rooms.find(problem.places[place[u]].name) == std::string::npos &&
                problem.places[place[u]].name[0] == 'R')
              rooms += problem.places[place[u]].name + ".";
          desc += " [" + std::to_string(t) + "+" + std::to_string(e - t) + " " + rooms + "->" +
                  (e <= problem.period ? problem.places[place[e]].name : "?") + "]";
          t = e;
        }
        ++seen[desc];
      }
      for (const auto& [desc, n] : seen)
        std::printf("%s x%d %s\n", problem.robots[b].name.c_str(), n, desc.c_str());
    }
  }
  // What the relaxation does at the best multipliers: each robot's excursions off the
  // chargers (first step, length, the charger it ends on, the part of the building it visits).
  for (size_t b = 0; b < sg.paths.size(); ++b) {
    const auto& place = sg.paths[b].place;
    std::printf("%s (energy %lld):", problem.robots[b].name.c_str(),
                static_cast<long long>(sg.paths[b].energy));
    for (int t = 0; t <= problem.period; ++t) {
      if (problem.places[place[t]].is_charger) continue;
      int e = t;
      while (e <= problem.period && !problem.places[place[e]].is_charger) ++e;
      std::printf(" [%d+%d %s..%s->%s]", t, e - t, problem.places[place[t]].name.c_str(),
                  problem.places[place[e - 1]].name.c_str(),
                  e <= problem.period ? problem.places[place[e]].name.c_str() : "?");
      t = e;
    }
    std::printf("\n");
  }
  std::printf("final: %d steps, bound %.2f (%zu windows, %zu cuts)\n", sg.steps, sg.bound,
              cover.windows.size(), so.cuts.size());
  return 0;
}
