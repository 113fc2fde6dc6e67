// Explicit model construction: state counts, PRISM's synchronisation semantics, the DTMC
// uniform choice among overlapping commands, deadlocks, located modelling errors, initial
// states, state order, rewards and POMDP observations.
#include "recur/model/build/builder.h"

#include <gtest/gtest.h>

#include <algorithm>

#include "build_util.h"

namespace recur::model::build {
namespace {

using test::build;
using test::build_error;
using test::row_text;

TEST(Build, RandomWalkStatesAndTransitions) {
  auto r = build("dtmc\nmodule M\n  x : [0..3] init 0;\n"
                 "  [] x<3 -> 0.5:(x'=x+1) + 0.5:(x'=x);\n  [] x=3 -> true;\nendmodule\n");
  const Model& m = r.model;
  EXPECT_EQ(m.type, ModelType::Dtmc);
  EXPECT_EQ(m.num_states(), 4u);
  EXPECT_EQ(m.num_transitions(), 7u);
  EXPECT_EQ(m.initial_states, std::vector<uint32_t>{0});
  EXPECT_EQ(row_text(m, 0), "0:0.5 1:0.5");
  EXPECT_EQ(row_text(m, 3), "3:1");
  EXPECT_TRUE(validate(m).empty());
}

TEST(Build, MdpChoicesKeepActionsAndUnlabelledCommands) {
  auto r = build("mdp\nmodule M\n  x : [0..2];\n  [a] x=0 -> (x'=1);\n  [b] x=0 -> (x'=2);\n"
                 "  [] x=0 -> 0.5:(x'=1) + 0.5:(x'=2);\n  [] x>0 -> true;\nendmodule\n");
  const Model& m = r.model;
  EXPECT_EQ(m.num_states(), 3u);
  EXPECT_EQ(m.matrix.num_choices(0), 3u);
  EXPECT_EQ(m.num_choices(), 5u);
  std::vector<std::string> actions;
  for (uint32_t row = m.matrix.first_row(0); row < m.matrix.end_row(0); ++row)
    actions.push_back(m.action_names[m.choice_action[row]]);
  std::sort(actions.begin(), actions.end());
  EXPECT_EQ(actions, (std::vector<std::string>{"", "a", "b"}));
}

TEST(Build, SynchronisationNeedsEveryModuleOfTheAlphabet) {
  // [s] is enabled only when both modules can take it; probabilities multiply.
  auto r = build("mdp\n"
                 "module Left\n  a : [0..1];\n  [s] a=0 -> 0.5:(a'=1) + 0.5:(a'=0);\nendmodule\n"
                 "module Right\n  b : [0..1];\n  [s] b=0 -> 0.5:(b'=1) + 0.5:(b'=0);\n  [t] b=1 -> (b'=0);\nendmodule\n");
  const Model& m = r.model;
  // (0,0) -> four successors with 1/4; (0,1), (1,0), (1,1) reached.
  EXPECT_EQ(m.num_states(), 4u);
  EXPECT_EQ(row_text(m, m.matrix.first_row(0)), "0:0.25 1:0.25 2:0.25 3:0.25");
  // State (a=1,b=0): module A cannot do [s], so [s] is blocked; no other command: deadlock.
  EXPECT_EQ(r.stats.deadlocks, 1u);
  EXPECT_TRUE(m.labels.at("deadlock").test(2));
}

TEST(Build, SynchronisationProductOfEnabledCommands) {
  // Two enabled [s] commands in A and one in B give two choices.
  auto r = build("mdp\nmodule Left\n  a : [0..2];\n  [s] a=0 -> (a'=1);\n  [s] a=0 -> (a'=2);\n  [] a>0 -> true;\nendmodule\n"
                 "module Right\n  b : bool;\n  [s] !b -> (b'=true);\nendmodule\n");
  EXPECT_EQ(r.model.matrix.num_choices(0), 2u);
  EXPECT_EQ(r.model.num_states(), 3u);
}

TEST(Build, DtmcOverlappingCommandsAreChosenUniformly) {
  auto r = build("dtmc\nmodule M\n  x : [0..3];\n  [] x=0 -> (x'=1);\n  [] x=0 -> 0.5:(x'=2) + 0.5:(x'=3);\n"
                 "  [] x>0 -> true;\nendmodule\n");
  EXPECT_EQ(r.model.matrix.num_choices(0), 1u);
  EXPECT_EQ(row_text(r.model, 0), "1:0.5 2:0.25 3:0.25");
}

TEST(Build, DeadlocksAreFixedWithAWarningOrRejected) {
  const std::string text = "dtmc\nmodule M\n  x : [0..1];\n  [] x=0 -> (x'=1);\nendmodule\n";
  auto r = build(text);
  EXPECT_EQ(r.stats.deadlocks, 1u);
  EXPECT_EQ(row_text(r.model, 1), "1:1");
  ASSERT_EQ(r.warnings.size(), 1u);
  EXPECT_EQ(r.warnings[0], "warning: 1 deadlock state found and fixed by self-loops (first: (x=1))");
  BuildOptions strict;
  strict.fix_deadlocks = false;
  EXPECT_EQ(build_error(text, strict),
            "m.prism: error: deadlock in state (x=1) (no command is enabled; drop "
            "--no-fix-deadlocks to add self-loops)");
}

TEST(Build, RangeOverflowNamesVariableStateAndCommand) {
  EXPECT_EQ(build_error("dtmc\nmodule M\n  x : [0..2];\n  y : bool;\n  [] true -> (x'=x+1) & (y'=!y);\nendmodule\n"),
            "m.prism:5:14: error: variable 'x' would take value 3, outside its range [0..2], in "
            "state (x=2,y=false)\n"
            "  [] true -> (x'=x+1) & (y'=!y);\n"
            "             ^~~~~~~~\n");
}

TEST(Build, ProbabilitiesMustSumToOne) {
  EXPECT_EQ(build_error("dtmc\nmodule M\n  x : [0..2];\n  [] x=0 -> 0.5:(x'=1) + 0.3:(x'=2);\n  [] x>0 -> true;\nendmodule\n"),
            "m.prism:4:3: error: update probabilities sum to 0.800000, not 1, in state (x=0)\n"
            "  [] x=0 -> 0.5:(x'=1) + 0.3:(x'=2);\n"
            "  ^~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~\n");
  EXPECT_EQ(build_error("dtmc\nmodule M\n  x : [0..2];\n  [] true -> -0.5:(x'=1) + 1.5:(x'=0);\nendmodule\n"),
            "m.prism:4:14: error: update probability -0.500000 is not a valid probability in state (x=0)\n"
            "  [] true -> -0.5:(x'=1) + 1.5:(x'=0);\n"
            "             ^~~~\n");
}

TEST(Build, EvaluationErrorsInGuardsAreLocated) {
  EXPECT_EQ(build_error("dtmc\nmodule M\n  x : [0..2];\n  [] mod(5, x) = 1 -> true;\nendmodule\n"),
            "m.prism:4:6: error: modulo with non-positive divisor in mod(5, 0) in state (x=0)\n"
            "  [] mod(5, x) = 1 -> true;\n"
            "     ^~~~~~~~~~~~~\n");
}

TEST(Build, InitBlockGivesSeveralInitialStates) {
  auto r = build("dtmc\nmodule M\n  x : [0..3];\n  y : bool;\n  [] true -> true;\nendmodule\n"
                 "init x > 1 & !y endinit\n");
  EXPECT_EQ(r.model.num_states(), 2u);
  EXPECT_EQ(r.model.initial_states, (std::vector<uint32_t>{0, 1}));
  EXPECT_EQ(r.model.value(0, 0), 2);
  EXPECT_EQ(r.model.value(1, 0), 3);
  EXPECT_EQ(build_error("dtmc\nmodule M\n  x : [0..3];\n  [] true -> true;\nendmodule\ninit x > 5 endinit\n"),
            "m.prism:6:6: error: the init block is satisfied by no state\n"
            "init x > 5 endinit\n"
            "     ^~~~~\n");
}

TEST(Build, StatesAreSortedByValuation) {
  // Exploration meets x=2 before x=1; PRISM numbers states in the order of their valuations.
  // One thread: only the sequential explorer records the discovery order.
  BuildOptions one;
  one.threads = 1;
  auto r = build("dtmc\nmodule M\n  x : [0..2] init 0;\n  [] x=0 -> (x'=2);\n  [] x=2 -> (x'=1);\n  [] x=1 -> true;\nendmodule\n", one);
  const Model& m = r.model;
  ASSERT_EQ(m.num_states(), 3u);
  for (uint32_t s = 0; s < 3; ++s) EXPECT_EQ(m.value(s, 0), static_cast<int32_t>(s));
  EXPECT_EQ(row_text(m, 0), "2:1");
  // The discovery order is kept for POMDPs only (the fixed-grid method follows it).
  EXPECT_TRUE(r.discovery_order.empty());
  auto rp = build(
      "pomdp\nobservables x endobservables\nmodule M\n  x : [0..2] init 0;\n"
      "  [] x=0 -> (x'=2);\n  [] x=2 -> (x'=1);\n  [] x=1 -> true;\nendmodule\n");
  EXPECT_EQ(rp.discovery_order, (std::vector<uint32_t>{0, 2, 1}));
  // Variables compare in declaration order (globals first), then modules in order.
  auto r2 = build("dtmc\nglobal g : [0..1] init 1;\nmodule M\n  x : [0..1];\n  [] true -> (x'=1-x) & (g'=1-g);\nendmodule\n");
  EXPECT_EQ(r2.model.variable_names, (std::vector<std::string>{"g", "x"}));
  EXPECT_EQ(r2.model.value(0, 0), 0);
  EXPECT_EQ(r2.model.value(0, 1), 1);
  EXPECT_EQ(r2.model.initial_states, std::vector<uint32_t>{1});
}

TEST(Build, StateAndTransitionRewards) {
  auto r = build("mdp\nmodule M\n  x : [0..1];\n  [go] x=0 -> (x'=1);\n  [stay] x=0 -> true;\n  [] x=1 -> true;\nendmodule\n"
                 "rewards \"cost\"\n  x=0 : 2;\n  x>=0 : 0.5;\n  [go] true : 10;\n  [stay] x=0 : 1;\nendrewards\n"
                 "rewards\n  [go] true : 3;\nendrewards\n");
  const Model& m = r.model;
  ASSERT_EQ(m.rewards.size(), 2u);
  EXPECT_EQ(m.reward_index("cost"), 0);
  EXPECT_EQ(m.rewards[0].state, (std::vector<double>{2.5, 0.5}));  // items add up
  ASSERT_TRUE(m.rewards[0].has_choice());
  for (uint32_t row = m.matrix.first_row(0); row < m.matrix.end_row(0); ++row) {
    const std::string& a = m.action_names[m.choice_action[row]];
    EXPECT_EQ(m.rewards[0].choice[row], a == "go" ? 10 : 1) << a;
  }
  EXPECT_EQ(m.rewards[0].choice[m.matrix.first_row(1)], 0);
  EXPECT_FALSE(m.rewards[1].has_state());
  EXPECT_EQ(m.rewards[1].name, "");
}

TEST(Build, DtmcTransitionRewardsFollowTheUniformChoice) {
  auto r = build("dtmc\nmodule M\n  x : [0..1];\n  [a] x=0 -> (x'=1);\n  [b] x=0 -> (x'=1);\n  [] x=1 -> true;\nendmodule\n"
                 "rewards\n  [a] true : 4;\nendrewards\n");
  EXPECT_EQ(r.model.rewards[0].choice[0], 2);
}

TEST(Build, LabelsAndBuiltInLabels) {
  auto r = build("dtmc\nmodule M\n  x : [0..2];\n  [] x<2 -> (x'=x+1);\nendmodule\nlabel \"top\" = x=2;\nlabel \"odd\" = mod(x,2)=1;\n");
  const Model& m = r.model;
  EXPECT_TRUE(m.labels.at("top").test(2));
  EXPECT_FALSE(m.labels.at("top").test(1));
  EXPECT_TRUE(m.labels.at("odd").test(1));
  EXPECT_TRUE(m.labels.at("init").test(0));
  EXPECT_TRUE(m.labels.at("deadlock").test(2));
}

TEST(Build, PomdpObservations) {
  auto r = build("pomdp\nobservables o endobservables\n"
                 "module M\n  x : [0..3];\n  o : [0..1];\n"
                 "  [l] x<3 -> 0.5:(x'=x+1)&(o'=mod(x+1,2)) + 0.5:(x'=x);\n  [r] x<3 -> (x'=0)&(o'=0);\n"
                 "  [l] x=3 -> true;\n  [r] x=3 -> true;\nendmodule\n");
  const Model& m = r.model;
  EXPECT_EQ(m.type, ModelType::Pomdp);
  EXPECT_EQ(m.num_states(), 4u);
  EXPECT_EQ(m.num_observations, 2u);
  EXPECT_EQ(m.observable_names, std::vector<std::string>{"o"});
  for (uint32_t s = 0; s < m.num_states(); ++s)
    EXPECT_EQ(m.observation_valuations[m.observation[s]], m.value(s, 1)) << s;
}

TEST(Build, PomdpSameObservationDifferentActionsIsAnError) {
  EXPECT_EQ(build_error("pomdp\nobservables o endobservables\nmodule M\n  x : [0..1];\n  o : [0..0];\n"
                        "  [a] x=0 -> (x'=1);\n  [b] x=1 -> (x'=0);\nendmodule\n"),
            "m.prism: error: states (x=0,o=0) and (x=1,o=0) have the same observation but "
            "different available actions");
}

TEST(Build, ObservableEvaluationErrorIsLocatedNotACrash) {
  // Regression: an EvalError while computing observations escaped as a non-std exception.
  EXPECT_EQ(build_error("pomdp\nobservable \"o\" = mod(x, x-x);\nmodule M\n  x : [0..1];\n  [a] true -> true;\nendmodule\n"),
            "m.prism:2:18: error: modulo with non-positive divisor in mod(0, 0) in state (x=0)\n"
            "observable \"o\" = mod(x, x-x);\n"
            "                 ^~~~~~~~~~~\n");
}

TEST(Build, MaxStatesLimit) {
  BuildOptions o;
  o.max_states = 10;
  std::string e = build_error("dtmc\nmodule M\n  x : [0..100];\n  [] x<100 -> (x'=x+1);\n  [] x=100 -> true;\nendmodule\n", o);
  EXPECT_EQ(e, "limit reached: more than 10 states while building the model (raise --max-states)");
}

}  // namespace
}  // namespace recur::model::build
