#pragma once
// Outputs are written to a temporary file beside the target and renamed into place, so a
// killed run never leaves a half-written file.
#include <string>
#include <string_view>

namespace recur {

/// Writes `content` to `path` atomically (via the hidden file `.name.recur-tmp.PID` beside it,
/// fsync'd and renamed); throws Error{Limit} when the disk is full (ENOSPC, EDQUOT) and
/// Error{Input} on any other failure, naming the path.
void write_file_atomic(const std::string& path, std::string_view content);

/// Reads a whole file; throws Error{Input} naming the path on failure.
std::string read_file(const std::string& path);

}  // namespace recur
