// What a kept build of a known mistake was made from (FingerprintCache::keep_builds writes it
// beside the build as build-stamp.txt): the variant's source text, the compiler, its flags and
// headers, and the size and modification time of every file the compile read (gcc's -MD list),
// of the precompiled header, of the archives the link used and of the shipped models (copied
// beside the harness). A later grading takes a kept build
// only while the stamp computed now for the current model answer, change and toolchain is the
// same text (issue 20: a batch no longer builds the variants the build already built).
#pragma once

#include <map>
#include <string>

#include "dynlab/grader/assignment.hpp"

namespace dynlab::grader {

/// The name of the stamp file in a kept variant's build folder.
constexpr const char* variant_build_stamp_file = "build-stamp.txt";

/// The stamp of a build in build_dir (its <file>.d lists are read there) of the sources (file name
/// -> text, the model answer with the variant's change applied), with toolchain() as it is now.
std::string variant_build_stamp(const Assignment& assignment, const std::map<std::string, std::string>& sources,
                                const std::string& build_dir);

}  // namespace dynlab::grader
