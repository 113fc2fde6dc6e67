#include "cli/check_folder.h"

#include <algorithm>
#include <charconv>
#include <filesystem>
#include <system_error>

#include "cli/sweep_files.h"
#include "recur/base/atomic_file.h"
#include "recur/base/csv.h"
#include "recur/base/error.h"

namespace recur::cli {

namespace {

// The shortest text that reads back to the same double; JSON's "Infinity" strings as is.
std::string cell(const nlohmann::json& x) {
  if (x.is_string()) return x.get<std::string>();
  char buf[64];
  const auto res = std::to_chars(buf, buf + sizeof buf, x.get<double>());
  return {buf, res.ptr};
}

}  // namespace

std::vector<std::string> write_check_folder(const std::string& dir, const nlohmann::json& doc) {
  std::error_code ec;
  // Another command's folder keeps its meaning: `recur report` would take it for that one.
  for (const char* other : {kScenarioCopy, kManifestFile, "verdicts.json", "index.html"})
    if (std::filesystem::exists(std::filesystem::path(dir) / other, ec))
      throw Error::usage("error: --out " + dir + " holds " + other +
                         ", the results of another recur command (give another folder)");
  std::filesystem::create_directories(dir, ec);
  if (ec) throw Error::input("error: cannot create the folder " + dir + ": " + ec.message());
  const auto in = [&](const std::string& name) {
    return (std::filesystem::path(dir) / name).string();
  };
  std::vector<std::string> written;
  const nlohmann::json& results = doc.at("results");
  for (size_t k = 0; k < results.size(); ++k) {
    const nlohmann::json& r = results[k];
    if (!r.contains("pareto")) continue;
    const nlohmann::json& axes = r.at("pareto_objectives");
    std::string csv =
        csv_text(axes[0].get<std::string>()) + "," + csv_text(axes[1].get<std::string>()) + "\n";
    for (const auto& pt : r.at("pareto")) csv += cell(pt[0]) + "," + cell(pt[1]) + "\n";
    written.push_back(in("pareto-" + std::to_string(k + 1) + ".csv"));
    write_file_atomic(written.back(), csv);
  }
  // Last, so that a folder with results.json is complete.
  written.push_back(in(kCheckResultsFile));
  write_file_atomic(written.back(), doc.dump(2) + "\n");
  // A curve of an earlier run into the same folder that this run does not have is no longer
  // one of its results.
  for (const auto& entry : std::filesystem::directory_iterator(dir, ec)) {
    const std::string name = entry.path().filename().string();
    const bool curve = name.size() > 11 && name.rfind("pareto-", 0) == 0 &&
                       name.substr(name.size() - 4) == ".csv" &&
                       name.find_first_not_of("0123456789", 7) == name.size() - 4;
    if (curve && std::find(written.begin(), written.end(), entry.path().string()) == written.end())
      std::filesystem::remove(entry.path(), ec);
  }
  return written;
}

bool is_check_folder(const std::string& dir) {
  std::error_code ec;
  return std::filesystem::is_regular_file(std::filesystem::path(dir) / kCheckResultsFile, ec);
}

}  // namespace recur::cli
