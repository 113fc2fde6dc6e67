#pragma once
// External programs the report layer runs as subprocesses (gnuplot, Graphviz), with a clear
// error when one is missing, and the small helpers the pictures share.
#include <string>
#include <vector>

namespace recur::report {

/// True when `program` is an executable on PATH.
bool tool_available(const std::string& program);

/// Runs argv (argv[0] looked up on PATH) and waits; argv goes to the program unchanged (no
/// shell). With `dir` not empty the program runs in that folder, so that argv and the scripts
/// it reads name their files relative to it: a folder's path then never appears in a
/// gnuplot script, whose strings cannot hold every path (a line break ends a command), nor
/// as an argument a program could take for an option ("-x/..."). Throws Error{Unsupported}
/// (exit 3) naming the Debian package when the program is missing, Error{Internal} with its
/// stderr when it fails.
void run_tool(const std::vector<std::string>& argv, const std::string& debian_package,
              const std::string& dir = "");

/// Runs argv in the folder of `file` (file a path to a picture's source, as Picture::source):
/// run_tool(argv, debian_package, that folder).
void run_tool_beside(const std::string& file, const std::vector<std::string>& argv,
                     const std::string& debian_package);

/// The last component of a path ("study.svg" of "out/report/study.svg").
std::string file_name_of(const std::string& path);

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
