#pragma once

namespace recur::cli {

/// Parses argv, runs the command, maps errors to exit codes (DESIGN.md).
int run(int argc, char** argv);

}  // namespace recur::cli
