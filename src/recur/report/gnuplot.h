#pragma once
// What the gnuplot pictures share (plots.cpp, pareto_curve.cpp): the script that draws a
// picture as SVG and PNG, and running it.
#include <string>

namespace recur::report {

/// A gnuplot script: a comment naming it, the data blocks `data`, then `body` once per
/// terminal, an SVG of w x h pixels into `svg` and a PNG into `png` (named relative to the
/// script's folder, where run_gnuplot runs it).
std::string two_terminals(const std::string& data, const std::string& body, int w, int h,
                          const std::string& svg, const std::string& png);

/// Runs gnuplot on the script in its folder (tools.h: run_tool_beside).
void run_gnuplot(const std::string& script_path);

}  // namespace recur::report
