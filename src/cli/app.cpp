#include "cli/app.h"

#include <CLI/CLI.hpp>
#include <algorithm>
#include <iostream>
#include <new>
#include <chrono>
#include <cstdlib>
#include <string>
#include <thread>
#include <unistd.h>

#include "cli/commands.h"
#include "cli/options.h"
#include "cli/options_table.h"
#include "recur/base/edit_distance.h"
#include "recur/base/error.h"

namespace recur::cli {

namespace {

constexpr double kNoTimeout = 100.0 * 365 * 24 * 3600;

constexpr const char* kExitCodes =
    "Exit codes: 0 done (synth/verify: every requirement holds), 1 a requirement does not "
    "hold, 2 bad input or usage, 3 unsupported feature, 4 a limit was reached, 70 internal "
    "error.";

// CLI11's message for an unknown flag, with a "did you mean" from the flags of the command
// given. A flag that exists but belongs to other commands says which: "did you mean
// --gridresolution" for --gridresolution itself would only confuse.
std::string explain_parse_error(const CLI::ParseError& e, const std::string& command) {
  std::string msg = e.what();
  auto pos = msg.find("--");
  if (pos != std::string::npos) {
    auto end = msg.find_first_of(" \n", pos);
    std::string word = msg.substr(pos, end == std::string::npos ? std::string::npos : end - pos);
    if (!word.empty() && word.back() == ':') word.pop_back();  // "--timeout: must be ..."
    const auto owners = commands_taking(word);
    const auto own = flag_names_of(command);
    if (std::find(own.begin(), own.end(), word) != own.end()) {
      // a flag of this command with a bad value: the message says what is wrong
    } else if (!owners.empty()) {
      msg += " (" + word + " is not an option of `recur " + command + "`; it is one of";
      for (size_t i = 0; i < owners.size(); ++i) msg += (i ? ", " : " ") + owners[i];
      const std::string instead = flag_instead(command, word);
      if (!instead.empty()) msg += "; " + command + " takes " + instead;
      msg += ")";
    } else {
      msg += did_you_mean(word, command.empty() ? all_flag_names() : flag_names_of(command));
    }
  }
  return msg;
}

// --timeout for every command: a watchdog ends the process with exit 4 when time is up. Every
// output is written to a temporary file and renamed, so stopping at any point leaves no
// half-written file behind.
void start_watchdog(double seconds) {
  std::thread([seconds] {
    std::this_thread::sleep_for(std::chrono::duration<double>(seconds));
    std::string msg = "limit reached: --timeout of " + std::to_string(seconds) +
                      " s expired before the command finished (raise --timeout)\n";
    ssize_t ignored = ::write(2, msg.data(), msg.size());
    (void)ignored;
    std::_Exit(4);
  }).detach();
}

}  // namespace

int run(int argc, char** argv) {
  CLI::App app{"recur: synthesise and verify schedules for robot collectives with recurrent "
               "tasks; a PRISM-language model checker (dtmc, mdp, pomdp)"};
  app.footer(kExitCodes);
  app.require_subcommand(1);
  app.set_version_flag("--version", "recur 0.1.0");
  CliOptions opts;
  const Command* chosen = nullptr;
  for (const auto& cmd : commands()) {
    CLI::App* sub = app.add_subcommand(cmd.name, cmd.summary);
    sub->footer(kExitCodes);
    if (std::string(cmd.name) == "check")
      sub->add_option("model", opts.model_file, "PRISM model file")->required();
    else if (std::string(cmd.name) == "import") {
      sub->add_option("format", opts.import_kind, "the map's format: rmf (Open-RMF)")->required();
      sub->add_option("map", opts.map_file, "the building map (.building.yaml)")->required();
    } else if (std::string(cmd.name) == "report" || std::string(cmd.name) == "sweep-merge")
      sub->add_option("dirs", opts.dirs, "output folders")->required();
    else
      sub->add_option("scenario", opts.scenario_file, "scenario YAML file")->required();
    add_options(*sub, cmd.name, opts);
    sub->callback([&chosen, &cmd] { chosen = &cmd; });
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    const std::string command = argc > 1 && argv[1][0] != '-' ? argv[1] : "";
    std::cerr << "recur: error: " << explain_parse_error(e, command) << "\n";
    return 2;
  }
  if (!(opts.timeout >= 0)) {  // the option table refuses these already
    std::cerr << "recur: error: --timeout must be positive\n";
    return 2;
  }
  // A timeout of more than a century is no limit (sleep_for would overflow on 9e18 s).
  if (opts.timeout > kNoTimeout) opts.timeout = 0;
  if (opts.timeout > 0) start_watchdog(opts.timeout);
  try {
    return chosen->run(opts);
  } catch (const Error& e) {
    std::cerr << e.what();
    std::string w = e.what();
    if (w.empty() || w.back() != '\n') std::cerr << "\n";
    return exit_code(e.kind());
  } catch (const std::bad_alloc&) {
    std::cerr << "recur: out of memory; use --memory-limit or --max-states to stop earlier\n";
    return 4;
  } catch (const std::exception& e) {
    std::cerr << "recur: internal error: " << e.what() << " (this is a bug: please report)\n";
    return 70;
  }
}

}  // namespace recur::cli
