// The disturbances section and `recur robustness` (docs/robustness.md): the reader's
// messages, the nominal day as a degenerate chain (probabilities 0 or 1, equal to the
// simulator's verdicts), exact against Monte Carlo on the school with a failing robot, and
// Monte Carlo's independence of the thread count.
#include "recur/scenario/robustness.h"

#include <gtest/gtest.h>

#include <cmath>

#include "recur/base/error.h"
#include "recur/scenario/schedule.h"
#include "recur/scenario/simulate.h"
#include "test_util.h"

namespace recur::scenario {
namespace {

using test::errors_of;
using test::from_text;

const std::string kSchool =
    test::slurp(std::string(RECUR_SOURCE_DIR) + "/examples/school-two-robots.yaml");

Schedule school_schedule(const Scenario& s) {
  const std::string path =
      std::string(RECUR_SOURCE_DIR) + "/tests/unit/scenario/data/school-two-robots-schedule.csv";
  auto r = read_schedule_csv(s, SourceFile{path, test::slurp(path)});
  if (!r.schedule) throw std::runtime_error("the test schedule does not read");
  return *r.schedule;
}

TEST(Disturbances, Read) {
  const Scenario s =
      from_text(kSchool +
                "disturbances:\n"
                "  rooms:\n"
                "    R2: {extra: {0: 0.5, 2: 0.5}, when: in-use, overrun: {0: 0.8, 1: 0.2}}\n"
                "  moves: {delay: 0.05}\n"
                "  robots:\n"
                "    B1: {fail: 0.01, down: 3}\n"
                "    B2: {fail: 0.02, down: day}\n");
  const Disturbances& d = s.disturbances;
  ASSERT_TRUE(d.present);
  ASSERT_EQ(d.rooms.size(), 5u);
  EXPECT_TRUE(d.rooms[0].extra.trivial());
  ASSERT_EQ(d.rooms[1].extra.outcomes.size(), 2u);
  EXPECT_EQ(d.rooms[1].extra.outcomes[1].first, 2);
  EXPECT_TRUE(d.rooms[1].extra_in_use_only);
  EXPECT_EQ(d.rooms[1].overrun.max_value(), 1);
  EXPECT_DOUBLE_EQ(d.move_delay, 0.05);
  EXPECT_EQ(d.robots[0].down_steps, 3u);
  EXPECT_FALSE(d.robots[1].down_steps.has_value());
  EXPECT_FALSE(d.none());
  EXPECT_FALSE(from_text(kSchool).disturbances.present);
}

TEST(Disturbances, BadInputIsLocated) {
  auto err = [](const std::string& section) {
    return errors_of(kSchool + "disturbances:\n" + section);
  };
  EXPECT_NE(err("  rooms:\n    R9: {extra: {0: 1}}\n")
                .find(":42:5: error: unknown room \"R9\" in disturbances"),
            std::string::npos)
      << err("  rooms:\n    R9: {extra: {0: 1}}\n");
  EXPECT_NE(err("  rooms:\n    R1: {extra: {0: 0.5, 1: 0.4}}\n").find("must add up to 1, not 0.9"),
            std::string::npos);
  EXPECT_NE(err("  rooms:\n    R5: {overrun: {1: 1}}\n").find("has no use windows"),
            std::string::npos);
  EXPECT_NE(err("  rooms:\n    R1: {extra: {-1: 1}}\n").find("must lie in [0, 12]"),
            std::string::npos);
  EXPECT_NE(err("  moves: {delay: 1.5}\n").find("\"delay\" of moves must lie in [0, 1], not 1.5"),
            std::string::npos);
  EXPECT_NE(err("  robots:\n    B1: {fail: 0.1}\n").find("need \"down\""), std::string::npos);
  EXPECT_NE(err("  robots:\n    B1: {fail: 0.1, down: week}\n").find("a number of steps or day"),
            std::string::npos);
  EXPECT_NE(err("  robots:\n    B3: {fail: 0.1, down: 2}\n").find("unknown robot \"B3\""),
            std::string::npos);
  EXPECT_NE(err("  room:\n    R1: {extra: {0: 1}}\n").find("did you mean \"rooms\""),
            std::string::npos);
  EXPECT_NE(err("  rooms:\n    R1: {when: in-use}\n").find("needs an \"extra\""),
            std::string::npos);
}

// Without disturbances the chain is deterministic: each probability is 0 or 1, and 1
// exactly where the simulator says the requirement fails. The schedule is run from
// a start that breaks it: B1 starts with charge 1 (its omega is 4).
TEST(Robustness, NominalDayMatchesTheSimulator) {
  for (const std::string omega : {"omega: 4", "omega: 2"}) {
    std::string text = kSchool;
    text.replace(text.find("omega: 4"), 8, omega);
    const Scenario s = from_text(text);
    const Schedule sc = school_schedule(s);
    const SimulationResult sim = simulate(s, sc);
    RobustnessOptions o;
    o.method = "exact";
    const RobustnessResult r = analyse_robustness(s, sc, o);
    size_t checked = 0;
    for (const RequirementRisk& q : r.requirements) {
      EXPECT_TRUE(q.first_period.value == 0 || q.first_period.value == 1) << q.id << q.subject;
      for (const RequirementResult& n : sim.requirements)
        if (n.id == q.id && n.subject == q.subject && n.id != "MOVE") {
          EXPECT_EQ(q.first_period.value, n.holds ? 0.0 : 1.0)
              << omega << " " << q.id << " " << q.subject;
          ++checked;
        }
    }
    EXPECT_EQ(checked, 3u * 2 + 3u * 5);
    // The disturbed slack of a deterministic day is the nominal slack, as expectation and
    // as least value; so is the expected worst contamination the nominal worst.
    for (const RoomRisk& q : r.rooms) {
      EXPECT_DOUBLE_EQ(q.expected_slack_first.value, static_cast<double>(q.slack_steps)) << q.name;
      EXPECT_EQ(q.least_slack_first, q.slack_steps) << q.name;
      EXPECT_DOUBLE_EQ(q.expected_worst_first.value, static_cast<double>(q.nominal_worst))
          << q.name;
    }
  }
}

// The done-when: a failing robot on the school with two robots; the exact
// probability of every requirement lies in the Monte Carlo estimate's interval. One
// interval per requirement and horizon (56 of them) at 99 % would miss about one in two
// runs by chance, so each is checked at 99.99 % (z = 3.89); "safety" and "any" at 99 %.
TEST(Robustness, ExactAgreesWithMonteCarloOnAFailingRobot) {
  const Scenario s = from_text(kSchool +
                               "disturbances:\n"
                               "  robots:\n"
                               "    B1: {fail: 0.02, down: 4}\n");
  const Schedule sc = school_schedule(s);
  RobustnessOptions o;
  o.periods = 2;
  o.method = "exact";
  const RobustnessResult x = analyse_robustness(s, sc, o);
  o.method = "monte-carlo";
  o.samples = 20000;
  o.seed = 11;
  const RobustnessResult m = analyse_robustness(s, sc, o);
  ASSERT_EQ(x.requirements.size(), m.requirements.size());
  const double p_any = x.requirements.back().first_period.value;
  EXPECT_GT(p_any, 0.1);  // the failures matter, so the check means something
  for (size_t i = 0; i < x.requirements.size(); ++i) {
    const RequirementRisk& a = x.requirements[i];
    const RequirementRisk& b = m.requirements[i];
    ASSERT_EQ(a.id + a.subject, b.id + b.subject);
    EXPECT_LE(a.first_period.upper - a.first_period.lower, 1e-12);
    const bool aggregate = a.subject == "all";
    const double z = aggregate ? 2.5758293035489004 : 3.89;
    const uint64_t n = o.samples;
    for (const auto& [e, mc] :
         {std::pair{a.first_period, b.first_period}, std::pair{a.all_periods, b.all_periods}}) {
      const Estimate w =
          wilson(static_cast<uint64_t>(std::llround(mc.value * static_cast<double>(n))), n, z);
      EXPECT_GE(e.value, w.lower) << a.id << " " << a.subject;
      EXPECT_LE(e.value, w.upper) << a.id << " " << a.subject;
    }
    EXPECT_GE(a.all_periods.value, a.first_period.value - 1e-15);
  }
  for (size_t i = 0; i < x.rooms.size(); ++i) {
    EXPECT_NEAR(x.rooms[i].expected_worst_first.value, m.rooms[i].expected_worst_first.value, 0.05)
        << x.rooms[i].name;
    EXPECT_EQ(x.rooms[i].slack_steps, m.rooms[i].slack_steps);
    // Slack under the disturbances: every rate is 1, so slack = threshold - 1 - worst (-1
    // when reached, where worst counts as the threshold); the exact expectation therefore
    // mirrors the expected worst, and Monte Carlo agrees with it. A slack seen in a run has
    // positive probability, so the exact least slack is at most the least seen.
    const RoomRisk& a = x.rooms[i];
    const RoomRisk& b = m.rooms[i];
    for (const auto& [slack, worst] : {std::pair{a.expected_slack_first, a.expected_worst_first},
                                       std::pair{a.expected_slack_all, a.expected_worst_all}})
      EXPECT_NEAR(slack.value, static_cast<double>(a.threshold) - 1 - worst.value, 1e-9) << a.name;
    EXPECT_LE(a.expected_slack_first.upper - a.expected_slack_first.lower, 1e-9);
    EXPECT_NEAR(a.expected_slack_first.value, b.expected_slack_first.value, 0.05) << a.name;
    EXPECT_NEAR(a.expected_slack_all.value, b.expected_slack_all.value, 0.05) << a.name;
    EXPECT_LE(b.expected_slack_all.lower, b.expected_slack_all.value);
    EXPECT_LE(a.least_slack_first, b.least_slack_first) << a.name;
    EXPECT_LE(a.least_slack_all, b.least_slack_all) << a.name;
    EXPECT_LE(a.least_slack_first, a.slack_steps) << a.name;
  }
}

TEST(Robustness, MonteCarloDoesNotDependOnThreads) {
  const Scenario s = from_text(kSchool +
                               "disturbances:\n"
                               "  rooms:\n"
                               "    R1: {extra: {0: 0.9, 1: 0.1}}\n"
                               "  moves: {delay: 0.1}\n"
                               "  robots:\n"
                               "    B2: {fail: 0.01, down: day}\n");
  const Schedule sc = school_schedule(s);
  RobustnessOptions o;
  o.method = "monte-carlo";
  o.samples = 3001;
  o.threads = 1;
  const std::string one = robustness_json(s, analyse_robustness(s, sc, o));
  o.threads = 2;
  EXPECT_EQ(robustness_json(s, analyse_robustness(s, sc, o)), one);
  o.threads = 3;
  EXPECT_EQ(robustness_json(s, analyse_robustness(s, sc, o)), one);
  o.seed = 2;
  EXPECT_NE(robustness_json(s, analyse_robustness(s, sc, o)), one);
}

TEST(Robustness, ExactLimitAndAuto) {
  const Scenario s = from_text(kSchool + "disturbances:\n  moves: {delay: 0.2}\n");
  const Schedule sc = school_schedule(s);
  RobustnessOptions o;
  o.method = "exact";
  o.max_states = 10;
  EXPECT_THROW(analyse_robustness(s, sc, o), Error);
  o.method = "auto";
  o.samples = 200;
  const RobustnessResult r = analyse_robustness(s, sc, o);
  EXPECT_EQ(r.method, "monte-carlo");
  EXPECT_NE(r.why.find("more than 10 states"), std::string::npos);
}

TEST(Robustness, WilsonInterval) {
  const Estimate e = wilson(50, 100, 1.959963984540054);
  EXPECT_NEAR(e.lower, 0.4038, 1e-4);
  EXPECT_NEAR(e.upper, 0.5962, 1e-4);
  EXPECT_EQ(wilson(0, 10).lower, 0);
  EXPECT_EQ(wilson(10, 10).upper, 1);
}

}  // namespace
}  // namespace recur::scenario
