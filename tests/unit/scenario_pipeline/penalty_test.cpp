// Issue 3: "a reachability reward collects nothing in target states, so a penalty placed on
// t=T states never counts under F t=T; make the recurrence penalties count (on the transition
// into t=T) ... and test that a strategy that does not return home is penalised". M of
// examples/reduced.yaml through the engine: every move from t=T-1 of a robot that cannot be
// home at T pays a_lot in "combined" (and "penalties"), so R{"combined"}min=? [ F t=T ] is at
// least a_lot from such a state and below it from home; the case study's reduced.prism (the
// paper's listing, the penalty on t=T states) gives less than a_lot from the same states,
// which is why the generator puts the penalty on the transitions (docs/recurrence-penalty.md).
//
// The values are those of M as an MDP (the same states, choices and rewards, observations
// dropped): a POMDP query answers for the initial belief only, and per-state values need the
// MDP. Its minimum is a lower bound on every strategy's, observation-based ones included, so
// "at least a_lot" on the MDP binds every strategy of the POMDP too.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "recur/logic/session.h"
#include "recur/scenario/generate.h"
#include "support/recur_test.h"
#include "test_util.h"

namespace recur::scenario {
namespace {

logic::LoadedModel load_as_mdp(const std::string& name, const std::string& text) {
  logic::LoadedModel lm = logic::load_model(SourceFile{name, text}, "", logic::EngineOptions{});
  EXPECT_EQ(lm.model.type, model::ModelType::Pomdp) << name;
  lm.model.type = model::ModelType::Mdp;
  return lm;
}

double value_of(const logic::LoadedModel& lm, const std::string& property) {
  const auto r =
      logic::check_properties(lm, SourceFile{"penalty.props", property}, logic::EngineOptions{});
  EXPECT_EQ(r.size(), 1u);
  EXPECT_TRUE(std::holds_alternative<double>(r.front().value)) << property;
  return std::get<double>(r.front().value);
}

uint32_t var(const model::Model& m, const std::string& name) {
  for (uint32_t i = 0; i < m.variable_names.size(); ++i)
    if (m.variable_names[i] == name) return i;
  ADD_FAILURE() << "no variable " << name;
  return 0;
}

// The filter expression naming exactly state s: every variable at its value.
std::string valuation(const model::Model& m, uint32_t s) {
  std::string o;
  for (uint32_t i = 0; i < m.variable_names.size(); ++i) {
    const bool is_bool = i < m.variable_is_bool.size() && m.variable_is_bool[i];
    const int32_t v = m.value(s, i);
    o += (i ? " & " : "") + m.variable_names[i] + "=" +
         (is_bool ? std::string(v ? "true" : "false") : std::to_string(v));
  }
  return o;
}

// The one robot of examples/reduced.yaml and the places it cannot leave for home in one step.
struct Setting {
  Scenario s = test::example("reduced");
  uint32_t T = s.period();
  double a_lot = s.synthesis.a_lot;
  std::vector<bool> far;   // per place: neither the start nor one door from it
  std::string far_filter;  // "(x=2|x=3|x=4)"
  int64_t enough = 1;      // the least charge at T-1 that is >= omega at T after charging
  Setting() {
    const Robot& b = s.robots.front();
    far.assign(s.places.size(), true);
    for (PlaceId p : s.moves_from(b.start)) far[p] = false;
    for (PlaceId p = 0; p < far.size(); ++p)
      if (far[p])
        far_filter +=
            (far_filter.empty() ? "(" : "|") + position_var(s, 0) + "=" + std::to_string(p);
    far_filter += ")";
    enough = std::max<int64_t>(1, b.omega.value_or(b.capacity) - b.charge);
  }
  std::string last_step() const { return "t=" + std::to_string(T - 1); }
};

TEST(RecurrencePenalty, EveryMoveIntoTAwayFromHomeCarriesALot) {
  const Setting w;
  ASSERT_EQ(w.s.robots.size(), 1u);
  ASSERT_EQ(w.far_filter, "(x=2|x=3|x=4)");
  const logic::LoadedModel lm = load_as_mdp("M.prism", generate_m(w.s).prism);
  const model::Model& m = lm.model;
  const uint32_t t = var(m, "t"), x = var(m, "x"), c = var(m, "c");
  const PlaceId home = w.s.robots.front().start;
  for (const char* name : {"combined", "penalties"}) {
    SCOPED_TRACE(name);
    const int r = m.reward_index(name);
    ASSERT_GE(r, 0);
    const model::RewardStructure& rew = m.rewards[static_cast<size_t>(r)];
    ASSERT_TRUE(rew.has_choice());
    size_t moving = 0, home_ok = 0;
    for (uint32_t s = 0; s < m.num_states(); ++s) {
      if (static_cast<uint32_t>(m.value(s, t)) != w.T - 1) continue;
      const auto at = static_cast<PlaceId>(m.value(s, x));
      if (w.far[at]) {
        if (m.value(s, c) == 0) {
          // An empty battery has only the finishing step; BC's state penalty counts here
          // (t=T-1 is not a target state).
          ASSERT_TRUE(rew.has_state());
          EXPECT_GE(rew.state[s], w.a_lot) << valuation(m, s);
          continue;
        }
        for (uint32_t row = m.matrix.first_row(s); row < m.matrix.end_row(s); ++row)
          EXPECT_GE(rew.choice[row], w.a_lot)
              << m.action_names[m.choice_action[row]] << " from " << valuation(m, s);
        ++moving;
      } else if (at == home && m.value(s, c) >= w.enough) {
        // Charging at home: that move into t=T carries no penalty.
        bool free = false;
        for (uint32_t row = m.matrix.first_row(s); row < m.matrix.end_row(s); ++row)
          free |= m.action_names[m.choice_action[row]] == action_name({home}) &&
                  rew.choice[row] < w.a_lot;
        EXPECT_TRUE(free) << valuation(m, s);
        ++home_ok;
      }
    }
    EXPECT_GT(moving, 0u);
    EXPECT_GT(home_ok, 0u);
  }
}

TEST(RecurrencePenalty, NotReturningHomeCostsALotUnderFtT) {
  const Setting w;
  const logic::LoadedModel lm = load_as_mdp("M.prism", generate_m(w.s).prism);
  const model::Model& m = lm.model;
  const std::string query = "R{\"combined\"}min=? [ F t=T ]";
  // Every state at T-1 away from home, whatever the strategy does from there.
  EXPECT_GE(
      value_of(lm, "filter(min, " + query + ", " + w.last_step() + " & " + w.far_filter + ")"),
      w.a_lot);
  // One such state by its valuation: its own state reward, then exactly a_lot on the way into
  // t=T (no move from it avoids the penalty, and t=T collects nothing).
  const uint32_t t = var(m, "t"), x = var(m, "x"), c = var(m, "c");
  const int combined = m.reward_index("combined");
  ASSERT_GE(combined, 0);
  const model::RewardStructure& rew = m.rewards[static_cast<size_t>(combined)];
  std::optional<uint32_t> away, home;
  for (uint32_t s = 0; s < m.num_states(); ++s) {
    if (static_cast<uint32_t>(m.value(s, t)) != w.T - 1) continue;
    const auto at = static_cast<PlaceId>(m.value(s, x));
    if (!away && w.far[at] && m.value(s, c) > 0) away = s;
    if (!home && at == w.s.robots.front().start && m.value(s, c) >= w.enough) home = s;
  }
  ASSERT_TRUE(away && home);
  const double from_away =
      value_of(lm, "filter(state, " + query + ", " + valuation(m, *away) + ")");
  EXPECT_GE(from_away, w.a_lot);
  EXPECT_NEAR(from_away, rew.state[*away] + w.a_lot, 1e-6 * w.a_lot) << valuation(m, *away);
  // At home with enough charge: charging into t=T is free, so far less than a_lot.
  const double from_home =
      value_of(lm, "filter(state, " + query + ", " + valuation(m, *home) + ")");
  EXPECT_LT(from_home, w.a_lot) << valuation(m, *home);
  EXPECT_NEAR(from_home, rew.state[*home], 1e-9) << valuation(m, *home);
  EXPECT_LT(value_of(lm, "filter(max, " + query + ", " + w.last_step() +
                             " & x=" + std::to_string(w.s.robots.front().start) +
                             " & c>=" + std::to_string(w.enough) + ")"),
            w.a_lot);
}

TEST(RecurrencePenalty, ThePapersStatePenaltyNeverCountsUnderFtT) {
  RECUR_NEEDS_SHARED("case-study/reduced.prism");
  const std::string path = recur::test::shared_path("case-study/reduced.prism");
  const Setting w;  // the same building, places and T as the listing's (charge rate 2)
  const logic::LoadedModel lm = load_as_mdp("reduced.prism", test::slurp(path));
  const model::Model& m = lm.model;
  const uint32_t t = var(m, "t"), x = var(m, "x"), c = var(m, "c");
  // The penalty is there, as a state reward of t=T states away from home ...
  const int penalties = m.reward_index("penalties");
  ASSERT_GE(penalties, 0);
  const model::RewardStructure& pen = m.rewards[static_cast<size_t>(penalties)];
  ASSERT_TRUE(pen.has_state());
  EXPECT_FALSE(pen.has_choice());
  size_t penalised = 0;
  for (uint32_t s = 0; s < m.num_states(); ++s)
    if (static_cast<uint32_t>(m.value(s, t)) == w.T && w.far[static_cast<PlaceId>(m.value(s, x))]) {
      EXPECT_GE(pen.state[s], w.a_lot) << valuation(m, s);
      ++penalised;
    }
  EXPECT_GT(penalised, 0u);
  // ... but t=T is the target, where R[F t=T] collects nothing: from every state at T-1 away
  // from home with charge left, the strategy that stays away pays less than a_lot.
  const std::string query = "R{\"combined\"}min=? [ F t=T ]";
  EXPECT_LT(value_of(lm, "filter(max, " + query + ", " + w.last_step() + " & " + w.far_filter +
                             " & c>0)"),
            w.a_lot);
  std::optional<uint32_t> away;
  for (uint32_t s = 0; s < m.num_states() && !away; ++s)
    if (static_cast<uint32_t>(m.value(s, t)) == w.T - 1 &&
        w.far[static_cast<PlaceId>(m.value(s, x))] && m.value(s, c) > 0)
      away = s;
  ASSERT_TRUE(away);
  EXPECT_LT(value_of(lm, "filter(state, " + query + ", " + valuation(m, *away) + ")"), w.a_lot)
      << valuation(m, *away);
}

}  // namespace
}  // namespace recur::scenario
