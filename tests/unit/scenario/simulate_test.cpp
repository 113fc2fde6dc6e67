#include "recur/scenario/simulate.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <random>

#include "recur/scenario/generate.h"
#include "recur/scenario/schedule.h"
#include "support/recur_test.h"
#include "test_util.h"

namespace recur::scenario {
namespace {

using test::example;

// The schedule PRISM's g = 2 strategy gives on reduced_frtrans.prism (case-study
// msigma_frtrans_g2_omega.prism).
const char* kCaseStudySchedule =
    "C1 R1 C1 R1 R4 R1 R3 R1 C1 C1 R1 R2 R1 C1 C1 R1 R4 R1 R3 R1 C1 C1 R1 C1 C1";

Schedule one_robot(const Scenario& s, const std::string& places) {
  Schedule sc;
  size_t pos = 0;
  while (pos < places.size()) {
    size_t e = places.find(' ', pos);
    if (e == std::string::npos) e = places.size();
    sc.place.push_back({*s.find_place(places.substr(pos, e - pos))});
    pos = e + 1;
  }
  return sc;
}

Scenario reduced_charge2() {
  std::string text = test::slurp(recur::test::source_path("examples/reduced.yaml"));
  text.replace(text.find("charge: 4"), 9, "charge: 2");  // the example's rate is 4
  return test::from_text(text);
}

const RequirementResult& find(const SimulationResult& r, const std::string& id,
                              const std::string& subject) {
  for (const auto& q : r.requirements)
    if (q.id == id && q.subject == subject) return q;
  throw std::runtime_error("no requirement " + id + " " + subject);
}

TEST(Simulate, CaseStudyScheduleFailsCtAsPrismSays) {
  Scenario s = reduced_charge2();
  Schedule sc = one_robot(s, kCaseStudySchedule);
  Omega o{{6}, {2, 12, 6, 8}};
  auto r = simulate(s, sc, o);
  EXPECT_TRUE(r.legal);
  EXPECT_EQ(r.energy, 52);
  EXPECT_TRUE(find(r, "FR", "B1").holds);
  EXPECT_TRUE(find(r, "omegaR", "B1").holds);
  EXPECT_TRUE(find(r, "BC", "B1").holds);
  EXPECT_TRUE(find(r, "UT", "R1").holds);
  EXPECT_FALSE(find(r, "CT", "R2").holds);
  EXPECT_EQ(find(r, "CT", "R2").first_step, 0u);
  EXPECT_EQ(r.verdict, Verdict::Incorrect);
}

TEST(Simulate, AutoOmegaIsTheTightestFixedPoint) {
  Scenario s = reduced_charge2();
  Schedule sc = one_robot(s, kCaseStudySchedule);
  Omega o = resolve_omega(s, sc);
  EXPECT_EQ(o.robot_charge, std::vector<int64_t>{6});  // given in the file
  // R1, R3, R4: contamination since the last visit; R2 reaches its threshold however clean
  // it starts, so it starts clean and CT names the step.
  EXPECT_EQ(o.room_contamination, (std::vector<int64_t>{2, 0, 6, 8}));
  auto r = simulate(s, sc);
  EXPECT_EQ(find(r, "CT", "R2").first_step, 23u);
}

TEST(Simulate, MovesAlongDoorsOnly) {
  Scenario s = example("reduced");
  Schedule sc = one_robot(s, kCaseStudySchedule);
  sc.place[5] = {*s.find_place("R2")};  // R4 -> R2 has no door
  auto r = simulate(s, sc);
  EXPECT_FALSE(r.legal);
  EXPECT_EQ(find(r, "MOVE", "B1").first_step, 5u);
  EXPECT_EQ(find(r, "MOVE", "B1").detail, "B1 jumps from R4 to R2 without a door");
  EXPECT_EQ(r.verdict, Verdict::Incorrect);
}

TEST(Simulate, CollisionsAndSwaps) {
  Scenario s = example("school-two-robots");
  PlaceId c1 = *s.find_place("C1"), r1 = *s.find_place("R1"), c2 = *s.find_place("C2");
  Schedule sc;
  sc.place.assign(s.period() + 1, {c1, c2});
  sc.place[1] = {r1, c2};
  sc.place[2] = {c1, r1};  // B1 R1->C1 while B2 C2->R1: fine
  sc.place[3] = {r1, c1};  // swap through C1-R1
  auto r = simulate(s, sc);
  EXPECT_EQ(find(r, "MOVE", "B2").first_step, 3u);
  EXPECT_EQ(find(r, "MOVE", "B2").detail, "B2 and B1 swap places through the door R1-C1");
  sc.place[3] = {r1, r1};
  r = simulate(s, sc);
  EXPECT_EQ(find(r, "MOVE", "B2").detail, "B2 and B1 are both in R1");
}

// Random legal schedules: a random walk per robot that returns home.
Schedule random_walk(const Scenario& s, std::mt19937& rng) {
  const uint32_t T = s.period();
  Schedule sc;
  sc.place.assign(T + 1, std::vector<PlaceId>(s.robots.size()));
  for (size_t r = 0; r < s.robots.size(); ++r) {
    PlaceId p = s.robots[r].start;
    sc.place[0][r] = p;
    for (uint32_t t = 1; t <= T; ++t) {
      auto mv = s.moves_from(p);
      p = mv[rng() % mv.size()];
      sc.place[t][r] = p;
    }
  }
  return sc;
}

// A walk per robot that mostly keeps its battery and always comes home by T: it moves to
// places from which home is still reachable in time, goes back towards a charger before its
// charge (counted from its omega, or full for auto) runs out, and lingers on chargers; with probability `reckless`
// per step it ignores its charge, so that some walks run flat.
Schedule careful_walk(const Scenario& s, std::mt19937& rng, double reckless) {
  const uint32_t T = s.period();
  const size_t n = s.places.size();
  auto bfs = [&](const std::vector<PlaceId>& from) {
    std::vector<uint32_t> d(n, UINT32_MAX);
    std::vector<PlaceId> queue = from;
    for (PlaceId p : from) d[p] = 0;
    for (size_t i = 0; i < queue.size(); ++i)
      for (PlaceId q : s.moves_from(queue[i]))
        if (d[q] == UINT32_MAX) {
          d[q] = d[queue[i]] + 1;
          queue.push_back(q);
        }
    return d;
  };
  std::vector<PlaceId> chargers;
  for (const auto& c : s.chargers) chargers.push_back(c.place);
  const std::vector<uint32_t> to_charger = bfs(chargers);
  std::uniform_real_distribution<double> coin(0, 1);
  Schedule sc;
  sc.place.assign(T + 1, std::vector<PlaceId>(s.robots.size()));
  for (size_t r = 0; r < s.robots.size(); ++r) {
    const Robot& robot = s.robots[r];
    const std::vector<uint32_t> to_home = bfs({robot.start});
    PlaceId p = robot.start;
    int64_t c = robot.omega.value_or(robot.capacity);  // the worst state's charge
    sc.place[0][r] = p;
    for (uint32_t t = 1; t <= T; ++t) {
      std::vector<PlaceId> in_time, safe;
      for (PlaceId q : s.moves_from(p)) {
        if (to_home[q] > T - t) continue;
        in_time.push_back(q);
        if (s.is_charger(q) || c - robot.discharge * (1 + int64_t(to_charger[q])) > 0)
          safe.push_back(q);
      }
      const bool linger = s.is_charger(p) && c < robot.capacity && coin(rng) < 0.6 &&
                          std::find(in_time.begin(), in_time.end(), p) != in_time.end();
      const std::vector<PlaceId>& pick = coin(rng) < reckless || safe.empty() ? in_time : safe;
      p = linger ? p : pick[rng() % pick.size()];
      c = s.is_charger(p) ? std::min(robot.capacity, c + robot.charge)
                          : std::max<int64_t>(0, c - robot.discharge);
      sc.place[t][r] = p;
    }
  }
  return sc;
}

// How often each case occurs, so that a change to the walks or the scenarios cannot quietly
// make the checks vacuous (as tests/unit/solve/exact_test.cpp does).
struct Cases {
  std::map<std::string, int> count;
  void add(const std::string& name, bool happened) { count[name] += happened; }
  void expect_at_least(int min) const {
    for (const auto& [name, c] : count) {
      testing::Test::RecordProperty("cases: " + name, c);
      EXPECT_GE(c, min) << "the random schedules rarely give: " << name;
    }
  }
};

TEST(Simulate, WorstStateOfOmegaSuffices) {
  // Monotonicity (docs/worst-state.md): from any state of omega (robots home with charge >=
  // omega, rooms with contamination <= omega) the charges stay at least and the
  // contaminations at most those of the run from the worst state, at every step up to the
  // step where the worst run empties a battery (both runs stop there at the latest); if the
  // worst run never empties, neither does the other; and if the schedule is recurrent from
  // the worst state, it is from the other state too.
  auto variant = [](const std::string& name, const std::string& from, const std::string& to) {
    std::string text = test::slurp(recur::test::source_path("examples/" + name + ".yaml"));
    size_t at;
    while (!from.empty() && (at = text.find(from)) != std::string::npos)
      text.replace(at, from.size(), to);
    return test::from_text(text);
  };
  // Robot omega below the capacity (fixed and auto), so that start charges vary; buildings
  // without timetable and with thresholds above T, where careful walks are often recurrent;
  // two robots, whose runs stop together when one battery is empty.
  std::vector<Scenario> scenarios = {
      variant("reduced", "omega: 6}", "omega: 3}"),
      variant("reduced", ", omega: 6}", "}"),
      variant("reduced", "threshold: 12", "threshold: 30"),
      variant("school-two-robots", "omega: 4}", "omega: 2}"),
      variant("school-two-robots", "threshold: 12", "threshold: 30"),
  };
  for (size_t relaxed : {2, 4}) {
    for (auto& room : scenarios[relaxed].rooms) room.blocked_steps.clear();
    for (auto& robot : scenarios[relaxed].robots) robot.omega = 2;
  }
  std::mt19937 rng(7);
  Cases cases;
  const int kTrials = 4000, kStarts = 5;
  for (int trial = 0; trial < kTrials; ++trial) {
    const Scenario& s = scenarios[trial % scenarios.size()];
    const uint32_t T = s.period();
    // Mostly careful walks, some reckless ones, and some plain random walks (which nearly
    // always run flat).
    const Schedule sc = trial % 5 == 4 ? random_walk(s, rng)
                                       : careful_walk(s, rng, trial % 5 == 3 ? 0.3 : 0.0);
    const SimulationResult worst = simulate(s, sc);
    const Omega& o = worst.omega;
    const Trace& wt = worst.trace;
    const uint32_t last = wt.stopped ? *wt.stopped : T;
    for (int k = 0; k < kStarts; ++k) {
      Omega start = o;
      bool more_charge = false, less_dirt = false;
      for (size_t r = 0; r < s.robots.size(); ++r) {
        start.robot_charge[r] += static_cast<int64_t>(rng() % (s.robots[r].capacity - o.robot_charge[r] + 1));
        more_charge |= start.robot_charge[r] > o.robot_charge[r];
      }
      for (size_t i = 0; i < s.rooms.size(); ++i) {
        start.room_contamination[i] = static_cast<int64_t>(rng() % (o.room_contamination[i] + 1));
        less_dirt |= start.room_contamination[i] < o.room_contamination[i];
      }
      const Trace tr = run(s, sc, start);
      for (uint32_t t = 0; t <= last; ++t) {
        for (size_t r = 0; r < s.robots.size(); ++r) ASSERT_GE(tr.charge[t][r], wt.charge[t][r]) << t;
        for (size_t i = 0; i < s.rooms.size(); ++i)
          ASSERT_LE(tr.contamination[t][i], wt.contamination[t][i]) << t;
      }
      if (!wt.stopped) {
        ASSERT_FALSE(tr.stopped.has_value());
      }
      const bool recurrent = worst.verdict == Verdict::Recurrent;
      if (recurrent) {
        // Judge the run from `start` against the same omega.
        for (size_t r = 0; r < s.robots.size(); ++r) {
          EXPECT_GE(tr.charge[T][r], o.robot_charge[r]);
          for (uint32_t t = 0; t <= T; ++t) EXPECT_GT(tr.charge[t][r], 0);
        }
        for (size_t i = 0; i < s.rooms.size(); ++i) {
          EXPECT_LE(tr.contamination[T][i], o.room_contamination[i]);
          for (uint32_t t = 0; t <= T; ++t) EXPECT_LT(tr.contamination[t][i], s.rooms[i].threshold);
        }
      }
      cases.add("the worst run never empties a battery", !wt.stopped);
      cases.add("the worst run empties a battery", wt.stopped.has_value());
      cases.add("a start charge above omega", more_charge);
      cases.add("a start contamination below omega", less_dirt);
      cases.add("two robots, more charge than the worst state", s.robots.size() == 2 && more_charge);
      cases.add("recurrent from the worst state", recurrent);
      cases.add("recurrent, from a state strictly above the worst", recurrent && (more_charge || less_dirt));
      cases.add("recurrent, with a start charge above omega", recurrent && more_charge);
    }
  }
  cases.expect_at_least(kTrials * kStarts / 50);  // each case in at least 2 % of the runs
}

TEST(Simulate, Verdicts) {
  std::vector<RequirementResult> r = {{"FR", "B1", true, {}, ""}, {"CT", "R1", true, {}, ""}};
  EXPECT_EQ(classify(r), Verdict::Recurrent);
  r[0].holds = false;
  EXPECT_EQ(classify(r), Verdict::Correct);
  r[1].holds = false;
  EXPECT_EQ(classify(r), Verdict::Incorrect);
  EXPECT_EQ(verdict_name(Verdict::Correct), "correct");
}

TEST(MSigma, MatchesCaseStudyModules) {
  RECUR_NEEDS_SHARED("case-study/msigma_frtrans_g2_omega.prism");
  Scenario s = reduced_charge2();
  Schedule sc = one_robot(s, kCaseStudySchedule);
  Omega o{{6}, {2, 12, 6, 8}};
  auto g = generate_msigma(s, sc, o);
  std::string theirs = test::slurp(recur::test::shared_path("case-study/msigma_frtrans_g2_omega.prism"));
  auto block = [](const std::string& text, const std::string& name) {
    size_t a = text.find("module " + name);
    size_t b = text.find("endmodule", a);
    std::string out;
    std::string body = text.substr(a, b - a);
    // Drop comments.
    size_t pos = 0;
    while (pos < body.size()) {
      size_t e = body.find('\n', pos);
      if (e == std::string::npos) e = body.size();
      std::string l = body.substr(pos, e - pos);
      auto c = l.find("//");
      if (c != std::string::npos) l = l.substr(0, c);
      while (!l.empty() && l.back() == ' ') l.pop_back();
      out += l + "\n";
      pos = e + 1;
    }
    return out;
  };
  for (const char* m : {"cleaners", "contamination", "time"})
    EXPECT_EQ(block(g.prism, m), block(theirs, m)) << m;
  EXPECT_NE(g.props.find("\"CT_R2\": P<=0 [ F d2>=12 ]"), std::string::npos);
  EXPECT_NE(g.props.find("\"omegaC_R1\": P<=0 [ F (t=T & d1>2) ]"), std::string::npos);
}

// The auto omega values are the greatest charge / least contamination fixed points of one
// period. resolve_omega finds them by binary search; here they are found by plain iteration
// (the definition) on random walks through the building, with random robot parameters.
TEST(Simulate, AutoOmegaBinarySearchEqualsIteration) {
  std::mt19937 rng(7);
  for (int trial = 0; trial < 300; ++trial) {
    Scenario s = example("reduced");
    Robot& b = s.robots[0];
    b.omega.reset();
    b.capacity = 1 + static_cast<int64_t>(rng() % 12);
    b.charge = 1 + static_cast<int64_t>(rng() % 5);
    b.discharge = 1 + static_cast<int64_t>(rng() % 3);
    for (Room& r : s.rooms) {
      r.omega.reset();
      r.threshold = 2 + static_cast<int64_t>(rng() % 20);
      r.rate = 1 + static_cast<int64_t>(rng() % 3);
    }
    Schedule sc;
    PlaceId at = b.start;
    sc.place.push_back({at});
    for (uint32_t t = 0; t < s.period(); ++t) {
      std::vector<PlaceId> next{at};
      for (const Door& d : s.doors) {
        if (d.a == at) next.push_back(d.b);
        if (d.b == at) next.push_back(d.a);
      }
      at = next[rng() % next.size()];
      sc.place.push_back({at});
    }
    const Omega o = resolve_omega(s, sc);
    // Iteration from the top (charge) and from 0 (contamination).
    auto f = [&](int64_t c) {
      for (uint32_t t = 0; t < s.period(); ++t)
        c = s.is_charger(sc.place[t + 1][0]) ? std::min(c + b.charge, b.capacity)
                                             : std::max<int64_t>(c - b.discharge, 0);
      return c;
    };
    int64_t c = b.capacity;
    while (c > 0 && f(c) < c) c = f(c);
    bool safe = c >= 1;
    for (uint32_t t = 0, x = static_cast<uint32_t>(c); safe && t < s.period(); ++t) {
      x = static_cast<uint32_t>(s.is_charger(sc.place[t + 1][0])
                                    ? std::min<int64_t>(x + b.charge, b.capacity)
                                    : std::max<int64_t>(x - b.discharge, 0));
      safe = x > 0;
    }
    EXPECT_EQ(o.robot_charge[0], safe ? c : b.capacity) << "trial " << trial;
    for (size_t i = 0; i < s.rooms.size(); ++i) {
      const Room& r = s.rooms[i];
      auto g = [&](int64_t d) {
        for (uint32_t t = 0; t < s.period(); ++t)
          d = sc.place[t + 1][0] == r.place ? 0 : std::min(d + r.rate, r.threshold);
        return d;
      };
      int64_t d = 0;
      while (d < r.threshold && g(d) > d) d = g(d);
      bool room_safe = d < r.threshold;
      for (uint32_t t = 0, x = static_cast<uint32_t>(d); room_safe && t < s.period(); ++t) {
        x = static_cast<uint32_t>(sc.place[t + 1][0] == r.place
                                      ? 0
                                      : std::min<int64_t>(x + r.rate, r.threshold));
        room_safe = x < r.threshold;
      }
      EXPECT_EQ(o.room_contamination[i], room_safe ? d : 0) << "trial " << trial << " room " << i;
    }
  }
}

// A battery of 10^9 units: the binary search needs about 30 evaluations of one period.
TEST(Simulate, AutoOmegaOfAHugeBatteryIsImmediate) {
  Scenario s = example("reduced");
  Robot& b = s.robots[0];
  b.omega.reset();
  b.capacity = 1000000000;
  b.charge = 1;
  b.discharge = 2;
  Schedule sc = one_robot(s, kCaseStudySchedule);
  const Omega o = resolve_omega(s, sc);
  // Each period loses 21 units (9 steps end on the charger, +1; 15 in rooms, -2), so the
  // greatest fixed point lies where the battery runs empty: not safe, and omega falls back
  // to the capacity (the check then reports BC). Plain iteration would need ~5*10^7 periods.
  EXPECT_EQ(o.robot_charge[0], b.capacity);
}

}  // namespace
}  // namespace recur::scenario
