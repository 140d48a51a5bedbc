cmake_minimum_required(VERSION 3.25)
project(dynlab VERSION 0.1.0 DESCRIPTION "Courseware for manipulator dynamics and ethics in robotics"
        LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
# Archives through GCC's ar and ranlib wrappers, which name GCC's own LTO plugin: plain ar and
# ranlib load every plugin in /usr/lib/bfd-plugins, and Debian's LLVMgold there brings in all of
# libLLVM, 70-100 ms a call against 3-30 ms (issue 20: about 55 calls in the Gradescope image's
# build and as many in the package test's). The archives are the same.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_AR AND CMAKE_CXX_COMPILER_RANLIB)
  set(CMAKE_AR ${CMAKE_CXX_COMPILER_AR})
  set(CMAKE_RANLIB ${CMAKE_CXX_COMPILER_RANLIB})
endif()
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
set(DYNLAB_PRESET "" CACHE STRING "The preset this tree was configured with (scripts/ use it)")
option(DYNLAB_WERROR "Treat warnings as errors (CI)" OFF)
option(DYNLAB_SANITIZE "Build with address and undefined-behaviour sanitizers" OFF)

# Everything lands in build/bin and build/lib, whatever folder defines it.
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  # Precompiled headers and ccache get along only when ccache ignores the PCH's timestamp. The
  # setting must reach every compiler call, so it travels in the launcher: set(ENV{...}) here would
  # hold only while CMake configures, and every call was "could not use precompiled header".
  # CCACHE_BASEDIR makes every path under the source tree relative in what ccache hashes, so a
  # build of the same sources in another folder (the package test's lib build, the Gradescope
  # image's build in its unpacked zip, another clone) hits this build's entries.
  # CCACHE_INODECACHE: a precompiled header is about 100 MB, and ccache hashed all of it again for
  # every compile that includes it, 0.5 s of each cache hit that otherwise takes 0.1 s (issue 20);
  # the inode cache keeps a file's hash while its inode, size and times stay, and changes no key.
  # The variables travel through coreutils' env, not `cmake -E env`: cmake starts in 30-40 ms,
  # env in 1, and the Gradescope image's build alone makes 170 compiler calls (issue 20).
  find_program(DYNLAB_ENV_PROGRAM env REQUIRED)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${DYNLAB_ENV_PROGRAM}
      "CCACHE_SLOPPINESS=pch_defines,time_macros,include_file_mtime,include_file_ctime"
      "CCACHE_BASEDIR=${PROJECT_SOURCE_DIR}" "CCACHE_INODECACHE=true" ${CCACHE_PROGRAM})
endif()

# Each room adds itself when it has a CMakeLists.txt; the order follows the layers.
# -DDYNLAB_ROOMS="lib;tools" builds a subset (faster while working on the lower layers).
set(DYNLAB_ROOMS "lib;tools;figures;lessons;exercises;solutions;ethics;autograder;workbook;bench;python"
    CACHE STRING "The top-level folders to build, in layer order")
# Only the rooms built find their dependencies (-DDYNLAB_ROOMS=lib needs Eigen, pugixml, fmt, Boost).
include(GNUInstallDirs)
list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(DynlabDependencies)
include(DynlabWarnings)
include(DynlabTesting)
include(DynlabAssignments)

enable_testing()

foreach(room ${DYNLAB_ROOMS})
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${room}/CMakeLists.txt)
    add_subdirectory(${room})
  endif()
endforeach()
include(DynlabVersion)    # dynlab/version.hpp, from project(VERSION)
include(DynlabManPages)  # man pages, bash completions, the --version test: after every executable

# install(), the exported CMake package (find_package(dynlab)), dynlab.pc and the .deb (CPack).
include(DynlabInstall)

