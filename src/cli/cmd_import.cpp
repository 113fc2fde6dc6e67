// `recur import rmf MAP.building.yaml [--level L] [--graph N] [--robots N] [--speed M/S]
// [--step 15m] [--period N] [--rate N] [--threshold N] [--capacity N] [--charge N]
// [--discharge N] [--out FILE]`: a scenario from an Open-RMF building map (docs/open-rmf.md).
// The scenario goes to stdout or FILE, the report of what was mapped to stderr. The text is
// read back with the scenario reader before it is written: what the import writes is a
// scenario recur accepts.
#include <filesystem>
#include <iostream>
#include <optional>

#include "cli/commands.h"
#include "recur/base/atomic_file.h"
#include "recur/base/edit_distance.h"
#include "recur/base/error.h"
#include "recur/formats/rmf_import.h"
#include "recur/formats/rmf_map.h"
#include "recur/scenario/yaml_reader.h"

namespace recur::cli {

namespace {

std::optional<int64_t> whole(const std::string& flag, const std::string& text) {
  if (text.empty()) return std::nullopt;
  size_t pos = 0;
  int64_t v = 0;
  try {
    v = std::stoll(text, &pos);
  } catch (const std::exception&) {
    pos = 0;
  }
  if (pos != text.size() || pos == 0)
    throw Error::usage("error: " + flag + ": not a whole number: \"" + text + "\"");
  return v;
}

double speed(const std::string& text) {
  if (text.empty()) return 0.5;
  size_t pos = 0;
  double v = 0;
  try {
    v = std::stod(text, &pos);
  } catch (const std::exception&) {
    pos = 0;
  }
  if (pos != text.size() || pos == 0 || !(v > 0) || v > 1e6)
    throw Error::usage("error: --speed: not a positive speed in m/s: \"" + text + "\"");
  return v;
}

// "15m" or "1h" (the scenario's time.step syntax).
int64_t step_minutes(const std::string& text) {
  if (text.empty()) return 15;
  const char unit = text.back();
  const std::string digits = text.substr(0, text.size() - 1);
  const bool ok = (unit == 'm' || unit == 'h') && !digits.empty() && digits.size() <= 6 &&
                  digits.find_first_not_of("0123456789") == std::string::npos;
  const int64_t n = ok ? std::stoll(digits) * (unit == 'h' ? 60 : 1) : 0;
  if (n < 1) throw Error::usage("error: --step: not a step length Nm or Nh: \"" + text + "\"");
  return n;
}

// The file's stem without ".building" (office.building.yaml gives "office").
std::string map_name(const std::string& path) {
  std::string stem = std::filesystem::path(path).filename().string();
  for (const char* ext : {".yaml", ".yml", ".building"})
    if (stem.size() > std::string(ext).size() &&
        stem.compare(stem.size() - std::string(ext).size(), std::string::npos, ext) == 0)
      stem.resize(stem.size() - std::string(ext).size());
  return scenario::default_name(stem);
}

}  // namespace

int run_import(const CliOptions& o) {
  if (o.import_kind != "rmf")
    throw Error::usage("error: recur import: unknown map format \"" + o.import_kind +
                       "\" (recur imports rmf: Open-RMF building maps)" +
                       did_you_mean(o.import_kind, {"rmf"}));
  const SourceFile file{o.map_file, read_file(o.map_file)};
  formats::RmfReadResult map = formats::read_rmf_map(file);
  if (!map.map) throw Error::input(map.diagnostics.render_all(file));

  formats::ImportOptions io;
  io.level = o.level;
  io.graph = whole("--graph", o.graph);
  if (const auto n = whole("--robots", o.robots)) {
    if (*n < 1 || *n > 100000) throw Error::usage("error: --robots must be at least 1");
    io.robots = static_cast<uint32_t>(*n);
  }
  io.speed_mps = speed(o.speed);
  io.step_minutes = step_minutes(o.step);
  if (const auto n = whole("--period", o.period)) {
    if (*n < 2 || *n > 1000000) throw Error::usage("error: --period must be at least 2 steps");
    io.period = static_cast<uint32_t>(*n);
  }
  io.rate = whole("--rate", o.rate);
  io.threshold = whole("--threshold", o.threshold);
  io.capacity = whole("--capacity", o.capacity);
  io.charge = whole("--charge", o.charge);
  io.discharge = whole("--discharge", o.discharge);
  io.name = map_name(o.map_file);
  if (map.map->levels.size() > 1) {
    const std::string level =
        o.level.empty() && !map.map->levels.empty() ? map.map->levels.front().name : o.level;
    if (scenario::name_problem(io.name + "-" + level).empty()) io.name += "-" + level;
  }

  const formats::ImportResult r = formats::import_rmf(*map.map, file, io);
  const SourceFile written{o.out_dir.empty() ? "<stdout>" : o.out_dir, r.scenario};
  const scenario::ReadResult check = scenario::read_scenario(written);
  if (!check.scenario)
    throw Error::internal("the imported scenario does not read back:\n" +
                          check.diagnostics.render_all(written));
  if (!o.quiet)
    for (const std::string& line : r.report) std::cerr << "import: " << line << "\n";
  if (o.out_dir.empty())
    std::cout << r.scenario;
  else
    write_file_atomic(o.out_dir, r.scenario);
  return 0;
}

}  // namespace recur::cli
