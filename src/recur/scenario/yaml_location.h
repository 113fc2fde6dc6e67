#pragma once
// What every YAML reader of recur shares (the scenario and its disturbances, the replanning
// state, Open-RMF building maps): yaml-cpp's marks as positions in the file, YAML syntax
// errors as located diagnostics, and the scalar checks whose messages each reader words
// in its own terms.
#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "recur/base/source.h"

namespace recur::scenario {

/// Turns yaml-cpp's marks (0-based line and column) into positions of the file's text.
class YamlLocator {
 public:
  explicit YamlLocator(const std::string& text);
  /// The one character at `m`, clamped to the text; {0, 0} (the file) for a null mark.
  SourceRange at_mark(const YAML::Mark& m) const;
  /// Where yaml-cpp marks `n`. An empty value ("key:" and nothing after it) is marked at the
  /// next token, often on a later line; readers that care locate such values at their key.
  SourceRange at(const YAML::Node& n) const { return at_mark(n.Mark()); }

 private:
  std::vector<uint32_t> line_starts_;
  uint32_t size_ = 0;
};

/// The first document of `text` as yaml-cpp reads it; nullopt after adding a located error
/// ("YAML syntax: ...", "YAML: ...") to `diag` when it is not YAML.
std::optional<YAML::Node> load_yaml(const std::string& text, const YamlLocator& at,
                                    Diagnostics& diag);

/// Where a reader locates a node: YamlLocator::at, or the scenario reader's, which places
/// empty values at their key.
using NodeLocator = std::function<SourceRange(const YAML::Node&)>;

/// A map's known keys, each with its (key node, value node).
using YamlFields = std::map<std::string, std::pair<YAML::Node, YAML::Node>>;

/// The entries of `map` whose keys are in `allowed`. Keys that are not plain names, unknown
/// keys (with a did-you-mean until `diag` is full) and repeated keys are errors at the key,
/// their messages ending in `where` ("in time"), and are left out.
YamlFields known_fields(const YAML::Node& map, const std::vector<std::string>& allowed,
                        const std::string& where, const NodeLocator& at, Diagnostics& diag);

/// The value of a scalar that is a whole decimal integer (with an optional minus sign and
/// nothing else, as std::from_chars reads it), else nullopt.
std::optional<int64_t> scalar_integer(const YAML::Node& n);

/// The value of a non-empty scalar that std::strtod reads whole as a finite number, else
/// nullopt.
std::optional<double> scalar_number(const YAML::Node& n);

/// `s` in double quotes, as messages show names and values.
std::string quote(const std::string& s);

/// How a message shows a node it refuses: a scalar quoted, else "a list", "a map", "nothing".
std::string shown(const YAML::Node& n);

}  // namespace recur::scenario
