#include "test_util.h"

#include <fstream>
#include <sstream>
#include <stdexcept>

#include "recur/scenario/yaml_reader.h"
#include "support/recur_test.h"

namespace recur::scenario::test {

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

namespace {
Scenario read(const std::string& name, const std::string& text) {
  auto r = read_scenario(SourceFile{name, text});
  if (!r.scenario) throw std::runtime_error(r.diagnostics.render_all(SourceFile{name, text}));
  return *r.scenario;
}
}  // namespace

Scenario example(const std::string& name) {
  const std::string path = recur::test::source_path("examples/" + name + ".yaml");
  return read(name + ".yaml", slurp(path));
}

Scenario from_text(const std::string& yaml) { return read("s.yaml", yaml); }

std::string errors_of(const std::string& yaml) {
  SourceFile f{"s.yaml", yaml};
  auto r = read_scenario(f);
  return r.diagnostics.render_all(f);
}

}  // namespace recur::scenario::test
