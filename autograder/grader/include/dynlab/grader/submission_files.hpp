// Reading a submission's files as a hostile student may have left them: no link is followed,
// and only a regular file of reasonable size is read.
#pragma once

#include <cstddef>
#include <stdexcept>
#include <string>

namespace dynlab::grader {

/// A submission file the grader will not read (a link, a device, a FIFO, too large, missing).
struct RefusedFile : std::runtime_error {
  using std::runtime_error::runtime_error;
};

constexpr std::size_t max_source_bytes = std::size_t(1) << 20;

/// The bytes of dir/name, where name is one component. Opened with O_NOFOLLOW and checked on the
/// open descriptor (fstat): throws RefusedFile saying why when it is not a regular file of at
/// most max_source_bytes.
std::string read_submission_file(const std::string& dir, const std::string& name);

/// Writes contents to a new file dir/name with the given mode (O_EXCL | O_NOFOLLOW: never onto
/// something already there). Throws std::runtime_error on failure.
void write_new_file(const std::string& dir, const std::string& name, const std::string& contents, unsigned mode);

}  // namespace dynlab::grader
