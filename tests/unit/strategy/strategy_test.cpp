#include "recur/strategy/strategy.h"

#include <gtest/gtest.h>

#include "recur/base/error.h"
#include "recur/strategy/strategy_io.h"
#include "unit/solve/test_models.h"

namespace recur::strategy {
namespace {

using test::bits;
using test::make_mdp;

// 0: a1 -> 1 | a2 -> 2; 1 -> 3; 2 -> 3 (1/2), 0 (1/2); 3 has no choice.
model::Model small_mdp() {
  auto m = make_mdp({{{{1, 1}}, {{2, 1}}}, {{{3, 1}}}, {{{3, 0.5}, {0, 0.5}}}, {}});
  m.variable_names = {"x", "y"};
  m.valuations = model::Valuations::from_rows(2, std::vector<int32_t>{0, 0, 1, 0, 2, 1, 3, 1});
  m.labels["goal"] = bits(4, {3});
  m.rewards.push_back({"r", {1, 2, 3, 4}, {10, 20, 30, 40}});
  return m;
}

TEST(Induce, ReachableOnlyRenumbers) {
  auto m = small_mdp();
  InducedModel im = induce_mapped(m, {{1, 0, 0, -1}});
  const auto& d = im.dtmc;
  EXPECT_EQ(d.type, model::ModelType::Dtmc);
  EXPECT_EQ(im.original_state, (std::vector<uint32_t>{0, 2, 3}));
  EXPECT_EQ(im.new_state[1], solve::kNoState);
  EXPECT_TRUE(model::validate(d).empty());
  ASSERT_EQ(d.num_states(), 3u);
  EXPECT_EQ(d.matrix.row_cols(0)[0], 1u);
  EXPECT_EQ(d.matrix.row_cols(1)[0], 2u);  // 2 -> 3 (now 2)
  EXPECT_EQ(d.matrix.row_cols(1)[1], 0u);
  EXPECT_EQ(d.matrix.row_cols(2)[0], 2u);  // deadlock: self-loop
  EXPECT_EQ(d.label("goal"), bits(3, {2}));
  EXPECT_EQ(d.label("init"), bits(3, {0}));
  EXPECT_EQ(d.initial_states, std::vector<uint32_t>{0});
  EXPECT_EQ(d.rewards[0].state, (std::vector<double>{1, 3, 4}));
  EXPECT_EQ(d.rewards[0].choice, (std::vector<double>{20, 40, 0}));
  EXPECT_EQ(d.valuations.rows(), (std::vector<int32_t>{0, 0, 2, 1, 3, 1}));
  EXPECT_EQ(d.action_names[d.choice_action[0]], "a2");
}

TEST(Induce, AllStatesAndUndefinedChoice) {
  auto m = small_mdp();
  model::Model d = induce(m, {{0, 0, 0, -1}}, false);
  EXPECT_EQ(d.num_states(), 4u);
  EXPECT_TRUE(model::validate(d).empty());
  EXPECT_THROW(induce(m, {{-1, 0, 0, -1}}), Error);
  EXPECT_THROW(induce(m, {{0, 0, 0}}), Error);
  // An undefined choice in an unreachable state is fine.
  EXPECT_EQ(induce(m, {{0, 0, -1, -1}}).num_states(), 3u);
}

TEST(StrategyTable, Text) {
  auto m = small_mdp();
  std::string t = strategy_table(m, {{1, 0, 0, -1}});
  EXPECT_EQ(t,
            "state  (x,y)      action\n"
            "0      (x=0,y=0)  a2\n"
            "1      (x=1,y=0)  a1\n"
            "2      (x=2,y=1)  a1\n");
  m.valuations = {};
  m.action_names[1] = "";
  EXPECT_EQ(strategy_table(m, {{1, 0, -1, -1}}, nullptr),
            "state  action\n"
            "0      a2\n"
            "1      #0\n");
}

}  // namespace
}  // namespace recur::strategy