# The archive an instructor hands out (build/dynlab-student.tar.gz): exercises, visible cases,
# lessons, the grader in student mode, the workbook's student edition. Defined after every room so
# that it can depend on whichever of them this tree builds.
if(TARGET grade AND TARGET lessons)
  set(bundle_deps grade dynlab lessons exercises ${DYNLAB_HARNESS_TARGETS} dynlab_dynamics dynlab_kinematics
      dynlab_model dynlab_support dynlab_location_build_tree)
  if(TARGET workbook)
    list(APPEND bundle_deps workbook)
  endif()
  if(TARGET ethics-reflection)
    list(APPEND bundle_deps ethics-reflection)
  endif()
  # What each known mistake outputs on the visible cases only (never the hidden ones, never the
  # variant's change), so the bundle's grader names a mistake as the course grader does.
  set(variant_outputs)
  file(GLOB fingerprint_folders LIST_DIRECTORIES true ${PROJECT_SOURCE_DIR}/autograder/fingerprints/*)
  foreach(folder ${fingerprint_folders})
    get_filename_component(name ${folder} NAME)
    file(GLOB changes CONFIGURE_DEPENDS ${folder}/*.change)
    file(GLOB model_answer CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/solutions/${name}/*)
    set(file ${CMAKE_BINARY_DIR}/variant-outputs/${name}.visible.json)
    # The variants' builds stay in build/variant-builds (never in the bundle): the fingerprints test
    # grades each variant as a submission with them instead of compiling all of them again.
    set(builds ${CMAKE_BINARY_DIR}/variant-builds/${name})
    add_custom_command(OUTPUT ${file}
                       COMMAND ${CMAKE_COMMAND} -E rm -rf ${builds}
                       COMMAND grade --assignment ${name} --cases visible --quiet --write-variant-outputs ${file}
                               --keep-variant-builds ${builds}
                       DEPENDS grade ${DYNLAB_HARNESS_TARGETS} ${CMAKE_BINARY_DIR}/autograder/pch/grader_pch.hpp.gch
                               ${changes} ${model_answer} ${PROJECT_SOURCE_DIR}/autograder/cases/${name}/visible.xml
                       COMMENT "The known mistakes' outputs on ${name}'s visible cases" VERBATIM)
    list(APPEND variant_outputs ${file})
  endforeach()
  add_custom_command(OUTPUT ${CMAKE_BINARY_DIR}/dynlab-student.tar.gz
                     COMMAND ${PROJECT_SOURCE_DIR}/autograder/tools/make-student-bundle ${PROJECT_SOURCE_DIR}
                             ${CMAKE_BINARY_DIR} ${CMAKE_BINARY_DIR}/dynlab-student.tar.gz
                     DEPENDS ${bundle_deps} ${variant_outputs} ${PROJECT_SOURCE_DIR}/autograder/tools/make-student-bundle
                     COMMENT "Writing the student bundle")
  add_custom_target(student-bundle ALL DEPENDS ${CMAKE_BINARY_DIR}/dynlab-student.tar.gz)
  if(TARGET autograder_tests)
    add_dependencies(autograder_tests student-bundle)
  endif()
endif()

# One definition each (the PDF engine, the HTML page builder, the escape, the atomic write, the
# XML reader, the number formatter, the Eigen-JSON codec): a second one anywhere fails this test.
if(DYNLAB_TESTS)
  add_test(NAME "one definition each" COMMAND ${PROJECT_SOURCE_DIR}/scripts/check-one-definition)
  # Issue 16, over every executable: the input policy's seeded fuzz test, and every writer against
  # a link, a read-only file and a FIFO.
  if(TARGET grade AND TARGET workbook AND TARGET figures AND TARGET lessons AND TARGET ethics-reflection)
    add_test(NAME "fuzz inputs" COMMAND ${PROJECT_SOURCE_DIR}/scripts/fuzz-inputs ${CMAKE_BINARY_DIR})
    add_test(NAME "writers refuse what is not theirs" COMMAND ${PROJECT_SOURCE_DIR}/scripts/check-writers ${CMAKE_BINARY_DIR})
    # Issue 17: the class report, a student report and the ethics summary in chromium (headless): no
    # console message, nothing wider than 1280 or 390 px. Skipped, and says so, without chromium (scripts/install-deps installs it).
    add_test(NAME "pages in a browser" COMMAND ${PROJECT_SOURCE_DIR}/scripts/check-pages-in-browser
                                               ${PROJECT_SOURCE_DIR} ${CMAKE_BINARY_DIR})
    set_tests_properties("pages in a browser" PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 900 LABELS browser)
    set_tests_properties("fuzz inputs" "writers refuse what is not theirs" "pages in a browser"
                         PROPERTIES ENVIRONMENT "MESA_SHADER_CACHE_DIR=${DYNLAB_TEST_SHADER_CACHE}")
    # Its batch grades newton-euler's samples and model answer, which the autograder's tests grade
    # too: with the suite's build cache each is compiled once per run, not twice (issue 20).
    if(DYNLAB_SUITE_BUILD_CACHE)
      set_property(TEST "pages in a browser" APPEND PROPERTY ENVIRONMENT "DYNLAB_GRADER_BUILD_CACHE=${DYNLAB_SUITE_BUILD_CACHE}")
      set_property(TEST "pages in a browser" APPEND PROPERTY FIXTURES_REQUIRED grader-build-cache)
    endif()
  endif()
endif()

# Last, after every test is registered: the slow tests' costs, so that ctest -j2 starts them first
# (tests/CMakeLists.txt). Its check expects the whole course's tests, so only the whole build adds it.
if(DYNLAB_TESTS AND EXISTS ${PROJECT_SOURCE_DIR}/tests/CMakeLists.txt AND TARGET grade AND TARGET workbook
   AND TARGET figures AND TARGET lessons AND TARGET ethics-reflection)
  add_subdirectory(tests ${CMAKE_BINARY_DIR}/test-costs)  # build/tests holds the test programs
endif()
