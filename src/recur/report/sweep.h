#pragma once
// The parameter study of the paper's RQ2 (Section 4.2) as data: the grid of points (a_bit x
// contamination probability x grid resolution), deterministic shards of it, one result per
// point as a JSON line (the sweep's journal, results.jsonl), and the summary (per grid
// resolution the least-energy recurrent point and the border between recurrent and
// non-recurrent settings). Pure functions; running the points is the CLI's job
// (src/cli/cmd_sweep.cpp), and docs/sweep.md explains the files.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "recur/scenario/outputs.h"
#include "recur/scenario/scenario.h"

namespace recur::report {

/// The axes of a sweep. `prs` are per-room probabilities R_i.pr: every room gets the same
/// value, so the cumulative probability of the paper's figure is |rooms| * pr.
struct SweepSpec {
  std::vector<double> a_bits;
  std::vector<double> prs;
  std::vector<uint32_t> grids;
};

/// The paper's grid: a_bit 1,3,6,10,17,32,100,316,1000,3162; R_i.pr 0.02:0.16:0.02; g 1:4.
SweepSpec paper_spec();

/// Values of a flag: "1,3,6" or an inclusive range "from:to:step" (or "from:to", step 1),
/// or a mix "1,10:30:10". Range values are rounded to 12 significant digits, so
/// 0.02:0.16:0.02 gives exactly 0.02, 0.04, ..., 0.16. Throws Error{Usage} naming `flag`.
std::vector<double> parse_values(const std::string& flag, const std::string& text);

/// Grid resolutions: the same syntax with positive integers only ("1:4", "1,3").
std::vector<uint32_t> parse_grids(const std::string& flag, const std::string& text);

/// Shortest text that reads back to the same double ("0.02", "316").
std::string number_text(double v);

/// One point of the grid. `index` is its position in points(): grid resolutions outermost,
/// then pr, then a_bit, each in the order given.
struct SweepPoint {
  uint32_t index = 0;
  uint32_t grid = 1;
  double a_bit = 0;
  double pr = 0;
};

/// Every point of the grid, in index order.
std::vector<SweepPoint> points(const SweepSpec& spec);

/// "g=2 a_bit=316 pr=0.1": identifies a point across runs and machines.
std::string point_key(uint32_t grid, double a_bit, double pr);

/// A deterministic slice: shard i of n (1 <= i <= n) holds the points whose index is i-1
/// modulo n, so each shard gets a similar mix of grid resolutions.
struct Shard {
  uint32_t index = 1;
  uint32_t count = 1;
};

/// "i/n"; throws Error{Usage}.
Shard parse_shard(const std::string& text);

bool in_shard(const SweepPoint& p, const Shard& shard);

/// The rooms whose pr a sweep sets: every room but the transit places inside doors of
/// several steps (they never get dirty, their pr stays 0).
size_t swept_rooms(const scenario::Scenario& s);

/// The scenario of one point: a_bit, the grid resolution and every room's pr set. Throws
/// Error{Usage} when |rooms| * pr exceeds 1 (the flag model needs a distribution).
scenario::Scenario scenario_at(const scenario::Scenario& base, const SweepPoint& p);

/// What one point gave. `cls` is "incorrect", "correct", "recurrent", or "limit" / "error"
/// when the run stopped (`message` then says why).
struct PointResult {
  uint32_t grid = 1;
  double a_bit = 0;
  double pr = 0;
  double cumulative_pr = 0;
  std::string cls;
  std::optional<int64_t> energy;
  uint64_t model_states = 0, model_transitions = 0;
  uint64_t msigma_states = 0, msigma_transitions = 0;
  std::optional<double> lower, upper;  ///< the POMDP bounds on M
  double synthesis_s = 0, verification_s = 0, wall_s = 0;
  std::vector<std::string> failing;  ///< "CT:R2", in requirement order
  std::vector<std::vector<std::string>> schedule;  ///< [robot][step] place names
  std::string message;
  // Set by summarise(), not stored in the journal.
  bool best = false;    ///< the least-energy recurrent point of its grid resolution
  bool border = false;  ///< recurrent with a non-recurrent neighbour, or the other way round
};

/// The result of a finished synthesis (RunSummary of the pipeline) at point p.
PointResult result_of(const scenario::Scenario& s, const SweepPoint& p,
                      const scenario::RunSummary& r, double wall_s);

/// The result of a point whose run stopped with `cls` "limit" or "error".
PointResult stopped_result(const scenario::Scenario& s, const SweepPoint& p,
                           const std::string& cls, const std::string& message, double wall_s);

/// One JSON object on one line (no newline): the journal's record of a point.
std::string to_json_line(const PointResult& r);

/// The record of a journal line; nullopt when the line is not a valid record (a torn write).
std::optional<PointResult> from_json_line(const std::string& line);

/// The schedule stored in a result, for the report; throws Error{Input} when a name is unknown.
scenario::Schedule schedule_of(const scenario::Scenario& s, const PointResult& r);

/// Per grid resolution: counts, the least-energy recurrent point, the border.
struct GridSummary {
  uint32_t grid = 1;
  size_t points = 0, done = 0;
  size_t incorrect = 0, correct = 0, recurrent = 0, stopped = 0;
  std::optional<size_t> best;        ///< index into SweepSummary::results
  std::vector<size_t> border;        ///< indices into SweepSummary::results, recurrent side
};

struct SweepSummary {
  std::string scenario;  ///< its name
  size_t rooms = 0;
  SweepSpec spec;
  std::vector<PointResult> results;  ///< the done points of the spec, in point order
  std::vector<GridSummary> grids;    ///< in spec order
  size_t total = 0;                  ///< points of the spec (all shards)
};

/// Keeps the results that are points of `spec` (the first of duplicates), in point order,
/// and marks best and border points. The border is taken on the grid of each resolution:
/// two neighbouring points (next a_bit at the same pr, or next pr at the same a_bit) of
/// which exactly one is recurrent; both are marked, the recurrent one is listed.
SweepSummary summarise(const std::string& scenario_name, size_t rooms, const SweepSpec& spec,
                       const std::vector<PointResult>& results);

/// results.csv: a header and one row per done point, in point order. Text cells follow
/// recur/base/csv.h; `failing` joins "ID:subject" with commas, `schedule` lists each robot's
/// places at t = 0..T with commas, robots separated by an empty item (docs/csv-files.md).
std::string results_csv(const SweepSummary& s);

/// results.jsonl in point order (the canonical file of a finished sweep).
std::string results_jsonl(const SweepSummary& s);

/// summary.md: per grid resolution the counts, the least-energy recurrent point and the
/// border, then the class map (a_bit across, cumulative pr down).
std::string summary_markdown(const SweepSummary& s);

/// summary.json: the same as one JSON document.
std::string summary_json(const SweepSummary& s);

/// A few lines for the terminal.
std::string summary_text(const SweepSummary& s);

/// sweep.json: what a result folder holds (the scenario's name and text hash, the spec),
/// so that a rerun or a merge can refuse a folder of another sweep.
std::string manifest_json(const std::string& scenario_name, const std::string& scenario_text,
                          size_t rooms, const SweepSpec& spec);

struct Manifest {
  std::string scenario;
  std::string scenario_hash;
  size_t rooms = 0;
  SweepSpec spec;
};

/// Reads sweep.json text; throws Error{Input} naming `path` when it is not one.
Manifest read_manifest(const std::string& path, const std::string& text);

/// FNV-1a 64 of the scenario text, as 16 hex digits.
std::string text_hash(const std::string& text);

}  // namespace recur::report
