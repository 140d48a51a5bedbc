# dynlab_add_tests(NAME SOURCES ... LIBS ... [TIMEOUT seconds] [PROPERTIES name value ...]): one
# Catch2 test binary per component, registered with ctest through catch_discover_tests, each of its
# tests with the PROPERTIES given (single values: a list would be split). Catch2's main is Debian's precompiled Catch2WithMain, and the
# heavy headers (Eigen, Catch2) are precompiled per test binary (a PCH cannot be shared between a
# -fPIC library and -fPIE executables).
if(DYNLAB_TESTS)
  include(Catch)
endif()
# Mesa's shader cache: off for users (render3d's settle_shader_cache leaves no trace in ~/.cache),
# but the suite's rendering processes share one folder in the build tree, so that the shaders one
# test process compiled are taken by every later one (about 0.4 s of CPU each) instead of compiled
# again. Every test gets MESA_SHADER_CACHE_DIR=${DYNLAB_TEST_SHADER_CACHE}.
set(DYNLAB_TEST_SHADER_CACHE ${CMAKE_BINARY_DIR}/tests/mesa-shader-cache)


function(dynlab_add_tests name)
  cmake_parse_arguments(ARG "" "TIMEOUT" "SOURCES;LIBS;PROPERTIES" ${ARGN})
  if(NOT ARG_TIMEOUT)
    set(ARG_TIMEOUT 300)
  endif()
  # The source and build trees' paths reach the tests through one small library
  # (tests/test_paths.hpp), so that no test file's compile names them and ccache answers a clone's.
  if(NOT TARGET dynlab_test_paths)
    add_library(dynlab_test_paths STATIC ${PROJECT_SOURCE_DIR}/tests/test_paths.cpp)
    target_compile_definitions(dynlab_test_paths PRIVATE DYNLAB_TEST_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                                         DYNLAB_TEST_BINARY_DIR="${CMAKE_BINARY_DIR}")
    target_link_libraries(dynlab_test_paths PRIVATE dynlab_warnings)
  endif()
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} Catch2::Catch2WithMain Eigen3::Eigen dynlab_warnings
                        dynlab_test_paths)
  # tests/ holds the headers every test binary may share (fixture_folder.hpp, shell_output.hpp,
  # test_paths.hpp).
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests)
  # One precompiled header for every test binary: the first one registered makes it, the others
  # reuse it (each made its own: about 5.5 s of CPU and 110 MB apiece on a clean build, 20 of them
  # with lib's). Their flags agree (-O1, -fPIE; definitions such as FMT_SHARED differ only where
  # the precompiled headers never read them); a header gcc could not use
  # would be a -Winvalid-pch warning, an error under the ci preset. -pthread on every test binary:
  # the ones that link glib or cairo get it from pkg-config, and the _REENTRANT it defines must be
  # the same for all of them.
  target_compile_options(${name} PRIVATE -pthread)
  target_link_options(${name} PRIVATE -pthread)
  get_property(donor GLOBAL PROPERTY DYNLAB_TEST_PCH_DONOR)
  if(donor)
    target_precompile_headers(${name} REUSE_FROM ${donor})
  else()
    target_precompile_headers(${name} PRIVATE <catch2/catch.hpp> <Eigen/Dense> <string> <vector>)
    set_property(GLOBAL PROPERTY DYNLAB_TEST_PCH_DONOR ${name})
  endif()
  # Tests need correct code, not fast code: -O1 compiles the Catch2- and Eigen-heavy test files
  # markedly faster than Release's -O3 (the code under test is lib's, built as configured).
  target_compile_options(${name} PRIVATE $<$<CONFIG:Release>:-O1>)
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
  # --warn NoTests: a ctest test whose name Catch2 matches no test case (a name with ";", which
  # CMake splits) fails, instead of passing with "No tests ran".
  # Each test takes one of the machine's cores (RESOURCE_GROUPS, tests/resources.json), except a
  # test tagged [waits]: it spends most of its time waiting out a submission's timeout, and takes the
  # one "waiting" slot instead, so that it runs beside two others (tests/CMakeLists.txt).
  # (~[.]: a fixture's hidden setup is a test of its own, cmake/DynlabTestFixtures.cmake.)
  foreach(kind IN ITEMS "~[.]~[waits];cores:1" "[waits];waiting:1")
    list(GET kind 0 spec)
    list(GET kind 1 resource)
    catch_discover_tests(${name} TEST_PREFIX "${name}: " TEST_SPEC "${spec}" EXTRA_ARGS --warn NoTests
                         PROPERTIES ENVIRONMENT "MESA_SHADER_CACHE_DIR=${DYNLAB_TEST_SHADER_CACHE}" TIMEOUT ${ARG_TIMEOUT}
                                    RESOURCE_GROUPS ${resource} ${ARG_PROPERTIES})
  endforeach()
endfunction()
