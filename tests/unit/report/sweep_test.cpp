// The sweep's data: value lists and ranges, the point order, shards, the journal's records and
// its torn lines, best and border points, the summary documents; the Pareto front read back
// from synth's verdicts.json.
#include "recur/report/sweep.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <set>

#include "recur/base/error.h"
#include "recur/report/journal.h"
#include "recur/report/report.h"
#include "recur/report/tools.h"
#include "recur/scenario/yaml_reader.h"
#include "support/recur_test.h"

namespace recur::report {
namespace {

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

scenario::Scenario reduced() {
  const std::string path = recur::test::source_path("examples/reduced.yaml");
  auto r = scenario::read_scenario(SourceFile{path, slurp(path)});
  EXPECT_TRUE(r.scenario.has_value());
  return *r.scenario;
}

PointResult result(uint32_t g, double a, double pr, const std::string& cls, int64_t energy) {
  PointResult r;
  r.grid = g;
  r.a_bit = a;
  r.pr = pr;
  r.cumulative_pr = 4 * pr;
  r.cls = cls;
  r.energy = energy;
  return r;
}

TEST(SweepValues, ListsAndRangesAreExactDecimals) {
  EXPECT_EQ(parse_values("--a-bit", "1,3,6"), (std::vector<double>{1, 3, 6}));
  const std::vector<double> pr = parse_values("--pr", "0.02:0.16:0.02");
  ASSERT_EQ(pr.size(), 8u);
  EXPECT_EQ(pr[2], 0.06);  // not 0.06000000000000001
  EXPECT_EQ(pr[7], 0.16);
  EXPECT_EQ(parse_values("--x", "1,10:30:10"), (std::vector<double>{1, 10, 20, 30}));
  EXPECT_EQ(parse_grids("--grid", "1:4"), (std::vector<uint32_t>{1, 2, 3, 4}));
  EXPECT_THROW(parse_values("--pr", "0.1,,0.2"), Error);
  EXPECT_THROW(parse_values("--pr", "0.2:0.1"), Error);
  EXPECT_THROW(parse_values("--pr", "abc"), Error);
  EXPECT_THROW(parse_values("--pr", "0.1,0.1"), Error);
  EXPECT_THROW(parse_grids("--grid", "1.5"), Error);
  EXPECT_THROW(parse_grids("--grid", "0:2"), Error);
}

TEST(SweepValues, PaperGridHas320Points) {
  const SweepSpec spec = paper_spec();
  const auto pts = points(spec);
  ASSERT_EQ(pts.size(), 320u);
  EXPECT_EQ(pts[0].grid, 1u);
  EXPECT_EQ(pts[0].a_bit, 1);
  EXPECT_EQ(pts[0].pr, 0.02);
  EXPECT_EQ(pts[1].a_bit, 3);   // a_bit innermost
  EXPECT_EQ(pts[10].pr, 0.04);  // then pr
  EXPECT_EQ(pts[80].grid, 2u);  // grid outermost
}

TEST(SweepShards, PartitionThePoints) {
  const auto pts = points(paper_spec());
  for (uint32_t n : {1u, 2u, 3u, 7u, 320u, 500u}) {
    std::vector<int> hits(pts.size(), 0);
    for (uint32_t i = 1; i <= n; ++i)
      for (const auto& p : pts)
        if (in_shard(p, Shard{i, n})) ++hits[p.index];
    for (int h : hits) EXPECT_EQ(h, 1) << "n = " << n;
  }
  EXPECT_EQ(parse_shard("2/8").index, 2u);
  EXPECT_EQ(parse_shard("2/8").count, 8u);
  for (const char* bad : {"0/4", "5/4", "1", "a/b", "1/0", "-1/4", "1/4x"})
    EXPECT_THROW(parse_shard(bad), Error) << bad;
}

TEST(SweepPoint, SpreadsPrOverTheRoomsAndRefusesMoreThanOne) {
  const scenario::Scenario s = reduced();
  const scenario::Scenario at = scenario_at(s, SweepPoint{0, 3, 17, 0.04});
  EXPECT_EQ(at.synthesis.a_bit, 17);
  EXPECT_EQ(at.synthesis.grid, 3u);
  for (const auto& r : at.rooms) EXPECT_EQ(r.pr, 0.04);
  EXPECT_THROW(scenario_at(s, SweepPoint{0, 1, 1, 0.3}), Error);  // 4 x 0.3 > 1
}

TEST(SweepRecord, RoundTripsThroughOneJsonLine) {
  PointResult r = result(2, 316, 0.1, "correct", 52);
  r.lower = 6408.643942;
  r.upper = 8168.452993;
  r.model_states = 4535;
  r.failing = {"omegaC:R2"};
  r.schedule = {{"C1", "R1", "C1"}};
  r.message = "a \"quoted\" message";
  r.synthesis_s = 0.25;
  const std::string line = to_json_line(r);
  EXPECT_EQ(line.find('\n'), std::string::npos);
  auto back = from_json_line(line);
  ASSERT_TRUE(back.has_value());
  EXPECT_EQ(to_json_line(*back), line);
  EXPECT_FALSE(from_json_line(line.substr(0, line.size() / 2)).has_value());
  EXPECT_FALSE(from_json_line("").has_value());
  EXPECT_FALSE(from_json_line("[1,2]").has_value());
}

TEST(SweepJournal, DropsATornLastLineAndAppendsWholeLines) {
  const std::string dir = testing::TempDir() + "/journal-" + std::to_string(::getpid());
  std::filesystem::create_directories(dir);
  const std::string path = dir + "/results.jsonl";
  {
    std::ofstream out(path);
    out << "one\ntwo\nthr";  // a write cut short
  }
  {
    Journal j(path);
    EXPECT_EQ(j.existing(), (std::vector<std::string>{"one", "two"}));
    EXPECT_EQ(j.dropped_bytes(), 3u);
    EXPECT_THROW(Journal{path}, Error);  // locked by j
    j.append("three");
  }
  EXPECT_EQ(slurp(path), "one\ntwo\nthree\n");
  Journal again(path);
  EXPECT_EQ(again.existing().size(), 3u);
  EXPECT_EQ(again.dropped_bytes(), 0u);
  std::filesystem::remove_all(dir);
}

TEST(SweepSummary, MarksTheLeastEnergyRecurrentPointAndTheBorder) {
  SweepSpec spec{{1, 10, 100}, {0.02, 0.04}, {1, 2}};
  std::vector<PointResult> rs = {
      // g = 1: recurrent on the right, at both pr.
      result(1, 1, 0.02, "incorrect", 5), result(1, 10, 0.02, "correct", 40),
      result(1, 100, 0.02, "recurrent", 70), result(1, 1, 0.04, "incorrect", 5),
      result(1, 10, 0.04, "recurrent", 64), result(1, 100, 0.04, "recurrent", 84),
      // g = 2: nothing recurrent, one point missing.
      result(2, 1, 0.02, "incorrect", 5), result(2, 10, 0.02, "limit", 0)};
  rs.push_back(rs[4]);  // a duplicate: the first is kept
  rs.back().energy = 1;
  SweepSummary s = summarise("t", 4, spec, rs);
  ASSERT_EQ(s.grids.size(), 2u);
  EXPECT_EQ(s.total, 12u);
  const GridSummary& g1 = s.grids[0];
  EXPECT_EQ(g1.done, 6u);
  EXPECT_EQ(g1.recurrent, 3u);
  ASSERT_TRUE(g1.best.has_value());
  EXPECT_EQ(*s.results[*g1.best].energy, 64);
  EXPECT_EQ(s.results[*g1.best].a_bit, 10);
  // Border: (10,0.02)c-(100,0.02)R, (1,0.04)x-(10,0.04)R, (10,0.02)c-(10,0.04)R.
  std::set<std::pair<double, double>> border;
  for (size_t i : g1.border) border.insert({s.results[i].a_bit, s.results[i].pr});
  EXPECT_EQ(border, (std::set<std::pair<double, double>>{{100, 0.02}, {10, 0.04}}));
  const GridSummary& g2 = s.grids[1];
  EXPECT_EQ(g2.done, 2u);
  EXPECT_EQ(g2.stopped, 1u);
  EXPECT_FALSE(g2.best.has_value());
  // The documents.
  const std::string md = summary_markdown(s);
  EXPECT_NE(md.find("| 1 | 6/6 | 2 | 1 | 3 | 0 | a_bit=10, pr=0.04 (cumulative 0.16) | 64 | 2 |"),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("| 0.16 | x' | R*' | R |"), std::string::npos) << md;
  const std::string csv = results_csv(s);
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 9);  // header + 8 done points
  EXPECT_NE(summary_json(s).find("\"energy\": 64"), std::string::npos);
}

// One row of RFC 4180 CSV (quoted cells may hold commas, "" and line breaks).
std::vector<std::string> csv_row(const std::string& text, size_t& pos) {
  std::vector<std::string> cells(1);
  bool quoted = false;
  for (; pos < text.size(); ++pos) {
    const char c = text[pos];
    if (quoted) {
      if (c == '"' && pos + 1 < text.size() && text[pos + 1] == '"') cells.back() += text[++pos];
      else if (c == '"') quoted = false;
      else cells.back() += c;
    } else if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      cells.emplace_back();
    } else if (c == '\n') {
      ++pos;
      break;
    } else {
      cells.back() += c;
    }
  }
  return cells;
}

