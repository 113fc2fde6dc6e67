// PRISM's explicit formats (.tra .sta .lab, rewards, .obs) on tiny models.
#include "recur/model/io/explicit_export.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <unistd.h>

#include "build_util.h"

namespace recur::model::io {
namespace {

using build::test::build;

const char* kDtmc =
    "dtmc\nmodule M\n  x : [0..2];\n  b : bool;\n"
    "  [] x=0 -> 0.25:(x'=1) + 0.75:(x'=2)&(b'=true);\n  [] x>0 -> true;\nendmodule\n"
    "label \"two\" = x=2;\nrewards \"r\"\n  x=1 : 1.5;\nendrewards\n";

TEST(ExplicitExport, DtmcTraStaLab) {
  auto r = build(kDtmc);
  EXPECT_EQ(tra_text(r.model), "3 4\n0 1 0.25\n0 2 0.75\n1 1 1\n2 2 1\n");
  // (x=2,b=false) is unreachable; states are in valuation order; bools print as PRISM does.
  EXPECT_EQ(sta_text(r.model), "(x,b)\n0:(0,false)\n1:(1,false)\n2:(2,true)\n");
  EXPECT_EQ(lab_text(r.model), "0=\"init\" 1=\"deadlock\" 2=\"two\"\n0: 0\n2: 2\n");
}

TEST(ExplicitExport, MdpTraHasChoiceIndexAndAction) {
  auto r = build("mdp\nmodule M\n  x : [0..1];\n  [go] x=0 -> (x'=1);\n  [] x=0 -> 0.5:(x'=0) + 0.5:(x'=1);\n  [] x=1 -> true;\nendmodule\n");
  std::string tra = tra_text(r.model);
  EXPECT_EQ(tra.substr(0, tra.find('\n')), "2 3 4");
  EXPECT_NE(tra.find(" 1 go\n"), std::string::npos) << tra;
}

std::string slurp(const std::string& path) {
  std::ifstream f(path);
  std::stringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

TEST(ExplicitExport, FilesWithRewardsAndObservations) {
  namespace fs = std::filesystem;
  fs::path dir = fs::temp_directory_path() / ("recur_export_test_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  auto r = build(kDtmc);
  export_model(r.model, (dir / "m").string());
  EXPECT_EQ(slurp((dir / "m.tra").string()), tra_text(r.model));
  EXPECT_EQ(slurp((dir / "m.srew").string()), "3 1\n1 1.5\n");
  EXPECT_FALSE(fs::exists(dir / "m.trew"));
  EXPECT_FALSE(fs::exists(dir / "m.obs"));
  auto p = build("pomdp\nobservables o endobservables\nmodule M\n  x : [0..1];\n  o : [0..1];\n"
                 "  [a] x=0 -> (x'=1)&(o'=1);\n  [a] x=1 -> true;\nendmodule\n");
  export_model(p.model, (dir / "p").string());
  EXPECT_EQ(slurp((dir / "p.obs").string()), "(o)\n0:0\n1:1\n");
  fs::remove_all(dir);
}

}  // namespace
}  // namespace recur::model::io
