// libFuzzer target: the property language (parse_properties) and checking each parsed
// property against a small fixed MDP with labels and rewards. Bad input must come back as a
// recur::Error (Input or Unsupported), never as a crash or a sanitizer report.
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>

#include "recur/base/error.h"
#include "recur/lang/parser.h"
#include "recur/logic/session.h"

namespace {

const char* kModel =
    "mdp\n"
    "const int N = 3;\n"
    "formula far = x > 1;\n"
    "module M\n"
    "  x : [0..N] init 0;\n"
    "  b : bool init false;\n"
    "  [go] x < N -> 0.5 : (x'=x+1) + 0.5 : (b'=!b);\n"
    "  [back] x > 0 -> (x'=x-1);\n"
    "  [] x = N -> true;\n"
    "endmodule\n"
    "label \"goal\" = x = N;\n"
    "rewards \"steps\"\n  [go] true : 1;\n  x = 1 : 0.5;\nendrewards\n";

const recur::logic::LoadedModel& model() {
  static const recur::logic::LoadedModel lm =
      recur::logic::load_model(recur::SourceFile{"fuzz.prism", kModel}, "", {});
  return lm;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size > 16 * 1024) return 0;
  recur::SourceFile f{"fuzz.props", std::string(reinterpret_cast<const char*>(data), size)};
  try {
    auto parsed = recur::lang::parse_properties(f);
    if (!parsed.value) {
      (void)parsed.diags.render_all(f);
      return 0;
    }
    recur::logic::EngineOptions opts;
    opts.solve.max_iterations = 1000;
    opts.max_states = 2000;
    auto list = recur::logic::parse_property_list(model(), f, "");
    for (size_t i = 0; i < list.properties.size() && i < 8; ++i) {
      try {
        (void)recur::logic::check_one(model(), list, i, opts);
      } catch (const recur::Error&) {
      }
    }
  } catch (const recur::Error&) {
  }
  return 0;
}
