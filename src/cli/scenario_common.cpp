#include "cli/scenario_common.h"

#include <filesystem>
#include <iostream>
#include <system_error>

#include "cli/engine_options.h"
#include "recur/base/atomic_file.h"
#include "recur/base/error.h"
#include "recur/scenario/generate.h"
#include "recur/scenario/schedule.h"
#include "recur/scenario/yaml_reader.h"

namespace recur::cli {

scenario::Scenario load_scenario(const std::string& path) {
  SourceFile f{path, read_file(path)};
  auto r = scenario::read_scenario(f);
  if (!r.scenario) throw Error::input(r.diagnostics.render_all(f));
  // Warnings (a use window off the step grid) go to stderr, whatever the output mode.
  if (!r.diagnostics.all().empty()) std::cerr << r.diagnostics.render_all(f);
  // The file's stem stands in for a missing name, made a valid name first: a file name may
  // hold a line break, which would end the generated models' header comment.
  if (r.scenario->name.empty()) r.scenario->name = scenario::default_name(path);
  return *r.scenario;
}

scenario::Schedule load_schedule(const scenario::Scenario& s, const std::string& path) {
  SourceFile f{path, read_file(path)};
  auto r = scenario::read_schedule_csv(s, f);
  if (!r.schedule) throw Error::input(r.diagnostics.render_all(f));
  return *r.schedule;
}

void require_pr_distribution(const scenario::Scenario& s, const std::string& path,
                             const std::string& who) {
  if (auto d = scenario::pr_distribution_error(s, who))
    throw Error::input(render(SourceFile{path, read_file(path)}, *d));
}

logic::EngineOptions engine_options(const CliOptions& o, const scenario::Scenario& s) {
  logic::EngineOptions eo = engine_options(o);
  // CliOptions' default (10) is PRISM's; a scenario names its own grid.
  eo.grid_resolution = o.grid_resolution != 10 ? o.grid_resolution : s.synthesis.grid;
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
