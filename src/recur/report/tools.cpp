#include "recur/report/tools.h"

#include <fcntl.h>
#include <spawn.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "recur/base/error.h"

extern char** environ;

namespace recur::report {

bool tool_available(const std::string& program) {
  const char* path = std::getenv("PATH");
  std::string dirs = path ? path : "/usr/bin:/bin";
  std::stringstream ss(dirs);
  std::string dir;
  while (std::getline(ss, dir, ':')) {
    if (dir.empty()) continue;
    const std::string full = dir + "/" + program;
    if (::access(full.c_str(), X_OK) == 0) return true;
  }
  return false;
}

void run_tool(const std::vector<std::string>& argv, const std::string& debian_package,
              const std::string& dir) {
  if (argv.empty()) throw Error::internal("run_tool: no program");
  if (!tool_available(argv[0]))
    throw Error::unsupported("recur report needs the program " + argv[0] +
                             " (Debian package " + debian_package +
                             "; install it with apt-get install " + debian_package + ")");
  char log_name[] = "/tmp/recur-tool-XXXXXX";
  const int log_fd = ::mkstemp(log_name);
  if (log_fd < 0) throw Error::internal(std::string("cannot create a temporary file: ") +
                                        std::strerror(errno));
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_addopen(&fa, 0, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_adddup2(&fa, log_fd, 1);
  posix_spawn_file_actions_adddup2(&fa, log_fd, 2);
  if (!dir.empty()) posix_spawn_file_actions_addchdir_np(&fa, dir.c_str());
  std::vector<char*> args;
  args.reserve(argv.size() + 1);
  for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  pid_t pid = 0;
  const int rc = ::posix_spawnp(&pid, argv[0].c_str(), &fa, nullptr, args.data(), environ);
  posix_spawn_file_actions_destroy(&fa);
  ::close(log_fd);
  int status = 0;
  if (rc == 0) {
    while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
    }
  }
  std::ifstream in(log_name);
  std::stringstream log;
  log << in.rdbuf();
  ::unlink(log_name);
  if (rc != 0)
    throw Error::unsupported("recur report cannot run " + argv[0] + ": " + std::strerror(rc) +
                             " (Debian package " + debian_package + ")");
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    std::string cmd;
    for (const auto& a : argv) cmd += (cmd.empty() ? "" : " ") + a;
    throw Error::internal(cmd + " failed (status " + std::to_string(status) + "): " + log.str());
  }
}

void run_tool_beside(const std::string& file, const std::vector<std::string>& argv,
                     const std::string& debian_package) {
  run_tool(argv, debian_package, std::filesystem::path(file).parent_path().string());
}

std::string file_name_of(const std::string& path) {
  return std::filesystem::path(path).filename().string();
}

std::string base64(const std::string& bytes) {
  static const char* abc = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  size_t i = 0;
  for (; i + 2 < bytes.size(); i += 3) {
    const uint32_t v = (uint32_t(uint8_t(bytes[i])) << 16) | (uint32_t(uint8_t(bytes[i + 1])) << 8) |
                       uint32_t(uint8_t(bytes[i + 2]));
    out += abc[(v >> 18) & 63];
    out += abc[(v >> 12) & 63];
    out += abc[(v >> 6) & 63];
    out += abc[v & 63];
  }
  if (i + 1 == bytes.size()) {
    const uint32_t v = uint32_t(uint8_t(bytes[i])) << 16;
    out += abc[(v >> 18) & 63];
    out += abc[(v >> 12) & 63];
    out += "==";
  } else if (i + 2 == bytes.size()) {
    const uint32_t v = (uint32_t(uint8_t(bytes[i])) << 16) | (uint32_t(uint8_t(bytes[i + 1])) << 8);
    out += abc[(v >> 18) & 63];
    out += abc[(v >> 12) & 63];
    out += abc[(v >> 6) & 63];
    out += '=';
  }
  return out;
}

std::string html_escape(const std::string& text) {
  std::string out;
  for (char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}

std::string gnuplot_quote(const std::string& text) {
  std::string out = "'";
  for (char c : text) {
    if (c == '\'') out += '\'';
    if (c == '\n') continue;
    out += c;
  }
  return out + "'";
}

std::string dot_quote(const std::string& text) {
  std::string out = "\"";
  for (char c : text) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out + "\"";
}

std::string robot_colour(size_t i) {
  static const char* c[] = {"#1f77b4", "#2ca02c", "#d62728", "#9467bd", "#ff7f0e",
                            "#8c564b", "#e377c2", "#17becf", "#7f7f7f", "#bcbd22"};
  return c[i % 10];
}

std::string room_colour(size_t i) {
  static const char* c[] = {"#aec7e8", "#98df8a", "#ff9896", "#c5b0d5", "#ffbb78", "#c49c94",
                            "#f7b6d2", "#9edae5", "#dbdb8d", "#c7c7c7", "#b5cf6b", "#e7ba52"};
  return c[i % 12];
}

std::string charger_colour(size_t i) {
  static const char* c[] = {"#ffe680", "#ffd23f", "#f2c14e", "#e9d8a6"};
  return c[i % 4];
}

}  // namespace recur::report
