// libFuzzer target: the PRISM model front end (parse_program + check_program) and, for
// inputs that check, a bounded build of the model. The only invariant is "no crash, no hang,
// no sanitizer report": bad input must come back as diagnostics or a recur::Error.
#include <cstddef>
#include <cstdint>
#include <string>

#include "recur/base/error.h"
#include "recur/lang/parser.h"
#include "recur/lang/program.h"
#include "recur/model/build/builder.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size > 64 * 1024) return 0;
  recur::SourceFile f{"fuzz.prism", std::string(reinterpret_cast<const char*>(data), size)};
  try {
    auto parsed = recur::lang::parse_program(f);
    if (!parsed.value) {
      (void)parsed.diags.render_all(f);
      return 0;
    }
    auto checked = recur::lang::check_program(*parsed.value, f, {});
    (void)checked.diags.render_all(f);
    if (!checked.value) return 0;
    recur::model::build::BuildOptions opts;
    opts.max_states = 2000;  // bounded: the fuzzer looks for crashes, not for big models
    (void)recur::model::build::build_model(*checked.value, opts);
  } catch (const recur::Error&) {
  }
  return 0;
}
