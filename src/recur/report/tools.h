#pragma once
// External programs the report layer runs as subprocesses (gnuplot, Graphviz), with a clear
// error when one is missing, and the small helpers the pictures share.
#include <string>
#include <vector>

namespace recur::report {

/// True when `program` is an executable on PATH.
bool tool_available(const std::string& program);

/// Runs argv (argv[0] looked up on PATH) and waits. Throws Error{Unsupported} (exit 3) naming
/// the Debian package when the program is missing, Error{Internal} with its stderr when it
/// fails.
void run_tool(const std::vector<std::string>& argv, const std::string& debian_package);

/// Base64 of bytes (for data URIs).
std::string base64(const std::string& bytes);

/// Text escaped for HTML and XML.
std::string html_escape(const std::string& text);

/// A string for a gnuplot script in single quotes ('' inside).
std::string gnuplot_quote(const std::string& text);

/// A DOT identifier or label in double quotes.
std::string dot_quote(const std::string& text);

/// Distinct colours "#rrggbb": for robots (strong) and for places (light).
std::string robot_colour(size_t i);
std::string room_colour(size_t i);
std::string charger_colour(size_t i);

}  // namespace recur::report