// results.csv (issue 11): text cells that start like formulas are neutralised, numbers are
// not; the failing requirements and the schedule split on commas, which names cannot hold,
// though they may hold spaces, '|' and ';'.
TEST(ResultsCsv, TextCellsNeutralisedNumbersKeptListsSplitOnCommas) {
  PointResult r = result(1, 1, 0.02, "correct", 50);
  r.lower = -1;
  r.failing = {"omegaC:R 1", "FR:B|1;x"};
  r.schedule = {{"C1", "=R 1", "C1"}, {"C 2", "R|2", "C 2"}};
  r.message = "=HYPERLINK(\"http://x\",\"y\")";
  const SweepSummary s = summarise("reduced", 4, paper_spec(), {r});
  const std::string csv = results_csv(s);
  size_t pos = 0;
  const std::vector<std::string> header = csv_row(csv, pos);
  const std::vector<std::string> row = csv_row(csv, pos);
  ASSERT_EQ(row.size(), header.size()) << csv;
  EXPECT_EQ(pos, csv.size()) << csv;
  std::map<std::string, std::string> cell;
  for (size_t i = 0; i < header.size(); ++i) cell[header[i]] = row[i];
  EXPECT_EQ(cell["lower"], "-1");  // a number stays a number
  EXPECT_EQ(cell["energy"], "50");
  EXPECT_EQ(cell["failing"], "omegaC:R 1,FR:B|1;x");
  EXPECT_EQ(cell["schedule"], "C1,=R 1,C1,,C 2,R|2,C 2");
  EXPECT_EQ(cell["message"], "'=HYPERLINK(\"http://x\",\"y\")");
  // The documented reading: split on ",," into robots, then on ",".
  std::vector<std::vector<std::string>> robots(1, std::vector<std::string>(1));
  const std::string& sc = cell["schedule"];
  for (size_t i = 0; i < sc.size(); ++i) {
    if (sc.compare(i, 2, ",,") == 0) {
      robots.push_back({""});
      ++i;
    } else if (sc[i] == ',') {
      robots.back().emplace_back();
    } else {
      robots.back().back() += sc[i];
    }
  }
  EXPECT_EQ(robots, r.schedule);
  // A schedule whose first place starts like a formula: the whole cell is neutralised.
  r.schedule = {{"=C1", "R1", "=C1"}};
  pos = 0;
  const std::string csv2 = results_csv(summarise("reduced", 4, paper_spec(), {r}));
  csv_row(csv2, pos);
  EXPECT_EQ(csv_row(csv2, pos)[19], "'=C1,R1,=C1");
}

