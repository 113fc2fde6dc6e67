#pragma once
#include <string>
#include <vector>

namespace CLI {
class App;
}

namespace recur::cli {

struct CliOptions;

/// Declares every flag once: name, help, the commands that take it. Registers the flags of
/// `command` on `app`, bound to fields of `opts`.
void add_options(CLI::App& app, const std::string& command, CliOptions& opts);

/// All flag names.
std::vector<std::string> all_flag_names();

/// The flags `command` takes (for "did you mean").
std::vector<std::string> flag_names_of(const std::string& command);

/// The flag `command` takes for what `flag` means elsewhere ("" when there is none).
std::string flag_instead(const std::string& command, const std::string& flag);

/// The commands that take `flag` (empty when no command does).
std::vector<std::string> commands_taking(const std::string& flag);

}  // namespace recur::cli
