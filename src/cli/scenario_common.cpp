#include "cli/scenario_common.h"

#include <filesystem>
#include <system_error>

#include "recur/base/atomic_file.h"
#include "recur/base/error.h"
#include "recur/scenario/schedule.h"
#include "recur/scenario/yaml_reader.h"

namespace recur::cli {

scenario::Scenario load_scenario(const std::string& path) {
  SourceFile f{path, read_file(path)};
  auto r = scenario::read_scenario(f);
  if (!r.scenario) throw Error::input(r.diagnostics.render_all(f));
  if (r.scenario->name.empty()) r.scenario->name = std::filesystem::path(path).stem().string();
  return *r.scenario;
}

scenario::Schedule load_schedule(const scenario::Scenario& s, const std::string& path) {
  SourceFile f{path, read_file(path)};
  auto r = scenario::read_schedule_csv(s, f);
  if (!r.schedule) throw Error::input(r.diagnostics.render_all(f));
  return *r.schedule;
}

logic::EngineOptions engine_options(const CliOptions& o, const scenario::Scenario& s) {
  logic::EngineOptions eo;
  eo.solve.epsilon = o.epsilon;
  eo.solve.relative = !o.absolute;
  eo.solve.max_iterations = o.max_iters;
  eo.solve.sound = o.sound;
  eo.solve.gauss_seidel = o.gauss_seidel;
  // CliOptions' default (10) is PRISM's; a scenario names its own grid.
  eo.grid_resolution = o.grid_resolution != 10 ? o.grid_resolution : s.synthesis.grid;
  eo.fix_deadlocks = !o.no_fix_deadlocks;
  eo.max_states = o.max_states;
  eo.memory_limit = parse_memory(o.memory_limit);
  eo.timeout_seconds = o.timeout;
  return eo;
}

void make_dir(const std::string& dir) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw Error::input("error: cannot create the output folder " + dir + ": " + ec.message());
}

void write_output(const std::string& dir, const std::string& name, const std::string& text) {
  write_file_atomic((std::filesystem::path(dir) / name).string(), text);
}

}  // namespace recur::cli
