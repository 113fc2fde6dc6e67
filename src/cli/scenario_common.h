#pragma once
// What the scenario commands (model, verify, synth) share: reading the scenario and the
// schedule with rendered diagnostics, engine options from the flags, atomic outputs.
#include <string>

#include "cli/options.h"
#include "recur/logic/engine_options.h"
#include "recur/scenario/scenario.h"

namespace recur::cli {

/// Reads and checks the scenario file; throws Error{Input} with every rendered diagnostic.
scenario::Scenario load_scenario(const std::string& path);

/// Reads a schedule CSV for `s`; throws Error{Input} with every rendered diagnostic.
scenario::Schedule load_schedule(const scenario::Scenario& s, const std::string& path);

/// Throws Error{Input}, located at the file's "rooms" key, when the rooms' pr add up to more
/// than 1; `who` names what needs the distribution ("the grid method").
void require_pr_distribution(const scenario::Scenario& s, const std::string& path,
                             const std::string& who);

/// Engine options from the flags; the grid resolution is the scenario's unless
/// --gridresolution gives another value than its default.
logic::EngineOptions engine_options(const CliOptions& o, const scenario::Scenario& s);

/// Creates `dir` (and its parents) when needed; throws Error{Input} when it cannot.
void make_dir(const std::string& dir);

/// Writes `dir/name` atomically.
void write_output(const std::string& dir, const std::string& name, const std::string& text);

}  // namespace recur::cli
