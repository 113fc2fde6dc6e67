// Generation of M, M' and M^sigma as PRISM text. The layout follows the case-study models
// (../shared/case-study/): constants, the error_or_final formula, modules cleaners,
// contamination and time, then reward structures and labels. Joint actions are enumerated in
// lexicographic order of the robots' target places, skipping those where two robots end in
// one place; the guard of each lists, per robot, the places it may come from, and excludes
// two robots swapping places through one door.
#include "recur/scenario/generate.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <functional>
#include <limits>

#include "recur/base/error.h"
#include "recur/scenario/format_number.h"

namespace recur::scenario {

namespace {

enum class Kind { M, MPrime, MSigma };

std::string num(int64_t v) { return std::to_string(v); }

// Per-robot constant names: no suffix for one robot (as in the case study), else 1-based.
struct Names {
  const Scenario& s;
  bool single() const { return s.robots.size() == 1; }
  std::string suffix(uint32_t r) const { return single() ? "" : num(r + 1); }
  std::string x(uint32_t r) const { return "x" + suffix(r); }
  std::string c(uint32_t r) const { return "c" + suffix(r); }
  std::string maxcharge(uint32_t r) const { return "maxcharge" + suffix(r); }
  std::string chargerate(uint32_t r) const { return "chargerate" + suffix(r); }
  std::string dischargerate(uint32_t r) const { return "dischargerate" + suffix(r); }
  std::string chgthres(uint32_t r) const { return "chgthres" + suffix(r); }
  std::string start(uint32_t r) const { return "start" + num(r + 1); }
};

// Every joint move: one target place per robot, pairwise distinct, lexicographic.
std::vector<std::vector<PlaceId>> joint_targets(const Scenario& s) {
  std::vector<std::vector<PlaceId>> out;
  const uint32_t k = static_cast<uint32_t>(s.robots.size());
  const uint32_t n = static_cast<uint32_t>(s.places.size());
  std::vector<PlaceId> cur(k, 0);
  std::function<void(uint32_t)> rec = [&](uint32_t i) {
    if (i == k) {
      out.push_back(cur);
      return;
    }
    for (PlaceId p = 0; p < n; ++p) {
      if (std::find(cur.begin(), cur.begin() + i, p) != cur.begin() + i) continue;
      cur[i] = p;
      rec(i + 1);
    }
  };
  rec(0);
  return out;
}

std::string a_lot_decl(double v) {
  // The range test comes first: casting a double beyond int64 (a_lot: 1e300) is UB.
  if (v >= 0.0 && v <= 2147483647.0 && v == std::trunc(v))
    return "const int a_lot = " + format_number(v) + ";";
  return "const double a_lot = " + format_number(v) + ";";
}

class Writer {
 public:
  Writer(const Scenario& s, Kind kind, const Omega& init, const Omega& bound,
         const Schedule* schedule, size_t max_bytes)
      : s_(s),
        n_{s},
        kind_(kind),
        init_(init),
        bound_(bound),
        schedule_(schedule),
        max_bytes_(max_bytes) {
    if (kind == Kind::MSigma) {
      // Only the joint actions the schedule takes: an action without a time command would
      // fire without advancing time.
      for (uint32_t t = 0; t < schedule->steps(); ++t) {
        const auto& tg = schedule->place[t + 1];
        auto it = std::find(actions_.begin(), actions_.end(), tg);
        if (it == actions_.end()) {
          actions_.push_back(tg);
          steps_.push_back({t});
        } else {
          steps_[static_cast<size_t>(it - actions_.begin())].push_back(t);
        }
      }
      // Keep M's (lexicographic) order.
      std::vector<size_t> order(actions_.size());
      for (size_t i = 0; i < order.size(); ++i) order[i] = i;
      std::sort(order.begin(), order.end(),
                [&](size_t a, size_t b) { return actions_[a] < actions_[b]; });
      std::vector<std::vector<PlaceId>> a2;
      std::vector<std::vector<uint32_t>> s2;
      for (size_t i : order) {
        a2.push_back(actions_[i]);
        s2.push_back(steps_[i]);
      }
      actions_ = std::move(a2);
      steps_ = std::move(s2);
    } else {
      // Every joint move is an action with at least one line: count them before making them
      // (eight robots in a big building have billions).
      const double k = static_cast<double>(s.robots.size());
      double count = 1;
      for (size_t i = 0; i < s.robots.size(); ++i)
        count *= std::max(0.0, static_cast<double>(s.places.size()) - static_cast<double>(i));
      if (max_bytes_ > 0 && count * (32 + 8 * k) > static_cast<double>(max_bytes_))
        over_limit("its " + format_number(count) + " joint actions");
      actions_ = joint_targets(s);
    }
    for (const auto& a : actions_) names_.push_back(action_name(a));
  }

