#include "recur/scenario/schedule.h"

#include <algorithm>
#include <charconv>
#include <cstdio>

#include "recur/base/csv.h"
#include "recur/base/edit_distance.h"

namespace recur::scenario {

namespace {

std::string quote(const std::string& s) { return "\"" + s + "\""; }

std::string trim(std::string_view v) {
  size_t a = 0, b = v.size();
  while (a < b && (v[a] == ' ' || v[a] == '\t')) ++a;
  while (b > a && (v[b - 1] == ' ' || v[b - 1] == '\t' || v[b - 1] == '\r')) --b;
  return std::string(v.substr(a, b - a));
}

}  // namespace

ScheduleReadResult read_schedule_csv(const Scenario& s, const SourceFile& file) {
  ScheduleReadResult out;
  Diagnostics& diag = out.diagnostics;
  const std::string& text = file.text;
  const uint32_t T = s.period();
  const size_t k = s.robots.size();
  constexpr PlaceId kUnset = UINT32_MAX;
  std::vector<std::vector<PlaceId>> place(T + 1, std::vector<PlaceId>(k, kUnset));
  std::vector<std::vector<uint32_t>> line_of(T + 1, std::vector<uint32_t>(k, 0));
  std::vector<std::string> robot_names, place_names;
  for (const auto& r : s.robots) robot_names.push_back(r.name);
  for (const auto& p : s.places) place_names.push_back(p.name);

  bool header_seen = false;
  uint32_t line_no = 0;
  size_t pos = 0;
  while (pos <= text.size()) {
    size_t end = text.find('\n', pos);
    if (end == std::string::npos) end = text.size();
    const uint32_t begin = static_cast<uint32_t>(pos);
    std::string_view ln(text.data() + pos, end - pos);
    ++line_no;
    pos = end + 1;
    if (trim(ln).empty() || trim(ln)[0] == '#') {
      if (end == text.size()) break;
      continue;
    }
    // Split on commas, remembering where each field starts.
    std::vector<std::pair<uint32_t, std::string>> fields;
    size_t f = 0;
    while (true) {
      size_t c = ln.find(',', f);
      size_t stop = c == std::string_view::npos ? ln.size() : c;
      size_t lead = f;
      while (lead < stop && (ln[lead] == ' ' || ln[lead] == '\t')) ++lead;
      fields.emplace_back(begin + static_cast<uint32_t>(lead), trim(ln.substr(f, stop - f)));
      if (c == std::string_view::npos) break;
      f = c + 1;
    }
    auto at = [&](size_t i) {
      uint32_t o = fields[std::min(i, fields.size() - 1)].first;
      return SourceRange{o, o + 1};
    };
    if (!header_seen) {
      header_seen = true;
      if (fields.size() == 3 && fields[0].second == "step" && fields[1].second == "robot" &&
          fields[2].second == "place")
        continue;
      diag.error(at(0), "a schedule starts with the header \"step,robot,place\"");
      return out;
    }
    if (fields.size() != 3) {
      diag.error(at(0), "a row has three fields, step,robot,place; this one has " +
                            std::to_string(fields.size()));
      continue;
    }
    const std::string& st = fields[0].second;
    uint32_t step = 0;
    auto [p, ec] = std::from_chars(st.data(), st.data() + st.size(), step);
    if (st.empty() || ec != std::errc() || p != st.data() + st.size()) {
      diag.error(at(0), "malformed step " + quote(st) + ": expected a whole number");
      continue;
    }
    if (step > T) {
      diag.error(at(0), "step " + st + " lies outside the period: steps run from 0 to T = " +
                            std::to_string(T));
      continue;
    }
    // Names as csv_text wrote them: a ' before a name starting with = + - @ or ' goes.
    const std::string robot_name = csv_text_value(fields[1].second);
    const std::string place_name = csv_text_value(fields[2].second);
    auto robot = s.find_robot(robot_name);
    if (!robot) {
      diag.error(at(1), "unknown robot " + quote(robot_name) +
                            (diag.full() ? std::string() : did_you_mean(robot_name, robot_names)));
      continue;
    }
    auto pl = s.find_place(place_name);
    if (!pl) {
      diag.error(at(2), "unknown place " + quote(place_name) +
                            (diag.full() ? std::string() : did_you_mean(place_name, place_names)));
      continue;
    }
    if (place[step][*robot] != kUnset) {
      diag.error(at(0), "duplicate row for step " + st + " and robot " + quote(robot_name) +
                            " (first at line " + std::to_string(line_of[step][*robot]) + ")");
      continue;
    }
    place[step][*robot] = *pl;
    line_of[step][*robot] = line_no;
    if (end == text.size()) break;
  }
  if (!header_seen) {
    diag.error(SourceRange{0, 0}, "a schedule starts with the header \"step,robot,place\"");
    return out;
  }
  if (!diag.has_errors()) {
    const uint32_t eof = static_cast<uint32_t>(text.size());
    // Report each robot's first few gaps rather than hundreds of lines.
    for (size_t r = 0; r < k; ++r) {
      int shown = 0;
      for (uint32_t t = 0; t <= T && shown < 3; ++t)
        if (place[t][r] == kUnset) {
          diag.error(SourceRange{eof, eof}, "missing row for step " + std::to_string(t) +
                                                " and robot " + quote(s.robots[r].name));
          ++shown;
        }
    }
  }
  if (diag.has_errors()) return out;
  out.schedule = Schedule{std::move(place)};
  return out;
}

std::string write_schedule_csv(const Scenario& s, const Schedule& schedule) {
  std::string out = "step,robot,place\n";
  for (uint32_t t = 0; t < schedule.place.size(); ++t)
    for (size_t r = 0; r < s.robots.size(); ++r)
      out += std::to_string(t) + "," + csv_text(s.robots[r].name) + "," +
             csv_text(s.places[schedule.place[t][r]].name) + "\n";
  return out;
}

std::string json_string(const std::string& text) {
  std::string out = "\"";
  for (char c : text) {
    switch (c) {
      case '"':
        out += "\\\"";
        break;
      case '\\':
        out += "\\\\";
        break;
      case '\n':
        out += "\\n";
        break;
      case '\t':
        out += "\\t";
        break;
      default:
        if (static_cast<unsigned char>(c) < 0x20) {
          char buf[8];
          std::snprintf(buf, sizeof buf, "\\u%04x", c);
          out += buf;
        } else {
          out += c;
        }
    }
  }
  return out + "\"";
}

std::string schedule_json(const Scenario& s, const Schedule& schedule) {
  std::string out = "[";
  bool first = true;
  for (uint32_t t = 0; t < schedule.place.size(); ++t)
    for (size_t r = 0; r < s.robots.size(); ++r) {
      out += first ? "" : ", ";
      first = false;
      out += "{\"step\": " + std::to_string(t) + ", \"robot\": " + json_string(s.robots[r].name) +
             ", \"place\": " + json_string(s.places[schedule.place[t][r]].name) + "}";
    }
  return out + "]";
}

namespace {

std::vector<std::vector<std::string>> table_cells(const Scenario& s, const Schedule& schedule,
                                                  std::optional<uint32_t> stopped) {
  std::vector<std::vector<std::string>> rows;
  std::vector<std::string> head{"t"};
  for (uint32_t t = 0; t < schedule.place.size(); ++t) head.push_back(std::to_string(t));
  rows.push_back(head);
  for (size_t r = 0; r < s.robots.size(); ++r) {
    std::vector<std::string> row{s.robots[r].name};
    for (uint32_t t = 0; t < schedule.place.size(); ++t)
      row.push_back(stopped && t > *stopped && *stopped < schedule.place.size()
                        ? "(" + s.places[schedule.place[*stopped][r]].name + ")"
                        : s.places[schedule.place[t][r]].name);
    rows.push_back(row);
  }
  return rows;
}

}  // namespace

std::string schedule_table(const Scenario& s, const Schedule& schedule,
                           std::optional<uint32_t> stopped) {
  auto rows = table_cells(s, schedule, stopped);
  std::vector<size_t> width(rows[0].size(), 0);
  for (const auto& row : rows)
    for (size_t c = 0; c < row.size(); ++c) width[c] = std::max(width[c], row[c].size());
  std::string out;
  for (const auto& row : rows) {
    std::string ln;
    for (size_t c = 0; c < row.size(); ++c) {
      std::string cell = row[c];
      cell.resize(width[c], ' ');
      ln += cell;
      ln += c == 0 ? " | " : " ";
    }
    while (!ln.empty() && ln.back() == ' ') ln.pop_back();
    out += ln + "\n";
  }
  return out;
}

std::string schedule_markdown(const Scenario& s, const Schedule& schedule,
                              std::optional<uint32_t> stopped) {
  auto rows = table_cells(s, schedule, stopped);
  std::string out;
  for (size_t i = 0; i < rows.size(); ++i) {
    out += "|";
    for (const auto& c : rows[i]) out += " " + c + " |";
    out += "\n";
    if (i == 0) {
      out += "|";
      for (size_t c = 0; c < rows[0].size(); ++c) out += " --- |";
      out += "\n";
    }
  }
  return out;
}

}  // namespace recur::scenario
