// The build cache: a folder of finished submission builds, each kept under the digest of what it
// was built from (the assignment, every file's name and text, the toolchain, the conditions of
// its checks, the assignment's forbidden calls and the grader's own executable), and taken again
// only while its stamp (build_stamp.hpp: the size and time of every header, archive and tool the
// build used) is the one computed now. A regrade of a class (grade --batch --force) or the test
// suite, which grades the same model answer many times, compiles each distinct submission once
// (issue 20). Off unless asked for (grade --build-cache DIR or DYNLAB_GRADER_BUILD_CACHE). It
// grows by one harness (about 0.5 MB) per distinct submission: remove the folder when a course ends.
//
// What a submission sees is unchanged: a hit copies the harness into the grading's own work folder,
// as a build would leave it, so no case process ever reaches the cache; and only a build from
// byte-for-byte the same files is taken, so one student's build is never another's program.
//
// Example:
//   set_build_cache_dir("/srv/grading/build-cache");
//   if (!take_cached_build(a, sources, "reads confined", work_dir)) {
//     /* compile, check and link */
//     keep_build(a, sources, "reads confined", work_dir);
//   }
#pragma once

#include <map>
#include <string>

#include "dynlab/grader/assignment.hpp"

namespace dynlab::grader {

/// The build cache's folder: the one set_build_cache_dir named, else DYNLAB_GRADER_BUILD_CACHE;
/// empty when the cache is off.
std::string build_cache_dir();

/// Names the build cache's folder (created 0700 when missing). Throws std::runtime_error when
/// dir is a symbolic link, not a folder, or not the grader's own.
void set_build_cache_dir(const std::string& dir);

/// Copies the cached harness of a build of these sources (file name -> text) into
/// work_dir/harness, with the stamp current; false when the cache is off or holds none.
/// conditions: what else the build's checks depended on (the sandbox's confinement of reads),
/// the same text keep_build was given.
bool take_cached_build(const Assignment& assignment, const std::map<std::string, std::string>& sources,
                       const std::string& conditions, const std::string& work_dir);

/// Keeps work_dir's finished build of these sources (its harness and gcc's -MD lists) in the
/// cache: written in a new folder there and renamed into place, so a reader never sees half an
/// entry and an entry already there (another grading's) is never replaced. Does nothing when the
/// cache is off; a failure to keep it is not the grading's: it is ignored.
void keep_build(const Assignment& assignment, const std::map<std::string, std::string>& sources,
                const std::string& conditions, const std::string& work_dir);

}  // namespace dynlab::grader
