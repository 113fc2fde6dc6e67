// The parallel explorer (threads = 2) against the sequential one (threads = 1): the same model
// field by field, the same warnings, the same errors. The models are big enough for several
// pages of ids per thread, hand-overs between the threads and growths of the shared table.
#include <gtest/gtest.h>

#include <string>

#include "build_util.h"

namespace recur::model::build {
namespace {

using test::build;
using test::build_error;

// Hands over early, so that most of each model is explored on the threads.
BuildOptions threads(unsigned n) {
  BuildOptions o;
  o.threads = n;
  o.parallel_from_states = 1u << 12;
  return o;
}

void expect_same(const BuildResult& a, const BuildResult& b) {
  const Model& x = a.model;
  const Model& y = b.model;
  EXPECT_EQ(x.type, y.type);
  ASSERT_EQ(x.num_states(), y.num_states());
  EXPECT_EQ(x.matrix.group_start, y.matrix.group_start);
  EXPECT_EQ(x.matrix.row_start, y.matrix.row_start);
  EXPECT_EQ(x.matrix.cols, y.matrix.cols);
  EXPECT_EQ(x.matrix.vals, y.matrix.vals);  // bit for bit: the same sums in the same order
  EXPECT_EQ(x.initial_states, y.initial_states);
  EXPECT_EQ(x.action_names, y.action_names);
  EXPECT_EQ(x.choice_action, y.choice_action);
  EXPECT_EQ(x.labels, y.labels);
  ASSERT_EQ(x.rewards.size(), y.rewards.size());
  for (size_t r = 0; r < x.rewards.size(); ++r) {
    EXPECT_EQ(x.rewards[r].name, y.rewards[r].name);
    EXPECT_EQ(x.rewards[r].state, y.rewards[r].state);
    EXPECT_EQ(x.rewards[r].choice, y.rewards[r].choice);
  }
  EXPECT_EQ(x.variable_names, y.variable_names);
  EXPECT_EQ(x.variable_is_bool, y.variable_is_bool);
  bool same_values = true;
  for (uint32_t s = 0; s < x.num_states() && same_values; ++s)
    for (uint32_t v = 0; v < x.variable_names.size(); ++v)
      same_values = same_values && x.value(s, v) == y.value(s, v);
  EXPECT_TRUE(same_values);
  EXPECT_EQ(a.stats.states, b.stats.states);
  EXPECT_EQ(a.stats.choices, b.stats.choices);
  EXPECT_EQ(a.stats.transitions, b.stats.transitions);
  EXPECT_EQ(a.stats.initial_states, b.stats.initial_states);
  EXPECT_EQ(a.stats.deadlocks, b.stats.deadlocks);
  EXPECT_EQ(a.warnings, b.warnings);
}

void expect_same_build(const std::string& text) {
  const BuildResult one = build(text, threads(1));
  for (int rep = 0; rep < 3; ++rep) {  // thread timing differs from run to run
    SCOPED_TRACE(rep);
    expect_same(one, build(text, threads(2)));
  }
}

// A walk on a 600 x 500 grid: 300,000 states, duplicate successors at the borders (summed),
// overlapping commands (a DTMC's uniform choice) and a transition reward.
const std::string kGrid =
    "dtmc\n"
    "module walk\n  x : [0..599] init 300;\n  y : [0..499] init 250;\n"
    "  [] true -> 0.25:(x'=max(x-1,0)) + 0.25:(x'=min(x+1,599)) + 0.25:(y'=max(y-1,0)) + "
    "0.25:(y'=min(y+1,499));\n"
    "  [step] mod(x+y,7)=0 -> 0.5:(x'=min(x+1,599)) + 0.5:true;\n"
    "endmodule\n"
    "rewards\n  [step] true : 2;\n  x=0 : 1;\nendrewards\n"
    "label \"corner\" = x=0 & y=0;\n";

TEST(ParallelBuild, DtmcWithDuplicateSuccessorsIsTheSame) { expect_same_build(kGrid); }

// An MDP of two synchronising modules whose states need two words (more than 64 bits), with
// hundreds of deadlocks: the warning names the first one exploration meets.
TEST(ParallelBuild, MdpWithDeadlocksAndLongKeysIsTheSame) {
  std::string text =
      "mdp\n"
      "module left\n  a : [0..299];\n  p : [0..1000000000] init 7;\n  q : [0..1000000000];\n"
      "  [go] a<299 -> 0.5:(a'=a+1) + 0.5:(a'=min(a+2,299));\n"
      "  [] a>0 & a<250 -> (a'=a-1)&(p'=mod(p+1,3));\n"
      "endmodule\n"
      "module right\n  b : [0..199];\n  [go] b<199 -> (b'=b+1);\n  [go] b>3 -> (b'=b-3);\n"
      "  [] b=100 -> (b'=0);\nendmodule\n"
      "rewards \"r\"\n  [go] true : 1;\n  a>b : 0.5;\nendrewards\n";
  const BuildResult one = build(text, threads(1));
  EXPECT_GT(one.stats.deadlocks, 1u);
  ASSERT_EQ(one.warnings.size(), 1u);
  for (int rep = 0; rep < 3; ++rep) {
    SCOPED_TRACE(rep);
    expect_same(one, build(text, threads(2)));
  }
}

TEST(ParallelBuild, ManyInitialStatesAreTheSame) {
  expect_same_build(
      "mdp\nmodule M\n  x : [0..399];\n  y : [0..399];\n"
      "  [a] x<399 -> (x'=x+1);\n  [b] y<399 -> 0.3:(y'=y+1) + 0.7:(x'=0);\nendmodule\n"
      "init x<200 & y<5 endinit\n");
}

// Errors are those the sequential explorer meets first, however far exploration got.
TEST(ParallelBuild, ErrorsAreTheSequentialOnes) {
  // Out of range in many states (x = 599 with y > 100); the first met is reported.
  const std::string range =
      "dtmc\nmodule walk\n  x : [0..599];\n  y : [0..499];\n"
      "  [] true -> 0.5:(x'=x<599 ? x+1 : (y>100 ? 600 : x)) + 0.5:(y'=min(y+1,499));\n"
      "endmodule\n";
  const std::string e1 = build_error(range, threads(1));
  EXPECT_NE(e1.find("outside its range"), std::string::npos) << e1;
  const std::string sum =
      "dtmc\nmodule walk\n  x : [0..599];\n  y : [0..499];\n"
      "  [] true -> 0.5:(x'=min(x+1,599)) + (y>300 & x>400 ? 0.4 : 0.5):(y'=min(y+1,499));\n"
      "endmodule\n";
  const std::string e2 = build_error(sum, threads(1));
  EXPECT_NE(e2.find("sum to"), std::string::npos) << e2;
  BuildOptions strict1 = threads(1), strict2 = threads(2);
  strict1.fix_deadlocks = strict2.fix_deadlocks = false;
  const std::string dead =
      "dtmc\nmodule walk\n  x : [0..599];\n  y : [0..499];\n"
      "  [] x<599 | y<400 -> 0.5:(x'=min(x+1,599)) + 0.5:(y'=min(y+1,499));\nendmodule\n";
  const std::string e3 = build_error(dead, strict1);
  EXPECT_NE(e3.find("deadlock in state"), std::string::npos) << e3;
  BuildOptions few1 = threads(1), few2 = threads(2);
  few1.max_states = few2.max_states = 100000;
  const std::string e4 = build_error(kGrid, few1);
  EXPECT_NE(e4.find("more than 100000 states"), std::string::npos) << e4;
  for (int rep = 0; rep < 3; ++rep) {
    SCOPED_TRACE(rep);
    EXPECT_EQ(build_error(range, threads(2)), e1);
    EXPECT_EQ(build_error(sum, threads(2)), e2);
    EXPECT_EQ(build_error(dead, strict2), e3);
    EXPECT_EQ(build_error(kGrid, few2), e4);
  }
}

}  // namespace
}  // namespace recur::model::build
