// The report's reading of a `recur check --out` folder's results.json.
#include "recur/report/check_results.h"

#include <gtest/gtest.h>

#include <cmath>

#include "recur/base/error.h"

namespace recur::report {
namespace {

const char* kDoc = R"json({
  "command": "check", "model_file": "m.prism", "props_file": "m.props",
  "model": {"type": "mdp", "states": 4, "transitions": 6},
  "results": [
    {"property": "Pmax=? [ F \"A\" ]", "value": 0.5, "error_bound": 0.0},
    {"property": "P>=1 [ F \"A\" ]", "error": "unsupported: x\nmore", "exit_code": 3},
    {"property": "multi(Pmax=? [ F \"A\" ], Pmax=? [ F \"B\" ])", "value": null,
     "note": "no guaranteed error bound", "error_bound": null,
     "pareto": [[0.6, 0.4], [0.0, 1.0], ["Infinity", 0.0]],
     "pareto_objectives": ["Pmax=? [ F \"A\" ]", "Pmax=? [ F \"B\" ]"]}
  ]
})json";

TEST(CheckResults, ReadsResultsAndCurves) {
  const CheckView v = read_check_results("results.json", kDoc);
  ASSERT_EQ(v.results.size(), 3u);
  EXPECT_EQ(v.results[0].result, "0.5 (+/- 0)");
  EXPECT_EQ(v.results[1].result, "error: unsupported: x");
  EXPECT_EQ(v.results[2].result, "Pareto curve, 3 points (no guaranteed error bound)");
  ASSERT_EQ(v.curves.size(), 1u);
  const ParetoCurveView& c = v.curves[0];
  EXPECT_EQ(c.index, 3u);
  EXPECT_EQ(c.axes[0], "Pmax=? [ F \"A\" ]");
  EXPECT_EQ(c.axes[1], "Pmax=? [ F \"B\" ]");
  ASSERT_EQ(c.points.size(), 3u);  // by increasing first objective
  EXPECT_EQ(c.points[0][0], 0.0);
  EXPECT_EQ(c.points[1][0], 0.6);
  EXPECT_TRUE(std::isinf(c.points[2][0]));
  EXPECT_EQ(v.facts.front().second, "m.prism");
}

TEST(CheckResults, RejectsOtherDocuments) {
  EXPECT_THROW(read_check_results("r.json", "not json"), Error);
  EXPECT_THROW(read_check_results("r.json", R"json({"results": []})json"), Error);  // no command
  EXPECT_THROW(read_check_results("r.json", R"json({"command": "check", "results": [
      {"property": "multi(..)", "pareto": [[0, 1]]}]})json"),                       // no axes
               Error);
  EXPECT_THROW(read_check_results("r.json", R"json({"command": "check", "results": [
      {"property": "m", "pareto": [[0, "x"]], "pareto_objectives": ["a", "b"]}]})json"),
               Error);
}

}  // namespace
}  // namespace recur::report
