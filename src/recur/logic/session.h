#pragma once
// The engine's front door: load a PRISM model from text and check a properties text against
// it. The CLI, the scenario pipeline and tests all go through these two calls.
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "recur/base/source.h"
#include "recur/lang/program.h"
#include "recur/logic/checker.h"
#include "recur/logic/engine_options.h"
#include "recur/logic/result.h"
#include "recur/model/build/builder.h"
#include "recur/model/model.h"

namespace recur::logic {

struct LoadedModel;

/// The exact-mode twin of a model loaded in double mode, built on first need (a threshold that
/// doubles cannot decide, check_one) and shared by the copies of the LoadedModel.
struct ExactTwin {
  std::mutex mutex;
  std::shared_ptr<const LoadedModel> model;  ///< null until built
};

struct LoadedModel {
  std::shared_ptr<const lang::CheckedProgram> program;
  model::Model model;
  model::build::BuildStats stats;
  std::vector<std::string> warnings;
  std::vector<uint32_t> discovery_order;
  lang::ConstantOverrides constants;  // the --const values used
  /// Exact mode: asked for (EngineOptions::exact) or switched on because the model has a
  /// decimal literal a double cannot hold; the rational probabilities and rewards.
  bool exact = false;
  std::shared_ptr<const model::ExactModel> exact_model;
  /// The model text, to build the exact twin from.
  std::shared_ptr<const SourceFile> source;
  std::shared_ptr<ExactTwin> exact_twin = std::make_shared<ExactTwin>();
  uint32_t states() const { return model.num_states(); }
  uint64_t transitions() const { return model.num_transitions(); }
};

/// "a=1,b=2" -> {a:1, b:2}; throws Error{Usage} when malformed.
lang::ConstantOverrides parse_constants(const std::string& text);

/// Parses, checks and builds. Throws Error{Input} with every located diagnostic for a bad
/// model, Error{Unsupported} and Error{Limit} as documented by the layers below.
LoadedModel load_model(const SourceFile& model_text, const std::string& constants,
                       const EngineOptions& opts);

/// The parsed properties of a file, with their context (constants, labels, names).
struct PropertyList {
  PropertyContext context;
  std::vector<lang::ast::Property> properties;
};

/// Parses a properties text against a loaded model. Throws Error{Input} (located).
PropertyList parse_property_list(const LoadedModel& model, const SourceFile& props_text,
                                 const std::string& constants);

/// Checks the selected properties (1-based indices; empty = all).
std::vector<PropertyResult> check_properties(const LoadedModel& model, const SourceFile& props_text,
                                             const EngineOptions& opts,
                                             const std::vector<int>& only = {});

/// Checks one parsed property. In double mode, a threshold that doubles cannot decide
/// (UndecidedThreshold) makes it check the property again in exact arithmetic on the model's
/// exact twin (DTMCs and MDPs, what exact_checker.h supports), with a warning in the result
/// saying so; when exact mode cannot check it either, the UndecidedThreshold's Error{Unsupported}
/// is rethrown with the reason.
PropertyResult check_one(const LoadedModel& model, const PropertyList& list, size_t index,
                         const EngineOptions& opts);

}  // namespace recur::logic
