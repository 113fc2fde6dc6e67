#pragma once
// The sweep's journal: a file of lines (results.jsonl), appended one whole line at a time with
// one write() and an fsync, so that a kill -9 or a full disk loses at most the line being
// written. Opening it drops a torn last line (truncating the file to its last newline) and
// takes an exclusive lock, so two sweeps never write one folder at once.
#include <string>
#include <vector>

namespace recur::report {

class Journal {
 public:
  /// Opens or creates `path`; throws Error{Input} when it cannot, or when another process
  /// holds the lock.
  explicit Journal(const std::string& path);
  ~Journal();
  Journal(const Journal&) = delete;
  Journal& operator=(const Journal&) = delete;

  /// The complete lines found when opening (without their newlines).
  const std::vector<std::string>& existing() const { return existing_; }
  /// Bytes of a torn last line dropped when opening (0 when the file ended with a newline).
  size_t dropped_bytes() const { return dropped_; }

  /// Appends `line` and a newline, durably. On failure (a full disk) the file is cut back to
  /// its previous length and Error{Limit} (no space) or Error{Input} is thrown.
  void append(const std::string& line);

 private:
  std::string path_;
  int fd_ = -1;
  long long size_ = 0;
  std::vector<std::string> existing_;
  size_t dropped_ = 0;
};

}  // namespace recur::report
