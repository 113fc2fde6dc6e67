#include "recur/report/infeasible.h"

#include <nlohmann/json.hpp>
#include <sstream>

#include "recur/base/error.h"
#include "recur/report/tools.h"

namespace recur::report {

std::optional<InfeasibleView> read_infeasible(const std::string& path, const std::string& text) {
  const nlohmann::json j = nlohmann::json::parse(text, nullptr, false);
  if (j.is_discarded() || !j.is_object())
    throw Error::input(path + ": error: not a JSON document (verdicts.json of recur synth)");
  try {
    const std::string verdict = j.at("verdict").get<std::string>();
    if (verdict != "infeasible" && verdict != "unknown") return std::nullopt;
    InfeasibleView v;
    v.status = verdict;
    if (j.contains("exact") && j.at("exact").is_object()) {
      const nlohmann::json& x = j.at("exact");
      v.method = x.value("method", std::string());
      v.reason = x.value("reason", std::string());
      v.omega_settings = x.value("omega_settings", std::string());
      if (x.contains("blocking")) v.blocking = x.at("blocking").get<std::vector<std::string>>();
      if (x.contains("changes")) v.changes = x.at("changes").get<std::vector<std::string>>();
    }
    return v;
  } catch (const nlohmann::json::exception& e) {
    throw Error::input(path + ": error: malformed verdicts.json: " + e.what());
  }
}

std::set<std::string> blocking_places(const scenario::Scenario& s, const InfeasibleView& v) {
  std::set<std::string> names, out;
  for (const auto& p : s.places) names.insert(p.name);
  for (const auto& b : v.blocking) {
    const size_t colon = b.find(": ");
    if (colon != std::string::npos && names.count(b.substr(0, colon)))
      out.insert(b.substr(0, colon));
  }
  return out;
}

std::string infeasible_html(const InfeasibleView& v) {
  std::ostringstream o;
  o << "<h2>No schedule</h2>\n<p class=\"fail\">"
    << (v.status == "infeasible"
            ? "No recurrent schedule exists for this scenario at its omega values"
            : "A budget ran out before any schedule was found")
    << (v.omega_settings.empty() ? "" : " (" + html_escape(v.omega_settings) + ")")
    << (v.method.empty() ? "" : "; the " + html_escape(v.method) + " method says: ")
    << html_escape(v.reason) << ".</p>\n";
  if (!v.blocking.empty()) {
    o << "<h3>What blocks every schedule</h3>\n<ul class=\"blocking\">\n";
    for (const auto& b : v.blocking) o << "<li>" << html_escape(b) << "</li>\n";
    o << "</ul>\n";
  }
  if (!v.changes.empty()) {
    o << "<h3>A schedule exists if you</h3>\n<ul class=\"changes\">\n";
    for (const auto& c : v.changes) o << "<li>" << html_escape(c) << "</li>\n";
    o << "</ul>\n";
  } else if (v.status == "infeasible") {
    o << "<p>No single change found a schedule (tried: each room's threshold, its use "
         "windows, each robot's capacity and charge rate, one robot more on a free charger).</p>\n";
  }
  return o.str();
}

}  // namespace recur::report
