#include "recur/report/check_results.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <limits>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>

#include "recur/base/error.h"
#include "recur/report/tools.h"

namespace recur::report {

namespace {

using nlohmann::json;

// A number of the document: JSON numbers, and "Infinity", "-Infinity", "NaN" as recur check
// writes non-finite values.
double number_of(const json& x) {
  if (x.is_number()) return x.get<double>();
  const std::string s = x.get<std::string>();
  if (s == "Infinity") return std::numeric_limits<double>::infinity();
  if (s == "-Infinity") return -std::numeric_limits<double>::infinity();
  if (s == "NaN") return std::numeric_limits<double>::quiet_NaN();
  throw std::invalid_argument("not a number: \"" + s + "\"");
}

std::string text_of(const json& x) {
  if (x.is_string()) return x.get<std::string>();
  if (x.is_boolean()) return x.get<bool>() ? "true" : "false";
  if (x.is_null()) return "";
  if (x.is_number_float()) {  // as recur check prints it: 0, not JSON's 0.0
    char buf[64];
    const auto res = std::to_chars(buf, buf + sizeof buf, x.get<double>());
    return {buf, res.ptr};
  }
  return x.dump();
}

// "N=3,p=0.5" of a result's "constants" object, in its order.
std::string constants_text(const json& r) {
  if (!r.contains("constants")) return "";
  std::string out;
  for (const auto& [k, v] : r.at("constants").items())
    out += (out.empty() ? "" : ",") + k + "=" + text_of(v);
  return out;
}

// The value column: the result as recur check prints it, with its error bound.
std::string result_text(const json& r) {
  if (r.contains("error")) {
    std::string e = r.at("error").get<std::string>();
    return "error: " + e.substr(0, e.find('\n'));
  }
  const std::string note = r.contains("note") ? " (" + r.at("note").get<std::string>() + ")" : "";
  if (r.contains("pareto"))
    return "Pareto curve, " + std::to_string(r.at("pareto").size()) + " points" + note;
  const json& v = r.at("value");
  std::string out;
  if (v.is_object())
    out = "[" + text_of(v.at("lower")) + ", " + text_of(v.at("upper")) + "]";
  else
    out = text_of(v);
  if (r.contains("error_bound") && !r.at("error_bound").is_null())
    out += " (+/- " + text_of(r.at("error_bound")) + ")";
  return out + note;
}

}  // namespace

CheckView read_check_results(const std::string& path, const std::string& text) {
  const json j = json::parse(text, nullptr, false);
  if (j.is_discarded() || !j.is_object() || j.value("command", std::string()) != "check")
    throw Error::input(path + ": error: not a results document of recur check --out");
  CheckView v;
  try {
    v.facts.emplace_back("model", j.value("model_file", std::string()));
    if (j.contains("props_file"))
      v.facts.emplace_back("properties", j.at("props_file").get<std::string>());
    if (j.contains("model")) {
      const json& m = j.at("model");
      v.facts.emplace_back("type", m.at("type").get<std::string>());
      v.facts.emplace_back("states", text_of(m.at("states")));
      v.facts.emplace_back("transitions", text_of(m.at("transitions")));
    } else if (j.contains("runs")) {
      v.facts.emplace_back("runs", std::to_string(j.at("runs").size()) + " (--const ranges)");
    }
    const json& results = j.at("results");
    for (size_t k = 0; k < results.size(); ++k) {
      const json& r = results[k];
      CheckResultRow row{r.at("property").get<std::string>(), constants_text(r), result_text(r)};
      v.results.push_back(row);
      if (!r.contains("pareto")) continue;
      ParetoCurveView c;
      c.property = row.property;
      c.constants = row.constants;
      c.index = k + 1;
      const json& axes = r.at("pareto_objectives");
      c.axes = {axes.at(0).get<std::string>(), axes.at(1).get<std::string>()};
      for (const auto& pt : r.at("pareto")) {
        if (pt.size() != 2) throw std::invalid_argument("a Pareto point without 2 values");
        c.points.push_back({number_of(pt[0]), number_of(pt[1])});
      }
      std::sort(c.points.begin(), c.points.end());
      v.curves.push_back(std::move(c));
    }
  } catch (const json::exception& e) {
    throw Error::input(path + ": error: malformed results of recur check: " + e.what());
  } catch (const std::invalid_argument& e) {
    throw Error::input(path + ": error: malformed results of recur check: " + e.what());
  }
  return v;
}

std::string check_results_html(const CheckView& v) {
  bool any_constants = false;
  for (const auto& r : v.results) any_constants = any_constants || !r.constants.empty();
  std::ostringstream o;
  o << "<table class=\"results\"><thead><tr><th>property</th>"
    << (any_constants ? "<th>constants</th>" : "") << "<th>result</th></tr></thead><tbody>\n";
  for (const auto& r : v.results) {
    const bool failed = r.result.rfind("error: ", 0) == 0;
    o << "<tr" << (failed ? " class=\"fail\"" : "") << "><td><code>" << html_escape(r.property)
      << "</code></td>";
    if (any_constants) o << "<td>" << html_escape(r.constants) << "</td>";
    o << "<td>" << html_escape(r.result) << "</td></tr>\n";
  }
  o << "</tbody></table>\n";
  return o.str();
}

}  // namespace recur::report
