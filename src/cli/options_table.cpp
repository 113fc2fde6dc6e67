#include "cli/options_table.h"

#include <CLI/CLI.hpp>
#include <cmath>
#include <cstdlib>
#include <functional>
#include <map>
#include <set>
#include <unistd.h>

#include "cli/options.h"
#include "recur/base/error.h"
#include "recur/scenario/exports.h"

namespace recur::cli {

namespace {

struct OptionRow {
  const char* flag;            // as on the command line, "--const"
  const char* help;
  std::set<std::string> commands;
  std::function<CLI::Option*(CLI::App&, const char* flag, const char* help, CliOptions&)> bind;
  /// Checks the text of a value before it is converted: "" when fine, else what is wrong.
  std::function<std::string(const std::string&)> check = nullptr;
};

// --timeout: a positive number of seconds (a huge one, or inf, means no limit: app.cpp).
std::string check_seconds(const std::string& text) {
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (text.empty() || *end != '\0' || std::isnan(v))
    return "not a number of seconds: \"" + text + "\"";
  if (!(v > 0)) return "must be positive, not " + text + " (leave --timeout out for no limit)";
  return "";
}

// --max-states: a whole number of states, at least 1 (CLI11 would wrap -1 to 2^64-1).
std::string check_count(const std::string& text) {
  const bool digits = !text.empty() && text.find_first_not_of("0123456789") == std::string::npos;
  if (!digits) return "not a whole number of states: \"" + text + "\"";
  if (text.find_first_not_of('0') == std::string::npos)
    return "must be at least 1 (leave --max-states out for no limit)";
  return "";
}

template <typename T>
auto value(T CliOptions::*field) {
  return [field](CLI::App& app, const char* flag, const char* help, CliOptions& o) {
    return app.add_option(flag, o.*field, help);
  };
}
auto flag(bool CliOptions::*field) {
  return [field](CLI::App& app, const char* f, const char* help, CliOptions& o) {
    return app.add_flag(f, o.*field, help);
  };
}

const std::set<std::string> kModelCommands = {"check"};
const std::set<std::string> kScenarioCommands = {"model", "synth", "verify", "sweep"};
const std::set<std::string> kSolvingCommands = {"check", "synth", "verify", "sweep"};

std::set<std::string> all_of(std::initializer_list<std::set<std::string>> sets) {
  std::set<std::string> out;
  for (const auto& s : sets) out.insert(s.begin(), s.end());
  return out;
}

const std::vector<OptionRow>& rows() {
  static const std::vector<OptionRow> table = {
      {"--props", "PRISM properties file", kModelCommands, value(&CliOptions::props_file)},
      {"--prop", "a property given on the command line (may repeat)", kModelCommands,
       value(&CliOptions::prop_texts)},
      {"--property", "check only property N of the file (1-based; may repeat)", kModelCommands,
       value(&CliOptions::property_indices)},
      {"--const", "values of undefined constants: a=1,b=2 or ranges N=1:4, x=0:0.5:2",
       kModelCommands, value(&CliOptions::constants)},
      {"--epsilon", "convergence threshold of iterative methods (default 1e-6)", kSolvingCommands,
       value(&CliOptions::epsilon)},
      {"--absolute", "use the absolute instead of the relative convergence criterion",
       kSolvingCommands, flag(&CliOptions::absolute)},
      {"--max-iters", "iteration cap of iterative methods (default 100000)", kSolvingCommands,
       value(&CliOptions::max_iters)},
      {"--sound", "certified results within epsilon, with their error bound (the default)",
       kSolvingCommands, flag(&CliOptions::sound)},
      {"--plain-vi", "PRISM's plain value iteration, for comparison: no guaranteed error bound",
       kSolvingCommands, flag(&CliOptions::plain_vi)},
      {"--exact", "exact rational arithmetic (PRISM's -exact): results as fractions like 1/3",
       {"check"}, flag(&CliOptions::exact)},
      {"--gauss-seidel", "Gauss-Seidel value iteration", kSolvingCommands,
       flag(&CliOptions::gauss_seidel)},
      // Not on sweep (its resolutions are --grid) nor verify (no synthesis): a flag that a
      // command would silently ignore must not be accepted by it.
      {"--gridresolution", "POMDP fixed-grid resolution (default 10; synth: the scenario's)",
       {"check", "synth"}, value(&CliOptions::grid_resolution)},
      {"--no-fix-deadlocks", "treat deadlock states as an error instead of adding self-loops",
       kSolvingCommands, flag(&CliOptions::no_fix_deadlocks)},
      {"--max-states", "stop (exit 4) when a model or belief space exceeds N states",
       all_of({kSolvingCommands, {"model", "robustness", "replan"}}), value(&CliOptions::max_states), check_count},
      {"--memory-limit", "stop (exit 4) before exceeding this much memory, e.g. 8g (default: 80% of RAM)",
       all_of({kSolvingCommands, {"model"}}), value(&CliOptions::memory_limit)},
      {"--timeout",
       "stop (exit 4) after this many seconds; synth (auto, exact, large-scale): planning stops "
       "at 3/4 of it with the best verified schedule and a lower bound (exit 4 only when none "
       "was found)",
       all_of({kSolvingCommands, {"model", "robustness", "replan"}}), value(&CliOptions::timeout), check_seconds},
      {"--json", "print one JSON document on stdout and nothing else",
       all_of({kSolvingCommands, {"model", "report", "sweep-merge", "robustness", "replan"}}), flag(&CliOptions::json)},
      {"--quiet", "no progress on stderr",
       all_of({kSolvingCommands, {"model", "report", "sweep-merge", "robustness", "replan", "import"}}), flag(&CliOptions::quiet)},
      {"--progress",
       "progress lines on stderr even when it is not a terminal (a log file, a pipe), also "
       "with --json (whose document stays alone on stdout); --quiet still silences them",
       kSolvingCommands, flag(&CliOptions::progress)},
      {"--export-model", "write the built model in PRISM's explicit formats (BASE.tra, ...)",
       kModelCommands, value(&CliOptions::export_model)},
      {"--out", "write the outputs into folder DIR (created when missing); import: the scenario into FILE",
       {"check", "model", "synth", "verify", "sweep", "sweep-merge", "report", "robustness", "replan", "import"},
       value(&CliOptions::out_dir)},
      {"--schedule", "the schedule CSV (step,robot,place) to verify or analyse",
       {"verify", "robustness", "replan"},
       value(&CliOptions::schedule_file)},
      {"--at", "replan: the replanning time, a step's clock time HH:MM or step:N", {"replan"},
       value(&CliOptions::replan_at)},
      {"--state", "replan: the state at that time (JSON: robots' places and charges, rooms' "
       "contamination; default: the state the schedule reaches)", {"replan"},
       value(&CliOptions::state_file)},
      {"--down", "replan: a robot out of service from then on (stays put, blocks its place); "
       "may repeat", {"replan"}, value(&CliOptions::down)},
      {"--method",
       "synthesis method: auto (default; the exact search, then the large-scale method where "
       "the search does not finish), exact (the complete search: the optimal schedule, or "
       "that none exists), large-scale (column generation on CLP/CBC: a schedule with a lower "
       "bound, for big buildings) or grid (the paper's POMDP fixed-grid method); replan: auto, "
       "exact or large-scale, the same choice; robustness: "
       "exact (the induced Markov chain), monte-carlo or auto (exact when it fits, the default)",
       {"synth", "robustness", "replan"}, value(&CliOptions::method)},
      {"--margin",
       "synth (auto, exact, large-scale): keep every room K steps below its threshold and every "
       "battery K steps above empty, as hard constraints (default 0)",
       {"synth"}, value(&CliOptions::margin)},
      {"--max-contamination",
       "synth (auto, exact, large-scale): the least energy with every room at most CAP at every "
       "step: a number (4) or a share of each room's threshold (80%)",
       {"synth"}, value(&CliOptions::max_contamination)},
      {"--periods", "robustness: also the probability of a violation within N periods (default 1)",
       {"robustness"}, value(&CliOptions::periods)},
      {"--samples", "robustness: Monte Carlo runs (default 100000)", {"robustness"},
       value(&CliOptions::samples)},
      {"--seed", "robustness: seed of the Monte Carlo runs (default 1; same seed, same result)",
       {"robustness"}, value(&CliOptions::seed)},
      {"--objective",
       "exact method: energy (default), max-contamination (least worst contamination, then "
       "least energy), pareto (the front of both) or robust (the largest margin within "
       "--max-extra-energy)",
       {"synth"}, value(&CliOptions::objective)},
      {"--max-extra-energy",
       "synth --objective robust: the energy the margin may cost on top of the margin-0 "
       "optimum, as a percentage (10%, the default) or in energy units (12)",
       {"synth"}, value(&CliOptions::max_extra_energy)},
      {"--min-robots",
       "exact method: the least number of the scenario's robots with a recurrent schedule, "
       "and its energy",
       {"synth"}, flag(&CliOptions::min_robots)},
      {"--calendar-date",
       "the day the calendars (schedule.ics) start on, YYYY-MM-DD (default: today, UTC)",
       {"synth"}, value(&CliOptions::calendar_date),
       [](const std::string& text) {
         scenario::CalendarDate d;
         return scenario::parse_calendar_date(text, d)
                    ? std::string()
                    : "not a date YYYY-MM-DD: \"" + text + "\"";
       }},
      {"--rmf-fleet", "the fleet named in the Open-RMF task requests (default: the scenario's name)",
       {"synth"}, value(&CliOptions::rmf_fleet)},
      {"--level", "import: the map's level to import (default: its first)", {"import"},
       value(&CliOptions::level)},
      {"--graph", "import: only the lanes of nav graph N (graph_idx; default: every lane)",
       {"import"}, value(&CliOptions::graph)},
      {"--robots", "import: N robots, the map's spawned robots first, then robots on free "
       "chargers (default: the spawned robots, or one)", {"import"}, value(&CliOptions::robots)},
      {"--speed", "import: the robots' speed in m/s (default 0.5; a lane's speed_limit may lower it)",
       {"import"}, value(&CliOptions::speed)},
      {"--step", "import: the scenario's step, Nm or Nh (default 15m)", {"import"},
       value(&CliOptions::step)},
      {"--period", "import: the period in steps (default: a day's steps)", {"import"},
       value(&CliOptions::period)},
      {"--rate", "import: every room's contamination rate per step (default 1)", {"import"},
       value(&CliOptions::rate)},
      {"--threshold", "import: every room's threshold (default: the steps in 12 h)", {"import"},
       value(&CliOptions::threshold)},
      {"--capacity", "import: every robot's battery capacity (default: the steps in 4 h)",
       {"import"}, value(&CliOptions::capacity)},
      {"--charge", "import: every robot's charge per step on a charger (default: capacity/4)",
       {"import"}, value(&CliOptions::charge)},
      {"--discharge", "import: every robot's discharge per step (default 1)", {"import"},
       value(&CliOptions::discharge)},
      {"--explain", "print every value the scenario resolves to, with its line in the file or the default it takes, and exit", {"synth"},
       flag(&CliOptions::explain)},
      {"--a-bit", "sweep: a_bit values, e.g. 1,3,6 or 1:100:10 (default: the paper's ten)",
       {"sweep"}, value(&CliOptions::a_bit_values)},
      {"--pr", "sweep: per-room pr values, e.g. 0.02:0.16:0.02 (the default, the paper's)",
       {"sweep"}, value(&CliOptions::pr_values)},
      {"--cumulative-pr", "sweep: cumulative pr values, spread evenly over the rooms",
       {"sweep"}, value(&CliOptions::cumulative_pr_values)},
      {"--grid", "sweep: grid resolutions, e.g. 1:4 (the default)", {"sweep"},
       value(&CliOptions::grid_values)},
      {"--jobs", "sweep: worker threads (default: every core); robustness: Monte Carlo threads "
       "(default 2); replan: search threads (default 1, the same schedule every run)", {"sweep", "robustness", "replan"},
       value(&CliOptions::jobs)},
      {"--shard", "sweep: run slice i of n (i/n, 1 <= i <= n); join with sweep-merge",
       {"sweep"}, value(&CliOptions::shard)},
      {"--export-strategy", "write the strategy of the (last) optimising property to FILE",
       kModelCommands, value(&CliOptions::export_strategy)},
  };
  return table;
}

}  // namespace

void add_options(CLI::App& app, const std::string& command, CliOptions& opts) {
  for (const auto& row : rows())
    if (row.commands.count(command)) {
      CLI::Option* opt = row.bind(app, row.flag, row.help, opts);
      if (row.check) {
        auto check = row.check;
        opt->check(CLI::Validator([check](std::string& text) { return check(text); }, ""));
      }
    }
}

std::vector<std::string> all_flag_names() {
  std::vector<std::string> names;
  for (const auto& row : rows()) names.emplace_back(row.flag);
  return names;
}

std::vector<std::string> flag_names_of(const std::string& command) {
  std::vector<std::string> names;
  for (const auto& row : rows())
    if (row.commands.count(command)) names.emplace_back(row.flag);
  return names;
}

std::string flag_instead(const std::string& command, const std::string& flag) {
  // Flags of one command whose meaning another command spells differently.
  static const std::map<std::pair<std::string, std::string>, std::string> instead = {
      {{"sweep", "--gridresolution"}, "--grid"},
  };
  const auto it = instead.find({command, flag});
  return it == instead.end() ? "" : it->second;
}

std::vector<std::string> commands_taking(const std::string& flag) {
  for (const auto& row : rows())
    if (flag == row.flag) return {row.commands.begin(), row.commands.end()};
  return {};
}

size_t parse_memory(const std::string& text) {
  // Without --memory-limit, stop at 80% of the machine's memory: a clean exit 4 with a
  // message beats being killed by the kernel with nothing said.
  if (text.empty()) {
    long pages = ::sysconf(_SC_PHYS_PAGES), page = ::sysconf(_SC_PAGE_SIZE);
    return pages > 0 && page > 0 ? static_cast<size_t>(static_cast<double>(pages) * static_cast<double>(page) * 0.8) : 0;
  }
  size_t pos = 0;
  double v = 0;
  try {
    v = std::stod(text, &pos);
  } catch (const std::exception&) {
    throw Error::usage("error: --memory-limit: not a size: \"" + text + "\" (e.g. 8g, 512m)");
  }
  std::string unit = text.substr(pos);
  double mult = 1;
  if (unit == "k" || unit == "K" || unit == "kb" || unit == "KB") mult = 1024.0;
  else if (unit == "m" || unit == "M" || unit == "mb" || unit == "MB") mult = 1024.0 * 1024;
  else if (unit == "g" || unit == "G" || unit == "gb" || unit == "GB") mult = 1024.0 * 1024 * 1024;
  else if (!unit.empty())
    throw Error::usage("error: --memory-limit: unknown unit \"" + unit + "\" (use k, m or g)");
  if (!(v > 0) || !std::isfinite(v * mult) || v * mult >= 1.8e19)
    throw Error::usage("error: --memory-limit must be a positive size, not \"" + text + "\"");
  return static_cast<size_t>(v * mult);
}

}  // namespace recur::cli
