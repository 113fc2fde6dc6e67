#include "recur/report/journal.h"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "recur/base/error.h"

namespace recur::report {

namespace {

[[noreturn]] void fail(const std::string& path, const std::string& what, int err) {
  if (err == ENOSPC || err == EDQUOT)
    throw Error::limit(path + ": error: " + what + ": " + std::strerror(err) +
                       " (the points done so far are kept; rerun to continue)");
  throw Error::input(path + ": error: " + what + ": " + std::strerror(err));
}

}  // namespace

Journal::Journal(const std::string& path) : path_(path) {
  fd_ = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd_ < 0) fail(path, "cannot open the sweep journal", errno);
  if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
    const int e = errno;
    ::close(fd_);
    fd_ = -1;
    if (e == EWOULDBLOCK)
      throw Error::input(path + ": error: another recur sweep is writing to this folder");
    fail(path, "cannot lock the sweep journal", e);
  }
  std::string text;
  char buf[1 << 16];
  for (;;) {
    ssize_t n = ::pread(fd_, buf, sizeof buf, static_cast<off_t>(text.size()));
    if (n < 0) {
      if (errno == EINTR) continue;
      fail(path, "cannot read the sweep journal", errno);
    }
    if (n == 0) break;
    text.append(buf, static_cast<size_t>(n));
  }
  const size_t keep = text.rfind('\n') == std::string::npos ? 0 : text.rfind('\n') + 1;
  dropped_ = text.size() - keep;
  if (dropped_ > 0) {
    if (::ftruncate(fd_, static_cast<off_t>(keep)) != 0 || ::fsync(fd_) != 0)
      fail(path, "cannot cut the torn last line", errno);
  }
  size_ = static_cast<long long>(keep);
  size_t from = 0;
  while (from < keep) {
    const size_t nl = text.find('\n', from);
    if (nl > from) existing_.push_back(text.substr(from, nl - from));
    from = nl + 1;
  }
}

Journal::~Journal() {
  if (fd_ >= 0) ::close(fd_);
}

void Journal::append(const std::string& line) {
  const std::string data = line + "\n";
  size_t done = 0;
  while (done < data.size()) {
    ssize_t n = ::pwrite(fd_, data.data() + done, data.size() - done,
                         static_cast<off_t>(size_ + static_cast<long long>(done)));
    if (n < 0) {
      if (errno == EINTR) continue;
      const int e = errno;
      if (::ftruncate(fd_, static_cast<off_t>(size_)) != 0) {
        // Nothing more to do: the torn line is dropped when the journal is opened again.
      }
      fail(path_, "cannot append to the sweep journal", e);
    }
    done += static_cast<size_t>(n);
  }
  if (::fsync(fd_) != 0) {
    const int e = errno;
    if (::ftruncate(fd_, static_cast<off_t>(size_)) != 0) {
      // As above.
    }
    fail(path_, "cannot sync the sweep journal", e);
  }
  size_ += static_cast<long long>(data.size());
}

}  // namespace recur::report