  std::string model();

 private:
  void line(const std::string& l) {
    if (max_bytes_ > 0 && out_.size() + l.size() + 1 > max_bytes_) over_limit("its text");
    out_ += l + "\n";
  }
  [[noreturn]] void over_limit(const std::string& what) const {
    const char* model = kind_ == Kind::M ? "M" : kind_ == Kind::MPrime ? "M'" : "M^sigma";
    throw Error::limit("limit reached: the PRISM model " + std::string(model) +
                       " of this scenario (" + what + ") would take more than " +
                       std::to_string(max_bytes_ >> 20) +
                       " MB (--memory-limit; the default is 80% of the memory)");
  }
  void header();
  void constants();
  void cleaners();
  void contamination();
  void time_module();
  void rewards();
  std::vector<std::string> penalty_items();
  std::vector<std::string> energy_items();
  std::vector<std::string> utilisation_items();

  std::string guard(const std::vector<PlaceId>& tg) const;
  std::string place_name(PlaceId p) const { return s_.places[p].name; }
  std::string move_comment(const std::vector<PlaceId>& tg) const {
    std::string c;
    for (uint32_t r = 0; r < tg.size(); ++r) {
      if (r) c += ", ";
      c += s_.robots[r].name + (s_.is_charger(tg[r]) ? " charges on " : " cleans ") +
           place_name(tg[r]);
    }
    return c;
  }

