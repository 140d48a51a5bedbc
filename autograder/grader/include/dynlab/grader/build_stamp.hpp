// What a kept build was made from: the sources' text, the compiler, its flags and headers, and the
// size and modification time of every file the compile read (gcc's -MD list), of the precompiled
// header, of the archives the link used and of the shipped models (copied beside the harness).
// A kept build of a known mistake (FingerprintCache::keep_builds writes the stamp beside it as
// build-stamp.txt) or of a submission in the build cache (build_cache.hpp) is taken only while the
// stamp computed now for the same sources and toolchain is the same text (issue 20: a grading no
// longer compiles what was already compiled from the same files).
#pragma once

#include <map>
#include <string>

#include "dynlab/grader/assignment.hpp"

namespace dynlab::grader {

/// The name of the stamp file in a kept build's folder.
constexpr const char* build_stamp_file = "build-stamp.txt";

/// What a build of the sources (file name -> text) is made from, the files it reads left out: the
/// assignment, the compiler with its flags, headers, precompiled header and link, and the sources.
std::string build_recipe(const Assignment& assignment, const std::map<std::string, std::string>& sources);

/// The stamp of a build in build_dir (its <file>.d lists are read there) of the sources (file name
/// -> text: a submission's files, or the model answer with a variant's change applied), with
/// toolchain() as it is now: its recipe and the size and time of every file it read.
std::string build_stamp(const Assignment& assignment, const std::map<std::string, std::string>& sources,
                        const std::string& build_dir);

}  // namespace dynlab::grader
