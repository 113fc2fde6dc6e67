#include "recur/model/io/explicit_export.h"

#include <charconv>

#include "recur/base/atomic_file.h"

namespace recur::model::io {

namespace {
std::string num(double x) {
  char buf[64];
  auto r = std::to_chars(buf, buf + sizeof buf, x);
  return std::string(buf, r.ptr);
}
}  // namespace

std::string tra_text(const Model& m) {
  const auto& mx = m.matrix;
  std::string out;
  if (m.type == ModelType::Dtmc) {
    out = std::to_string(m.num_states()) + " " + std::to_string(m.num_transitions()) + "\n";
    for (uint32_t s = 0; s < m.num_states(); ++s)
      for (uint32_t r = mx.first_row(s); r < mx.end_row(s); ++r) {
        auto c = mx.row_cols(r);
        auto v = mx.row_vals(r);
        for (size_t k = 0; k < c.size(); ++k)
          out += std::to_string(s) + " " + std::to_string(c[k]) + " " + num(v[k]) + "\n";
      }
    return out;
  }
  out = std::to_string(m.num_states()) + " " + std::to_string(m.num_choices()) + " " +
        std::to_string(m.num_transitions()) + "\n";
  for (uint32_t s = 0; s < m.num_states(); ++s)
    for (uint32_t r = mx.first_row(s); r < mx.end_row(s); ++r) {
      auto c = mx.row_cols(r);
      auto v = mx.row_vals(r);
      const std::string& a = m.action_names[m.choice_action[r]];
      for (size_t k = 0; k < c.size(); ++k) {
        out += std::to_string(s) + " " + std::to_string(r - mx.first_row(s)) + " " +
               std::to_string(c[k]) + " " + num(v[k]);
        if (!a.empty()) out += " " + a;
        out += "\n";
      }
    }
  return out;
}

std::string sta_text(const Model& m) {
  std::string out = "(";
  for (size_t i = 0; i < m.variable_names.size(); ++i) out += (i ? "," : "") + m.variable_names[i];
  out += ")\n";
  const size_t nv = m.variable_names.size();
  for (uint32_t s = 0; s < m.num_states(); ++s) {
    out += std::to_string(s) + ":(";
    for (size_t i = 0; i < nv; ++i) {
      int32_t v = m.value(s, static_cast<uint32_t>(i));
      bool is_bool = i < m.variable_is_bool.size() && m.variable_is_bool[i];
      out += (i ? "," : "") + (is_bool ? std::string(v ? "true" : "false") : std::to_string(v));
    }
    out += ")\n";
  }
  return out;
}

std::string lab_text(const Model& m) {
  // PRISM lists "init" and "deadlock" first, then the model's labels.
  std::vector<std::string> names{"init", "deadlock"};
  for (const auto& [k, v] : m.labels)
    if (k != "init" && k != "deadlock") names.push_back(k);
  std::string out;
  for (size_t i = 0; i < names.size(); ++i) out += (i ? " " : "") + std::to_string(i) + "=\"" + names[i] + "\"";
  out += "\n";
  for (uint32_t s = 0; s < m.num_states(); ++s) {
    std::string line;
    for (size_t i = 0; i < names.size(); ++i)
      if (m.labels.at(names[i]).test(s)) line += " " + std::to_string(i);
    if (!line.empty()) out += std::to_string(s) + ":" + line + "\n";
  }
  return out;
}

void export_model(const Model& m, const std::string& base) {
  write_file_atomic(base + ".tra", tra_text(m));
  write_file_atomic(base + ".sta", sta_text(m));
  write_file_atomic(base + ".lab", lab_text(m));
  const auto& mx = m.matrix;
  for (size_t r = 0; r < m.rewards.size(); ++r) {
    const auto& rw = m.rewards[r];
    std::string suffix = m.rewards.size() > 1 ? std::to_string(r + 1) : "";
    if (rw.has_state()) {
      std::string out;
      size_t nz = 0;
      for (double x : rw.state) nz += x != 0;
      out = std::to_string(m.num_states()) + " " + std::to_string(nz) + "\n";
      for (uint32_t s = 0; s < m.num_states(); ++s)
        if (rw.state[s] != 0) out += std::to_string(s) + " " + num(rw.state[s]) + "\n";
      write_file_atomic(base + suffix + ".srew", out);
    }
    if (rw.has_choice()) {
      std::string body;
      size_t nz = 0;
      for (uint32_t s = 0; s < m.num_states(); ++s)
        for (uint32_t row = mx.first_row(s); row < mx.end_row(s); ++row) {
          if (rw.choice[row] == 0) continue;
          for (uint32_t c : mx.row_cols(row)) {
            ++nz;
            if (m.type == ModelType::Dtmc)
              body += std::to_string(s) + " " + std::to_string(c) + " " + num(rw.choice[row]) + "\n";
            else
              body += std::to_string(s) + " " + std::to_string(row - mx.first_row(s)) + " " +
                      std::to_string(c) + " " + num(rw.choice[row]) + "\n";
          }
        }
      std::string head = m.type == ModelType::Dtmc
                             ? std::to_string(m.num_states()) + " " + std::to_string(nz) + "\n"
                             : std::to_string(m.num_states()) + " " + std::to_string(m.num_choices()) +
                                   " " + std::to_string(nz) + "\n";
      write_file_atomic(base + suffix + ".trew", head + body);
    }
  }
  if (m.type == ModelType::Pomdp) {
    std::string out = "(";
    for (size_t i = 0; i < m.observable_names.size(); ++i) out += (i ? "," : "") + m.observable_names[i];
    out += ")\n";
    for (uint32_t s = 0; s < m.num_states(); ++s) out += std::to_string(s) + ":" + std::to_string(m.observation[s]) + "\n";
    write_file_atomic(base + ".obs", out);
  }
}

}  // namespace recur::model::io