  const Scenario& s_;
  Names n_;
  Kind kind_;
  const Omega& init_;
  const Omega& bound_;
  const Schedule* schedule_;
  std::vector<std::vector<PlaceId>> actions_;
  std::vector<std::vector<uint32_t>> steps_;  // MSigma: the steps each action fires at
  std::vector<std::string> names_;
  std::string out_;
  size_t max_bytes_ = 0;
};

std::string Writer::model() {
  header();
  line(kind_ == Kind::M ? "pomdp" : "mdp");
  line("");
  if (kind_ == Kind::M) {
    line("observables");
    std::string obs = "  t";
    for (uint32_t r = 0; r < s_.robots.size(); ++r) obs += ", " + n_.x(r);
    for (uint32_t r = 0; r < s_.robots.size(); ++r) obs += ", " + n_.c(r);
    line(obs);
    line("endobservables");
    line("");
  }
  constants();
  line("");
  std::string f = "formula error_or_final = (";
  for (uint32_t r = 0; r < s_.robots.size(); ++r) f += n_.c(r) + "=0 | ";
  line(f + "!(t<T));");
  line("");
  cleaners();
  line("");
  contamination();
  line("");
  time_module();
  line("");
  rewards();
  line("");
  for (uint32_t r = 0; r < s_.robots.size(); ++r)
    line("label \"home" + num(r + 1) + "\" = " + n_.x(r) + "=" + n_.start(r) + ";");
  return out_;
}

void Writer::header() {
  const char* what = kind_ == Kind::M        ? "M, the POMDP for synthesis"
                     : kind_ == Kind::MPrime ? "M', M with integer contamination counters"
                                             : "M^sigma, M' under one schedule";
  line("// " + std::string(what) + ", generated by recur from scenario" +
       (s_.name.empty() ? std::string() : " \"" + s_.name + "\""));
  std::string places = "// places: ";
  for (PlaceId p = 0; p < s_.places.size(); ++p)
    places += (p ? ", " : "") + place_name(p) + "=" + num(p);
  line(places);
  std::string doors = "// doors: ";
  for (size_t i = 0; i < s_.doors.size(); ++i)
    doors += (i ? ", " : "") + place_name(s_.doors[i].a) + "-" + place_name(s_.doors[i].b);
  if (s_.doors.empty()) doors += "none";
  line(doors);
  line("// one step = " + num(s_.time.step_minutes) + " min from " +
       clock_text(s_.time.start_minute) + ", T = " + num(s_.period()) + " steps");
  if (kind_ == Kind::MSigma) {
    std::string sched = "// schedule:";
    for (uint32_t t = 0; t < schedule_->place.size(); ++t) {
      sched += " t" + num(t) + ":";
      for (uint32_t r = 0; r < s_.robots.size(); ++r)
        sched += (r ? "/" : "") + place_name(schedule_->place[t][r]);
    }
    line(sched);
    line(
        "// initial state: the worst state of omega (robots at their omega charge, rooms at "
        "their omega contamination)");
  }
}

void Writer::constants() {
  line("const int T = " + num(s_.period()) + ";");
  for (uint32_t r = 0; r < s_.robots.size(); ++r) {
    const Robot& b = s_.robots[r];
    const std::string who = n_.single() ? "" : " // " + b.name;
    line("const int " + n_.maxcharge(r) + " = " + num(b.capacity) + ";" + who);
    line("const int " + n_.chargerate(r) + " = " + num(b.charge) + ";" + who);
    line("const int " + n_.dischargerate(r) + " = " + num(b.discharge) + ";" + who);
    line("const int " + n_.chgthres(r) + " = " + num(bound_.robot_charge[r]) +
         "; // omega charge threshold of " + b.name);
  }
  for (uint32_t r = 0; r < s_.robots.size(); ++r)
    line("const int " + n_.start(r) + " = " + num(s_.robots[r].start) + "; // " +
         s_.robots[r].name + " starts on " + place_name(s_.robots[r].start));
  line(a_lot_decl(s_.synthesis.a_lot));
  if (kind_ == Kind::M) {
    line("const double a_bit = " + format_number(s_.synthesis.a_bit) + ";");
    for (uint32_t i = 0; i < s_.rooms.size(); ++i)
      line("const double pr" + num(i + 1) + " = " + format_number(s_.rooms[i].pr) + "; // " +
           s_.rooms[i].name);
  } else {
    for (uint32_t i = 0; i < s_.rooms.size(); ++i)
      line("const int thr" + num(i + 1) + " = " + num(s_.rooms[i].threshold) + "; const int rate" +
           num(i + 1) + " = " + num(s_.rooms[i].rate) + "; // " + s_.rooms[i].name);
  }
}

std::string Writer::guard(const std::vector<PlaceId>& tg) const {
  std::string g;
  for (uint32_t r = 0; r < tg.size(); ++r) {
    if (r) g += " & ";
    g += "(";
    auto from = s_.moves_from(tg[r]);
    for (size_t i = 0; i < from.size(); ++i) g += (i ? "|" : "") + n_.x(r) + "=" + num(from[i]);
    g += ")";
  }
  // Two robots never swap places through one door.
  for (uint32_t i = 0; i < tg.size(); ++i)
    for (uint32_t j = i + 1; j < tg.size(); ++j)
      if (s_.adjacent(tg[i], tg[j]))
        g += " & !(" + n_.x(i) + "=" + num(tg[j]) + " & " + n_.x(j) + "=" + num(tg[i]) + ")";
  return g;
}

void Writer::cleaners() {
  line("module cleaners");
  const std::string top = num(static_cast<int64_t>(s_.places.size()) - 1);
  for (uint32_t r = 0; r < s_.robots.size(); ++r)
    line("  " + n_.x(r) + " : [0.." + top + "] init " + n_.start(r) + "; // position of " +
         s_.robots[r].name);
  for (uint32_t r = 0; r < s_.robots.size(); ++r)
    line("  " + n_.c(r) + " : [0.." + n_.maxcharge(r) + "] init " + num(init_.robot_charge[r]) +
         "; // battery of " + s_.robots[r].name);
  for (size_t a = 0; a < actions_.size(); ++a) {
    const auto& tg = actions_[a];
    std::string u;
    for (uint32_t r = 0; r < tg.size(); ++r) {
      if (r) u += " & ";
      const std::string c = n_.c(r);
      u += "(" + n_.x(r) + "'=" + num(tg[r]) + ") & (" + c + "'=" +
           (s_.is_charger(tg[r]) ? "min(" + c + "+" + n_.chargerate(r) + "," + n_.maxcharge(r) + ")"
                                 : "max(" + c + "-" + n_.dischargerate(r) + ",0)") +
           ")";
    }
    line("  [" + names_[a] + "] " + guard(tg) + " -> " + u + "; // " + move_comment(tg));
  }
  line("endmodule");
}

void Writer::contamination() {
  line("module contamination");
  const uint32_t m = static_cast<uint32_t>(s_.rooms.size());
  for (uint32_t i = 0; i < m; ++i) {
    const std::string d = contamination_var(i);
    if (kind_ == Kind::M)
      line("  " + d + " : bool init false; // contamination flag of " + s_.rooms[i].name);
    else
      line("  " + d + " : [0..thr" + num(i + 1) + "] init " + num(init_.room_contamination[i]) +
           "; // contamination of " + s_.rooms[i].name);
  }
  for (size_t a = 0; a < actions_.size(); ++a) {
    const auto& tg = actions_[a];
    std::vector<bool> cleaned(m, false);
    for (PlaceId p : tg)
      if (!s_.is_charger(p)) cleaned[s_.places[p].index] = true;
    std::string body;
    if (kind_ == Kind::M) {
      // The paper's sequential flags: the cleaned rooms' flags are reset, and with probability
      // pr_j exactly one other room's flag is set.
      std::string reset;
      std::vector<uint32_t> others;
      for (uint32_t i = 0; i < m; ++i) {
        if (cleaned[i])
          reset +=
              (reset.empty() ? "" : " & ") + std::string("(") + contamination_var(i) + "'=false)";
        else
          others.push_back(i);
      }
      if (others.empty()) {
        body = reset;
      } else {
        std::string sum;
        for (size_t j = 0; j < others.size(); ++j)
          sum += (j ? "+" : "") + ("pr" + num(others[j] + 1));
        // The remainder as PRISM evaluates it, in doubles from the left: pr values that add up
        // to exactly 1 in decimal can leave -1.1e-16, not a probability. Only then (the sum is
        // 1 within rounding; generate_m refuses more) is it clamped, so that every other model
        // keeps the paper's text.
        double acc = 0;
        for (uint32_t i : others) acc += s_.rooms[i].pr;
        const std::string rest = "1-(" + sum + ")";
        body = (1.0 - acc < 1e-12 ? "max(0, " + rest + ")" : "(" + rest + ")") + ": " +
               (reset.empty() ? "true" : reset);
        for (uint32_t i : others)
          body += " + pr" + num(i + 1) + ": " + (reset.empty() ? "" : reset + " & ") + "(" +
                  contamination_var(i) + "'=true)";
      }
    } else {
      for (uint32_t i = 0; i < m; ++i) {
        const std::string d = contamination_var(i), k = num(i + 1);
        body += (i ? " & " : "") + std::string("(") + d +
                "'=" + (cleaned[i] ? "0" : "min(" + d + "+rate" + k + ",thr" + k + ")") + ")";
      }
    }
    line("  [" + names_[a] + "] true -> " + body + ";");
  }
  line("endmodule");
}

void Writer::time_module() {
  line("module time");
  line("  t : [0..T] init 0;");
  for (size_t a = 0; a < actions_.size(); ++a) {
    std::string g = "!error_or_final";
    if (kind_ == Kind::MSigma) {
      g += " & (";
      for (size_t i = 0; i < steps_[a].size(); ++i)
        g += (i ? "|" : "") + ("t=" + num(steps_[a][i]));
      g += ")";
    }
    line("  [" + names_[a] + "] " + g + " -> (t'=min(t+1,T));");
  }
  line("  [fin] error_or_final -> (t'=min(t+1,T)); // finish cycle");
  line("endmodule");
}

std::vector<std::string> Writer::penalty_items() {
  std::vector<std::string> items;
  for (uint32_t r = 0; r < s_.robots.size(); ++r)
    items.push_back(n_.c(r) + "=0: a_lot; // BC: " + s_.robots[r].name + "'s battery is empty");
  // FR and omegaR on the transitions into t=T: PRISM's R[F t=T] collects no state reward in
  // t=T states, so a penalty there would never count (docs/recurrence-penalty.md).
  for (size_t a = 0; a < actions_.size(); ++a) {
    const auto& tg = actions_[a];
    for (uint32_t r = 0; r < tg.size(); ++r) {
      const Robot& b = s_.robots[r];
      if (tg[r] == b.start)
        items.push_back("[" + names_[a] + "] t=T-1 & min(" + n_.c(r) + "+" + n_.chargerate(r) +
                        "," + n_.maxcharge(r) + ")<" + n_.chgthres(r) +
                        ": a_lot; // omegaR: " + b.name + " ends below " + n_.chgthres(r));
      else
        items.push_back("[" + names_[a] + "] t=T-1: a_lot; // FR: " + b.name + " ends away from " +
                        place_name(b.start));
    }
  }
  for (uint32_t i = 0; i < s_.rooms.size(); ++i)
    items.push_back(contamination_var(i) + "=true: a_bit; // " + s_.rooms[i].name + " flag set");
  return items;
}

std::vector<std::string> Writer::energy_items() {
  std::vector<std::string> items;
  for (uint32_t r = 0; r < s_.robots.size(); ++r)
    items.push_back("t<T: " + n_.maxcharge(r) + "-" + n_.c(r) + ";" +
                    (n_.single() ? "" : " // " + s_.robots[r].name));
  return items;
}

std::vector<std::string> Writer::utilisation_items() {
  std::vector<std::string> items;
  for (uint32_t i = 0; i < s_.rooms.size(); ++i) {
    const auto& b = s_.rooms[i].blocked_steps;
    for (size_t j = 0; j < b.size();) {
      size_t k = j;
      while (k + 1 < b.size() && b[k + 1] == b[k] + 1) ++k;
      const int64_t from = s_.time.start_minute + b[j] * s_.time.step_minutes;
      const int64_t to = s_.time.start_minute + (b[k] + 1) * s_.time.step_minutes;
      for (uint32_t r = 0; r < s_.robots.size(); ++r)
        items.push_back(n_.x(r) + "=" + num(s_.rooms[i].place) + " & t>=" + num(b[j]) + " & t<" +
                        num(b[k] + 1) + ": a_lot; // " + s_.rooms[i].name + " in use " +
                        clock_text(from) + "-" + clock_text(to));
      j = k + 1;
    }
  }
  return items;
}

void Writer::rewards() {
  auto structure = [&](const std::string& name, const std::vector<std::string>& items) {
    line("rewards \"" + name + "\"");
    for (const auto& i : items) line("  " + i);
    line("endrewards");
  };
  auto energy = energy_items();
  if (kind_ != Kind::M) {
    structure("energy_consumption", energy);
    return;
  }
  auto pen = penalty_items();
  auto util = utilisation_items();
  structure("penalties", pen);
  line("");
  structure("energy_consumption", energy);
  line("");
  structure("utilisation", util);
  line("");
  // PRISM cannot sum reward structures in a query, so the objective is their union.
  std::vector<std::string> all = pen;
  all.insert(all.end(), energy.begin(), energy.end());
  all.insert(all.end(), util.begin(), util.end());
  structure("combined", all);
}

// Table 2 as properties, aggregate and per subject.
std::string requirement_props(const Scenario& s, const Omega& bound, bool per_subject) {
  Names n{s};
  std::string out;
  const uint32_t k = static_cast<uint32_t>(s.robots.size());
  const uint32_t m = static_cast<uint32_t>(s.rooms.size());
  auto fr = [&](uint32_t r) {
    return "P>=1 [ F (t=T & " + n.x(r) + "=" + num(s.robots[r].start) + ") ]";
  };
  auto wr = [&](uint32_t r) {
    return "P<=0 [ F (t=T & " + n.c(r) + "<" + num(bound.robot_charge[r]) + ") ]";
  };
  auto wc = [&](uint32_t i) {
    return "P<=0 [ F (t=T & " + contamination_var(i) + ">" + num(bound.room_contamination[i]) +
           ") ]";
  };
  auto bc = [&](uint32_t r) { return "P<=0 [ F " + n.c(r) + "=0 ]"; };
  auto ct = [&](uint32_t i) {
    return "P<=0 [ F " + contamination_var(i) + ">=" + num(s.rooms[i].threshold) + " ]";
  };
  auto ut = [&](uint32_t i) -> std::string {
    const auto& b = s.rooms[i].blocked_steps;
    if (b.empty()) return "true";
    std::string who, when;
    for (uint32_t r = 0; r < k; ++r) who += (r ? "|" : "") + n.x(r) + "=" + num(s.rooms[i].place);
    for (size_t j = 0; j < b.size(); ++j) when += (j ? "|" : "") + ("t=" + num(b[j]));
    return "P<=0 [ F ((" + who + ") & (" + when + ")) ]";
  };
  auto conj = [](uint32_t count, const std::function<std::string(uint32_t)>& f) {
    std::string c;
    for (uint32_t i = 0; i < count; ++i) {
      std::string p = f(i);
      if (p == "true") continue;
      c += (c.empty() ? "" : " & ") + p;
    }
    return c.empty() ? std::string("true") : c;
  };
  out += "// Table 2 of the paper, checked from the initial state (the worst state of omega).\n";
  out += "// FR: every robot is finally back at its start\n\"FR\": " + conj(k, fr) + "\n";
  out +=
      "// omegaR: every robot finally has at least its omega charge\n\"omegaR\": " + conj(k, wr) +
      "\n";
  out += "// omegaC: every room finally has at most its omega contamination\n\"omegaC\": " +
         conj(m, wc) + "\n";
  out += "// BC: no battery is ever empty\n\"BC\": " + conj(k, bc) + "\n";
  out += "// CT: no room's contamination ever reaches its threshold\n\"CT\": " + conj(m, ct) + "\n";
  out += "// UT: no robot is in a room while it is in use\n\"UT\": " + conj(m, ut) + "\n";
  if (!per_subject) return out;
  out += "\n// The same, one property per robot or room.\n";
  for (uint32_t r = 0; r < k; ++r) out += "\"FR_" + s.robots[r].name + "\": " + fr(r) + "\n";
  for (uint32_t r = 0; r < k; ++r) out += "\"omegaR_" + s.robots[r].name + "\": " + wr(r) + "\n";
  for (uint32_t i = 0; i < m; ++i) out += "\"omegaC_" + s.rooms[i].name + "\": " + wc(i) + "\n";
  for (uint32_t r = 0; r < k; ++r) out += "\"BC_" + s.robots[r].name + "\": " + bc(r) + "\n";
  for (uint32_t i = 0; i < m; ++i) out += "\"CT_" + s.rooms[i].name + "\": " + ct(i) + "\n";
  for (uint32_t i = 0; i < m; ++i) out += "\"UT_" + s.rooms[i].name + "\": " + ut(i) + "\n";
  return out;
}

void check_fits(const Scenario& s, const Omega& o) {
  RECUR_REQUIRE(
      o.robot_charge.size() == s.robots.size() && o.room_contamination.size() == s.rooms.size(),
      "omega must have one value per robot and per room");
}

}  // namespace

std::string action_name(const std::vector<PlaceId>& targets) {
  std::string a = "at";
  for (size_t i = 0; i < targets.size(); ++i) a += (i ? "_" : "") + num(targets[i]);
  return a;
}

std::optional<std::vector<PlaceId>> parse_action(const Scenario& s, std::string_view name) {
  if (name.substr(0, 2) != "at") return std::nullopt;
  std::vector<PlaceId> out;
  std::string_view rest = name.substr(2);
  while (true) {
    uint32_t v = 0;
    auto [p, ec] = std::from_chars(rest.data(), rest.data() + rest.size(), v);
    if (ec != std::errc() || p == rest.data() || v >= s.places.size()) return std::nullopt;
    out.push_back(v);
    rest = rest.substr(static_cast<size_t>(p - rest.data()));
    if (rest.empty()) break;
    if (rest[0] != '_') return std::nullopt;
    rest = rest.substr(1);
  }
  if (out.size() != s.robots.size()) return std::nullopt;
  return out;
}

std::string position_var(const Scenario& s, uint32_t robot) { return Names{s}.x(robot); }
std::string charge_var(const Scenario& s, uint32_t robot) { return Names{s}.c(robot); }
std::string contamination_var(uint32_t room) { return "d" + num(room + 1); }

Omega initial_omega(const Scenario& s) {
  Omega o;
  for (const Robot& r : s.robots) o.robot_charge.push_back(r.omega.value_or(r.capacity));
  for (const Room& r : s.rooms) o.room_contamination.push_back(r.omega.value_or(0));
  return o;
}

uint64_t joint_action_count(const Scenario& s) {
  const uint64_t n = s.places.size();
  uint64_t count = 1;
  for (uint64_t i = 0; i < s.robots.size(); ++i) {
    if (i >= n) return 0;
    if (count > UINT64_MAX / (n - i)) return UINT64_MAX;
    count *= n - i;
  }
  return count;
}

bool pr_sum_exceeds_one(const std::vector<double>& prs) {
  double sum = 0;
  for (double p : prs) sum += p;
  // Each value is within half an ulp of its decimal, and each addition rounds once more.
  const double slack =
      4.0 * static_cast<double>(prs.size() + 1) * std::numeric_limits<double>::epsilon();
  return sum > 1 + slack;
}

std::optional<Diagnostic> pr_distribution_error(const Scenario& s, const std::string& who) {
  std::vector<double> prs;
  bool defaults = false;
  for (const Room& r : s.rooms) {
    prs.push_back(r.pr);
    defaults = defaults || !r.pr_given;
  }
  if (!pr_sum_exceeds_one(prs)) return std::nullopt;
  double sum = 0;
  for (double p : prs) sum += p;
  return Diagnostic{Severity::Error, s.rooms_where,
                    "the rooms' pr add up to " + format_number(sum) + ", more than 1" +
                        (defaults ? " (a room without pr has rate/threshold)" : "") + "; " + who +
                        " needs them to be a distribution (M sets at most one flag per step): "
                        "give the rooms pr values that add up to at most 1, or use the exact "
                        "method, which does not use pr"};
}

GeneratedModel generate_m(const Scenario& s, size_t max_bytes) {
  if (auto d = pr_distribution_error(s, "the POMDP M")) throw Error::input("error: " + d->message);
  Omega o = initial_omega(s);
  GeneratedModel g;
  g.prism = Writer(s, Kind::M, o, o, nullptr, max_bytes).model();
  g.props =
      "// The synthesis query (the paper's Section 3.5): PRISM cannot sum reward structures in "
      "a\n// query, so \"combined\" is the union of penalties, energy_consumption and "
      "utilisation.\nR{\"combined\"}min=? [ F t=T ]\n";
  return g;
}

GeneratedModel generate_mprime(const Scenario& s, size_t max_bytes) {
  Omega init = initial_omega(s);
  Omega bound = init;
  for (uint32_t i = 0; i < s.rooms.size(); ++i)
    bound.room_contamination[i] = s.rooms[i].omega.value_or(s.rooms[i].threshold - 1);
  GeneratedModel g;
  g.prism = Writer(s, Kind::MPrime, init, bound, nullptr, max_bytes).model();
  g.props = requirement_props(s, bound, false);
  return g;
}

GeneratedModel generate_msigma(const Scenario& s, const Schedule& schedule, const Omega& omega,
                               size_t max_bytes) {
  check_fits(s, omega);
  if (schedule.steps() != s.period())
    throw Error::usage("a schedule for M^sigma needs " + num(s.period() + 1) + " steps, not " +
                       num(schedule.place.size()));
  for (const auto& row : schedule.place)
    if (row.size() != s.robots.size())
      throw Error::usage("a schedule row must name one place per robot");
  for (uint32_t t = 0; t < s.period(); ++t) {
    const auto& a = schedule.place[t];
    const auto& b = schedule.place[t + 1];
    for (uint32_t r = 0; r < a.size(); ++r) {
      auto from = s.moves_from(b[r]);
      if (!std::binary_search(from.begin(), from.end(), a[r]))
        throw Error::usage("schedule step " + num(t) + ": " + s.robots[r].name +
                           " cannot move from " + s.places[a[r]].name + " to " +
                           s.places[b[r]].name);
      for (uint32_t q = 0; q < r; ++q)
        if (b[q] == b[r] || (a[q] == b[r] && a[r] == b[q]))
          throw Error::usage("schedule step " + num(t) + ": robots " + s.robots[q].name + " and " +
                             s.robots[r].name + " collide");
    }
  }
  GeneratedModel g;
  g.prism = Writer(s, Kind::MSigma, omega, omega, &schedule, max_bytes).model();
  g.props = requirement_props(s, omega, true) +
            "\n// Energy: the sum over steps and robots of capacity minus charge.\n"
            "\"energy\": R{\"energy_consumption\"}max=? [ F t=T ]\n";
  return g;
}

}  // namespace recur::scenario
