// libFuzzer target: the scenario reader (read_scenario) and, for scenarios that read, the
// cheap steps that consume one without a solver: the PRISM text of M and M' (which must parse
// and check with recur's own front end, as the pipeline loads it), a schedule CSV read against
// the scenario, the simulator, and M^sigma of a legal schedule. The input is a scenario,
// optionally followed by a line "%%" and a schedule CSV; without one the harness writes a
// schedule naming every robot and place as CSV and reads it back, then simulates the schedule
// that keeps every robot on its charger.
// Bad input must come back as diagnostics or a user-input recur::Error (Input, Usage); a
// crash, a sanitizer report, another exception, an Internal error or generated PRISM text
// that does not load is a finding.
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "recur/base/error.h"
#include "recur/lang/parser.h"
#include "recur/lang/program.h"
#include "recur/scenario/generate.h"
#include "recur/scenario/schedule.h"
#include "recur/scenario/simulate.h"
#include "recur/scenario/yaml_reader.h"

namespace {

using namespace recur;
using namespace recur::scenario;

[[noreturn]] void finding(const std::string& what, const std::string& detail) {
  std::fprintf(stderr, "scenario_fuzzer: %s\n%s\n", what.c_str(), detail.c_str());
  std::abort();
}

// The generated text is what synth and verify load: it must parse and check.
void must_load(const std::string& name, const GeneratedModel& m) {
  SourceFile f{name + ".prism", m.prism};
  auto parsed = lang::parse_program(f);
  if (!parsed.value) finding(name + " does not parse", parsed.diags.render_all(f));
  auto checked = lang::check_program(*parsed.value, f, {});
  if (!checked.value) finding(name + " does not check", checked.diags.render_all(f));
  SourceFile p{name + ".props", m.props};
  auto props = lang::parse_properties(p);
  if (!props.value) finding(name + ".props does not parse", props.diags.render_all(p));
}

// Generation enumerates every joint move (places!/(places-robots)! of them), each a few lines
// of O(places + robots) characters, so the text of M grows as places^robots. Under the
// sanitizers writing and checking it costs about 50 us per unit of this budget: 400 keeps an
// input near 20 ms and still covers the two-robot school (42 moves of 9). Bigger models, as
// examples/eleven-rooms.yaml (2184 moves, 2.6 MB of M), are the golden tests' business.
constexpr uint64_t kGenerationBudget = 400;
// A schedule has (T+1) * robots rows, and the simulator's fixed points of ω iterate the period
// map up to capacity (or threshold) times, each a pass over T steps: linear in the values, so
// a battery of 10^9 is slow by design, not a bug. Past these budgets (rows of one pass, and
// rows times iterations) the schedule steps are skipped.
constexpr uint64_t kPassBudget = 20000;
constexpr uint64_t kSimulationBudget = 2000000;

uint64_t generation_cost(const Scenario& s) {
  uint64_t actions = 1;
  const uint64_t n = s.places.size(), k = s.robots.size();
  for (uint64_t i = 0; i < k; ++i) {
    if (i >= n) return 0;  // more robots than places: no joint move at all
    actions *= n - i;
    if (actions > kGenerationBudget) return kGenerationBudget + 1;
  }
  return actions * (n + k);
}

uint64_t simulation_cost(const Scenario& s) {
  uint64_t most = 1;
  for (const auto& r : s.robots) most = std::max<uint64_t>(most, static_cast<uint64_t>(r.capacity));
  for (const auto& r : s.rooms) most = std::max<uint64_t>(most, static_cast<uint64_t>(r.threshold));
  const uint64_t per_pass = (uint64_t{s.period()} + 1) * (s.robots.size() + s.rooms.size() + 1);
  if (most > kSimulationBudget || per_pass > kPassBudget) return kSimulationBudget + 1;
  return most * per_pass;
}

Schedule stay_home(const Scenario& s) {
  std::vector<PlaceId> row;
  for (const auto& r : s.robots) row.push_back(r.start);
  return Schedule{std::vector<std::vector<PlaceId>>(s.period() + 1, row)};
}

// Robot r at place (r + t) mod n: not a legal schedule, but one that names every place and
// every robot, for the CSV round trip.
Schedule tour(const Scenario& s) {
  Schedule out;
  const size_t n = s.places.size();
  for (uint32_t t = 0; t <= s.period(); ++t) {
    out.place.emplace_back();
    for (size_t r = 0; r < s.robots.size(); ++r)
      out.place.back().push_back(static_cast<PlaceId>((r + t) % n));
  }
  return out;
}

void consume(const Scenario& s, const std::string& csv, bool has_csv) {
  if (generation_cost(s) <= kGenerationBudget) {
    // M needs the rooms' pr to be a distribution (generate_m refuses others, an Input error);
    // the rest of the pipeline does not.
    if (!pr_distribution_error(s, "M")) must_load("M", generate_m(s));
    must_load("Mprime", generate_mprime(s));
  }
  if (simulation_cost(s) > kSimulationBudget) return;
  Schedule schedule = stay_home(s);
  if (has_csv) {
    SourceFile f{"fuzz.csv", csv};
    auto r = read_schedule_csv(s, f);
    if (!r.schedule) {
      (void)r.diagnostics.render_all(f);
      return;
    }
    schedule = *r.schedule;
  } else {
    // What synth writes, verify must read back unchanged.
    const Schedule written = tour(s);
    SourceFile f{"schedule.csv", write_schedule_csv(s, written)};
    auto r = read_schedule_csv(s, f);
    if (!r.schedule) finding("a written schedule does not read back", r.diagnostics.render_all(f));
    if (r.schedule->place != written.place) finding("a schedule changes on reading back", f.text);
  }
  (void)schedule_json(s, schedule);
  (void)schedule_table(s, schedule);
  SimulationResult sim = simulate(s, schedule);
  if (sim.legal && generation_cost(s) <= kGenerationBudget)
    must_load("Msigma", generate_msigma(s, schedule, sim.omega));
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size > 16 * 1024) return 0;
  const std::string text(reinterpret_cast<const char*>(data), size);
  const size_t cut = text.find("\n%%\n");
  const bool has_csv = cut != std::string::npos;
  SourceFile f{"fuzz.yaml", has_csv ? text.substr(0, cut + 1) : text};
  const std::string csv = has_csv ? text.substr(cut + 4) : "";
  try {
    ReadResult r = read_scenario(f);
    (void)r.diagnostics.render_all(f);
    if (!r.scenario) return 0;
    consume(*r.scenario, csv, has_csv);
  } catch (const Error& e) {
    if (e.kind() == ErrorKind::Internal) finding("internal error", e.what());
  }
  return 0;
}
