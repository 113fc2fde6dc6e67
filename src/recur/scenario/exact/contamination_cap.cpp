#include "recur/scenario/exact/contamination_cap.h"

#include <algorithm>

#include "recur/base/error.h"

namespace recur::scenario {

namespace {

[[noreturn]] void bad(const std::string& text, const std::string& why) {
  throw Error::usage("error: --max-contamination " + text + ": " + why +
                     " (a whole number of contamination units, e.g. 4, or a share of each "
                     "room's threshold, e.g. 80%)");
}

// Whole digits only, at most 12 of them (no overflow below).
bool digits(const std::string& s) {
  return !s.empty() && s.size() <= 12 && s.find_first_not_of("0123456789") == std::string::npos;
}

}  // namespace

ContaminationCap parse_contamination_cap(const std::string& text) {
  ContaminationCap cap;
  cap.text = text;
  if (text.empty()) bad(text, "empty");
  if (text.back() != '%') {
    if (!digits(text)) bad(text, "not a whole number >= 0 nor a percentage");
    cap.absolute = std::stoll(text);
    return cap;
  }
  // A percentage with up to two decimals, read exactly as basis points.
  const std::string number = text.substr(0, text.size() - 1);
  const size_t dot = number.find('.');
  const std::string whole = number.substr(0, dot);
  const std::string frac = dot == std::string::npos ? "" : number.substr(dot + 1);
  if (!digits(whole) || whole.size() > 3 || (dot != std::string::npos && !digits(frac)) ||
      frac.size() > 2)
    bad(text, "not a percentage with at most two decimals");
  cap.share = true;
  cap.basis_points = std::stoll(whole) * 100 +
                     (frac.empty() ? 0 : std::stoll(frac + std::string(2 - frac.size(), '0')));
  if (cap.basis_points <= 0 || cap.basis_points > 10000)
    bad(text, "a share must be more than 0% and at most 100%");
  return cap;
}

int64_t cap_of_room(const ContaminationCap& cap, int64_t threshold) {
  return cap.share ? threshold * cap.basis_points / 10000 : cap.absolute;
}

PlanProblem with_contamination_cap(const PlanProblem& problem, const ContaminationCap& cap) {
  PlanProblem out = problem;
  for (PlanRoom& r : out.rooms) {
    const int64_t c = cap_of_room(cap, r.threshold);
    if (r.omega && *r.omega > c)
      throw Error::input("error: --max-contamination " + cap.text + ": room " +
                         problem.places[static_cast<size_t>(r.place)].name +
                         " starts at its omega " + std::to_string(*r.omega) + ", above its cap " +
                         std::to_string(c));
    r.threshold = static_cast<int>(std::min<int64_t>(r.threshold, c + 1));
  }
  return out;
}

}  // namespace recur::scenario
