// The support layer's files: reading with a size cap and no surprises (regular files only), and
// the one atomic write every room uses. Nothing half-written is ever seen, and nothing that is not
// ours is replaced: the target must be a new path or a regular file we may write (a device, FIFO,
// folder, symbolic link or read-only file is refused), its mode is kept, and the temporary file is
// removed on any failure, a full disk, SIGINT or SIGTERM.
#pragma once

#include <cstddef>
#include <functional>
#include <stdexcept>
#include <string>
#include <string_view>

namespace dynlab {

/// A file that cannot or must not be written; the message names the path and the reason.
struct WriteError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// A target that is not ours to replace (a device, FIFO, folder, symbolic link, read-only file, a
/// path naming no file): the user named the wrong place, so every executable treats it as bad
/// input (one line, exit code 2), unlike a write that fails (a full disk: exit 1).
struct WriteRefused : WriteError {
  using WriteError::WriteError;
};

/// Writes contents to path atomically: a temporary file in the same folder, flushed, then renamed
/// over the target. Throws WriteError("cannot write <path>: <reason>").
void write_file_atomically(const std::string& path, std::string_view contents);

/// The same, for output another library writes by file name (a Cairo PDF surface, zip): produce
/// writes the whole file at the temporary path it is given; then it is flushed and renamed over
/// path. produce may throw; the temporary file is removed.
void write_file_atomically_with(const std::string& path, const std::function<void(const std::string& temp_path)>& produce);

/// Throws WriteRefused when path exists and is not a regular file we may replace (what
/// write_file_atomically refuses), so that long work can refuse before it starts.
void check_writable_target(const std::string& path);

/// The largest file read_file reads unless told otherwise.
constexpr std::size_t default_read_limit = std::size_t(64) << 20;

/// The whole file as bytes. Only a regular file is read (a FIFO, device or folder is refused at
/// once), and at most max_bytes of it. Throws std::runtime_error("cannot read <path>: <reason>").
std::string read_file(const std::string& path, std::size_t max_bytes = default_read_limit);

/// Calls each(line) for every line of the file (without its '\n'), as it is read, under the same
/// rules as read_file: a reader that counts what it reads can stop early (each returns false)
/// instead of holding the whole file first. Throws std::runtime_error as read_file.
void for_each_line(const std::string& path, const std::function<bool(const std::string& line)>& each,
                   std::size_t max_bytes = default_read_limit);

}  // namespace dynlab
