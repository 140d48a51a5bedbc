// Building a submission into its harness: the student's files alone are copied into a scratch
// folder (so a changed header cannot replace the official one), compiled with fixed flags, checked
// for symbols an exercise never needs (lib's dynamics, system(), fork(), exec*, sockets, ...),
// then linked with the prebuilt harness. Compiler errors come back trimmed, with file:line.
#pragma once

#include <set>
#include <string>
#include <vector>

#include "dynlab/grader/assignment.hpp"
#include "dynlab/grader/forbidden_calls.hpp"

namespace dynlab::grader {

/// Where the grader finds the compiler, the headers and the prebuilt harness libraries.
struct Toolchain {
  std::string compiler;
  std::vector<std::string> include_dirs;          ///< official exercise headers, lib, Eigen, json
  std::vector<std::string> compile_flags;
  std::string precompiled_header;  ///< -include'd when its .gch exists (same flags), else empty
  std::string harness_main_library;               ///< libdynlab_harness_main.a
  std::string harness_library(const std::string& stem) const;  ///< libdynlab_harness_<stem>.a
  std::string library_dir;                        ///< where the harness and lib archives are
  std::vector<std::string> link_libraries;        ///< lib's archives and third-party libraries
  /// -fuse-ld=gold where binutils' gold linker is installed: it links a harness with a third of the
  /// default linker's CPU time (issue 20); empty, the compiler's default linker.
  std::vector<std::string> link_flags;
  std::string dynamics_library;                   ///< whose symbols a submission may not use
  std::string exercises_dir;                      ///< the official exercises/ folder
  std::string cases_dir;                          ///< autograder/cases
  std::string solutions_dir;                      ///< solutions/ (absent in the student bundle)
  std::string bin_dir;                            ///< where harness-<name>-solution lives
};

/// The toolchain this grader was built with (or, relocated, found beside the executable).
const Toolchain& toolchain();

struct BuildResult {
  bool ok = false;
  std::string stage;        ///< "files", "compile", "symbols", "link"
  std::string message;      ///< what went wrong, for the student, trimmed
  std::string binary;       ///< the harness executable when ok
  double seconds = 0;
  /// Of seconds (wall, each tool a sandboxed process): the compiler and assembler, the checks of
  /// the objects (readelf, the assembly scan), the link.
  double compile_seconds = 0, check_seconds = 0, link_seconds = 0;
  /// Taken from the build cache (build_cache.hpp): built before from the very same files.
  bool from_cache = false;
};

/// Builds submission_dir's files for the assignment in work_dir (created by the caller), or takes
/// the harness of an earlier build of the same files from the build cache when it is on.
BuildResult build_submission(const Assignment& assignment, const std::string& submission_dir,
                             const std::string& work_dir);

/// The compiler's command for one of a submission's files, as build_submission runs it inside its
/// sandbox: the fixed flags, the official header first (-iquote), the toolchain's headers, the
/// precompiled header, gcc's dependency list (-MD) into deps_file, and -c (-S with to_assembly)
/// of source into output. The grade bench runs it bare, as its peer that the machine's speed
/// moves alike.
std::vector<std::string> compile_command(const Assignment& assignment, const std::string& source,
                                         const std::string& output, const std::string& deps_file, bool to_assembly);

/// The files gcc's -MD list (deps_file) says a compile read, its source first; the rule's target
/// is left out, escaped spaces are kept.
std::vector<std::string> compile_dependencies(const std::string& deps_file);

/// Undefined symbols of an object file that a submission may not use, with the reason for each:
/// lib's dynamics, calls no exercise needs (system, fork, ...), and the assignment's own
/// forbidden calls (forbidden_calls.hpp; every overload of each function named). The object's
/// symbols are read with readelf (build_submission runs it once for this and forbidden_sections).
std::vector<std::string> forbidden_symbols(const std::string& object_file,
                                           const std::vector<ForbiddenCall>& assignment_calls = {});

/// The symbols an archive defines as nm --defined-only --extern-only lists them with the types
/// T W D B R V (global or weak, in a section of the program's image, not an ifunc), from readelf
/// -SsW's output for the archive (each member's section headers and symbol table).
std::set<std::string> archive_defined_symbols(const std::string& readelf_text);

/// Reads what the symbol checks compare against (lib's dynamics archive, by readelf) into this
/// process: a batch calls it before it forks, so that no grading process runs readelf on it again.
void read_symbol_checks();

/// The submission's own assembly in gcc's output for it (asm statements, file-reading or
/// text-building directives), described; empty when there is none.
std::string own_assembly(const std::string& assembly_file);

/// What in an object file would run before the harness seals itself (a .preinit_array entry,
/// an ifunc), with the reason for each.
std::vector<std::string> forbidden_sections(const std::string& object_file);

}  // namespace dynlab::grader
