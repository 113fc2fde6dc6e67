#pragma once
#include "cli/options.h"
#include "recur/logic/engine_options.h"

namespace recur::cli {

/// The engine's options from the command line's (one place maps flags onto EngineOptions).
logic::EngineOptions engine_options(const CliOptions& o);

}  // namespace recur::cli
