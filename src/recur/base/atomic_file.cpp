#include "recur/base/atomic_file.h"

#include <dirent.h>
#include <fcntl.h>
#include <signal.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>

#include "recur/base/error.h"

namespace recur {

namespace {

// A full disk or quota is a limit reached (exit 4), not bad input; anything else names the
// path that could not be written.
[[noreturn]] void write_failed(const std::string& path, int err) {
  if (err == ENOSPC || err == EDQUOT)
    throw Error::limit(path + ": error: cannot write: " + std::strerror(err) +
                       " (free some space and run again)");
  throw Error::input(path + ": error: cannot write: " + std::strerror(err));
}

// "dir/.name.recur-tmp." for "dir/name": the prefix of the hidden temporary files.
std::string temp_prefix(const std::string& path) {
  size_t slash = path.rfind('/');
  std::string dir = slash == std::string::npos ? "" : path.substr(0, slash + 1);
  std::string name = slash == std::string::npos ? path : path.substr(slash + 1);
  return dir + "." + name + ".recur-tmp.";
}

// A run killed while writing leaves its hidden temporary file; the next write of the same file
// removes those whose process is gone, so nothing partial accumulates.
void remove_stale_temps(const std::string& path) {
  std::string prefix = temp_prefix(path);
  size_t slash = prefix.rfind('/');
  std::string dir = slash == std::string::npos ? "." : prefix.substr(0, slash);
  std::string base = slash == std::string::npos ? prefix : prefix.substr(slash + 1);
  DIR* d = ::opendir(dir.c_str());
  if (!d) return;
  while (dirent* e = ::readdir(d)) {
    std::string n = e->d_name;
    if (n.rfind(base, 0) != 0) continue;
    long pid = std::strtol(n.c_str() + base.size(), nullptr, 10);
    if (pid > 0 && pid != ::getpid() && ::kill(static_cast<pid_t>(pid), 0) != 0 && errno == ESRCH)
      ::unlink((dir + "/" + n).c_str());
  }
  ::closedir(d);
}

}  // namespace

void write_file_atomic(const std::string& path, std::string_view content) {
  remove_stale_temps(path);
  std::string tmp = temp_prefix(path) + std::to_string(::getpid());
  int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  if (fd < 0) write_failed(path, errno);
  size_t done = 0;
  while (done < content.size()) {
    ssize_t n = ::write(fd, content.data() + done, content.size() - done);
    if (n < 0) {
      if (errno == EINTR) continue;
      int e = errno;
      ::close(fd);
      ::unlink(tmp.c_str());
      write_failed(path, e);
    }
    done += static_cast<size_t>(n);
  }
  if (::fsync(fd) != 0) {
    int e = errno;
    ::close(fd);
    ::unlink(tmp.c_str());
    write_failed(path, e);
  }
  if (::close(fd) != 0) {
    int e = errno;
    ::unlink(tmp.c_str());
    write_failed(path, e);
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    int e = errno;
    ::unlink(tmp.c_str());
    write_failed(path, e);
  }
}

std::string read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error::input(path + ": error: cannot open file: " + std::strerror(errno));
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

}  // namespace recur
