// Golden tests: the generated PRISM text of every bundled example is pinned in golden/.
// Run with RECUR_UPDATE_GOLDEN=1 to rewrite the files after an intended change, then review
// the diff. The eleven-room building's models are megabytes, so for it the golden file holds
// the first lines, the size and a 64-bit FNV-1a hash of the whole text.
#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>

#include "recur/scenario/generate.h"
#include "support/recur_test.h"
#include "test_util.h"

namespace recur::scenario {
namespace {

std::string fnv1a(const std::string& text) {
  uint64_t h = 1469598103934665603ull;
  for (unsigned char c : text) {
    h ^= c;
    h *= 1099511628211ull;
  }
  char buf[32];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
  return buf;
}

std::string digest(const std::string& text) {
  std::string head;
  size_t pos = 0;
  for (int i = 0; i < 40 && pos < text.size(); ++i) {
    size_t e = text.find('\n', pos);
    if (e == std::string::npos) e = text.size();
    std::string l = text.substr(pos, e - pos);
    if (l.size() > 300) l = l.substr(0, 300) + "...";
    head += l + "\n";
    pos = e + 1;
  }
  return head + "...\n// size " + std::to_string(text.size()) + " bytes, fnv1a " + fnv1a(text) +
         "\n";
}

void expect_golden(const std::string& file, const std::string& actual) {
  const std::string path = recur::test::source_path("tests/unit/scenario/golden/" + file);
  if (std::getenv("RECUR_UPDATE_GOLDEN")) {
    std::ofstream(path, std::ios::binary) << actual;
    return;
  }
  std::string expected = test::slurp(path);
  ASSERT_FALSE(expected.empty()) << "missing golden file " << path
                                 << " (run with RECUR_UPDATE_GOLDEN=1)";
  EXPECT_EQ(actual, expected) << "generated text differs from " << path;
}

class Golden : public testing::TestWithParam<const char*> {};

TEST_P(Golden, GeneratedText) {
  const std::string name = GetParam();
  Scenario s = test::example(name);
  GeneratedModel m = generate_m(s), mp = generate_mprime(s);
  const bool big = name == "eleven-rooms";
  expect_golden(name + ".M.prism" + (big ? ".digest" : ""), big ? digest(m.prism) : m.prism);
  expect_golden(name + ".M.props", m.props);
  expect_golden(name + ".Mprime.prism" + (big ? ".digest" : ""), big ? digest(mp.prism) : mp.prism);
  expect_golden(name + ".Mprime.props", mp.props);
}

INSTANTIATE_TEST_SUITE_P(Examples, Golden,
                         testing::Values("reduced", "school-one-robot", "school-two-robots",
                                         "eleven-rooms"),
                         [](const testing::TestParamInfo<const char*>& i) {
                           std::string n = i.param;
                           for (char& c : n)
                             if (c == '-') c = '_';
                           return n;
                         });

}  // namespace
}  // namespace recur::scenario
