#include "recur/scenario/yaml_location.h"

#include <yaml-cpp/depthguard.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdlib>

#include "recur/base/edit_distance.h"

namespace recur::scenario {

YamlLocator::YamlLocator(const std::string& text) : size_(static_cast<uint32_t>(text.size())) {
  line_starts_.push_back(0);
  for (uint32_t i = 0; i < text.size(); ++i)
    if (text[i] == '\n') line_starts_.push_back(i + 1);
}

SourceRange YamlLocator::at_mark(const YAML::Mark& m) const {
  if (m.is_null() || m.line < 0) return {0, 0};
  const size_t line = std::min<size_t>(static_cast<size_t>(m.line), line_starts_.size() - 1);
  uint32_t off = line_starts_[line] + static_cast<uint32_t>(std::max(m.column, 0));
  off = std::min<uint32_t>(off, size_);
  return {off, off + 1};
}

std::optional<YAML::Node> load_yaml(const std::string& text, const YamlLocator& at,
                                    Diagnostics& diag) {
  try {
    return YAML::Load(text);
  } catch (const YAML::DeepRecursion& e) {
    // yaml-cpp's own message for this is "bad file".
    diag.error(at.at_mark(e.mark), "YAML syntax: lists and maps nested too deeply");
  } catch (const YAML::ParserException& e) {
    diag.error(at.at_mark(e.mark), "YAML syntax: " + e.msg);
  } catch (const YAML::Exception& e) {
    diag.error(at.at_mark(e.mark), "YAML: " + e.msg);
  }
  return std::nullopt;
}

YamlFields known_fields(const YAML::Node& map, const std::vector<std::string>& allowed,
                        const std::string& where, const NodeLocator& at, Diagnostics& diag) {
  YamlFields out;
  for (auto it = map.begin(); it != map.end(); ++it) {
    const YAML::Node k = it->first;
    if (!k.IsScalar()) {
      diag.error(at(k), "keys " + where + " must be plain names");
      continue;
    }
    const std::string& key = k.Scalar();
    if (std::find(allowed.begin(), allowed.end(), key) == allowed.end()) {
      diag.error(at(k), "unknown key " + quote(key) + " " + where +
                            (diag.full() ? std::string() : did_you_mean(key, allowed)));
      continue;
    }
    if (out.count(key)) {
      diag.error(at(k), "duplicate key " + quote(key) + " " + where);
      continue;
    }
    out.emplace(key, std::make_pair(k, YAML::Node(it->second)));
  }
  return out;
}

std::optional<int64_t> scalar_integer(const YAML::Node& n) {
  if (!n.IsScalar()) return std::nullopt;
  const std::string& s = n.Scalar();
  int64_t v = 0;
  auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec == std::errc() && p == s.data() + s.size() && !s.empty()) return v;
  return std::nullopt;
}

std::optional<double> scalar_number(const YAML::Node& n) {
  if (!n.IsScalar() || n.Scalar().empty()) return std::nullopt;
  const std::string& s = n.Scalar();
  char* end = nullptr;
  const double v = std::strtod(s.c_str(), &end);
  if (end == s.c_str() + s.size() && std::isfinite(v)) return v;
  return std::nullopt;
}

std::string quote(const std::string& s) { return "\"" + s + "\""; }

std::string shown(const YAML::Node& n) {
  if (n.IsScalar()) return quote(n.Scalar());
  if (n.IsSequence()) return "a list";
  if (n.IsMap()) return "a map";
  return "nothing";
}

}  // namespace recur::scenario
