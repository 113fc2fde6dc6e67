#pragma once
#include <gtest/gtest.h>

#include <string>

#include "recur/base/error.h"
#include "recur/lang/parser.h"
#include "recur/lang/program.h"
#include "recur/model/build/builder.h"

namespace recur::model::build::test {

inline std::shared_ptr<const lang::CheckedProgram> program(const std::string& text,
                                                           const lang::ConstantOverrides& c = {}) {
  SourceFile f{"m.prism", text};
  auto p = lang::parse_program(f);
  if (!p.value) throw Error::input(p.diags.render_all(f));
  auto r = lang::check_program(*p.value, f, c);
  if (!r.value) throw Error::input(r.diags.render_all(f));
  return r.value;
}

inline BuildResult build(const std::string& text, BuildOptions opts = {}) {
  auto p = program(text);
  return build_model(*p, opts);
}

/// The message of the Error thrown by building `text`, or "no error".
inline std::string build_error(const std::string& text, BuildOptions opts = {}) {
  try {
    build(text, opts);
  } catch (const Error& e) {
    return e.what();
  }
  return "no error";
}

/// "s:t=p" entries of row r.
inline std::string row_text(const Model& m, uint32_t r) {
  std::string out;
  auto c = m.matrix.row_cols(r);
  auto v = m.matrix.row_vals(r);
  for (size_t k = 0; k < c.size(); ++k) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%s%u:%g", k ? " " : "", c[k], v[k]);
    out += buf;
  }
  return out;
}

}  // namespace recur::model::build::test