TEST(SweepManifest, RoundTrips) {
  const std::string text = manifest_json("reduced", "yaml text", 4, paper_spec());
  Manifest m = read_manifest("sweep.json", text);
  EXPECT_EQ(m.scenario, "reduced");
  EXPECT_EQ(m.rooms, 4u);
  EXPECT_EQ(m.scenario_hash, text_hash("yaml text"));
  EXPECT_EQ(m.spec.prs, paper_spec().prs);
  EXPECT_EQ(m.spec.grids, paper_spec().grids);
  EXPECT_THROW(read_manifest("x.json", "{}"), Error);
}

TEST(ReportPareto, ReadsTheFrontOfSynthsVerdictsAndItsChosenPoint) {
  const scenario::Scenario s = reduced();
  scenario::RunSummary r;
  r.method = "exact";
  r.exact.emplace();
  r.exact->status = "optimal";
  r.exact->objective = "pareto";
  r.exact->pareto = {{12, 40, "optimal", "recurrent"}, {11, 53, "feasible", "recurrent"}};
  r.exact->energy = 53;
  r.exact->worst_contamination = 11;
  const auto v = read_pareto("verdicts.json", scenario::verdicts_json(s, r));
  ASSERT_TRUE(v.has_value());
  EXPECT_EQ(v->scenario, "reduced");
  ASSERT_EQ(v->points.size(), 2u);
  EXPECT_EQ(v->points[0].worst_contamination, 12);
  EXPECT_EQ(v->points[1].energy, 53);
  EXPECT_EQ(v->points[1].status, "feasible");
  EXPECT_EQ(v->chosen, std::optional<size_t>(1));
  EXPECT_TRUE(v->complete);
  // The energy objective writes no front; an empty front (infeasible) draws nothing.
  r.exact->objective = "energy";
  r.exact->pareto.clear();
  EXPECT_FALSE(read_pareto("verdicts.json", scenario::verdicts_json(s, r)).has_value());
  r.exact->objective = "pareto";
  EXPECT_FALSE(read_pareto("verdicts.json", scenario::verdicts_json(s, r)).has_value());
  EXPECT_THROW(read_pareto("verdicts.json", "{\"exact\": {\"pareto\": {}}}"), Error);
  EXPECT_THROW(read_pareto("verdicts.json", "not json"), Error);
}

TEST(ReportTools, Base64AndQuoting) {
  EXPECT_EQ(base64(""), "");
  EXPECT_EQ(base64("f"), "Zg==");
  EXPECT_EQ(base64("fo"), "Zm8=");
  EXPECT_EQ(base64("foo"), "Zm9v");
  EXPECT_EQ(base64("foobar"), "Zm9vYmFy");
  EXPECT_EQ(html_escape("<a&\"b\">"), "&lt;a&amp;&quot;b&quot;&gt;");
  EXPECT_EQ(gnuplot_quote("it's"), "'it''s'");
  EXPECT_EQ(dot_quote("a\"b"), "\"a\\\"b\"");
  EXPECT_FALSE(tool_available("recur-no-such-program"));
}

}  // namespace
}  // namespace recur::report
