# dynlab_test_fixture(TARGET FIXTURE SETUP): one expensive output (a render, a program's figures)
# made once per ctest run and read by every test of TARGET that needs it, as a CTest fixture.
#
# - SETUP is the name of a hidden Catch2 test case of TARGET (tagged "[.]") that writes the output
#   into <build>/tests/fixtures/FIXTURE. It is registered as the test "TARGET:SETUP" with
#   FIXTURES_SETUP FIXTURE.
# - Every test case of TARGET tagged [FIXTURE] gets FIXTURES_REQUIRED FIXTURE (so that
#   `ctest -R <one test>` runs the setup first), and the fixture's folder is added to its
#   environment variable DYNLAB_TEST_FIXTURES (a ':' list of the fixtures' folders it may read).
#   Run outside ctest, or without the tag, the test makes its own output, as it did before.
#
# The tagged tests are known only when ctest runs (catch_discover_tests lists them after the build),
# so a script in the directory's TEST_INCLUDE_FILES asks the test program for them then, and adds
# the fixture to any it already requires (a test may read several).
set(DYNLAB_TEST_FIXTURES_DIR ${CMAKE_BINARY_DIR}/tests/fixtures)

function(dynlab_test_fixture target)
  cmake_parse_arguments(ARG "" "FIXTURE;SETUP" "" ${ARGN})
  if(NOT ARG_FIXTURE OR NOT ARG_SETUP)
    message(FATAL_ERROR "dynlab_test_fixture(${target}): give FIXTURE and SETUP")
  endif()
  set(folder ${DYNLAB_TEST_FIXTURES_DIR}/${ARG_FIXTURE})
  # Catch2 reads ',', '[' and ']' in a test name on the command line as syntax.
  string(REGEX REPLACE "([],[])" "\\\\\\1" spec "${ARG_SETUP}")
  add_test(NAME "${target}:${ARG_SETUP}" COMMAND ${target} "${spec}" --warn NoTests)
  set_tests_properties("${target}:${ARG_SETUP}" PROPERTIES FIXTURES_SETUP ${ARG_FIXTURE} TIMEOUT 300
                       ENVIRONMENT "MESA_SHADER_CACHE_DIR=${DYNLAB_TEST_SHADER_CACHE};DYNLAB_TEST_FIXTURES=${folder}")
  set(script ${CMAKE_CURRENT_BINARY_DIR}/${target}-fixture-${ARG_FIXTURE}.cmake)
  file(GENERATE OUTPUT ${script} CONTENT
"# The tests of ${target} tagged [${ARG_FIXTURE}] require the fixture ${ARG_FIXTURE}
# (cmake/DynlabTestFixtures.cmake): its setup runs first, and DYNLAB_TEST_FIXTURES names its folder.
if(EXISTS [==[$<TARGET_FILE:${target}>]==])
  execute_process(COMMAND [==[$<TARGET_FILE:${target}>]==] [==[[${ARG_FIXTURE}]]==] --list-test-names-only
                  OUTPUT_VARIABLE names)
  string(REPLACE \"\\n\" \";\" names \"\${names}\")
  foreach(name IN LISTS names)
    if(name STREQUAL \"\")
      continue()
    endif()
    # With what earlier fixtures' scripts gave the test, whether ctest replaces a list property or
    # (as 3.25 does) appends to it: a fixture or folder twice is harmless.
    string(MD5 key \"${target}:\${name}\")
    list(APPEND dynlab_fixtures_\${key} ${ARG_FIXTURE})
    list(APPEND dynlab_fixture_folders_\${key} [==[DYNLAB_TEST_FIXTURES=path_list_append:${folder}]==])
    set_tests_properties(\"${target}:\${name}\" PROPERTIES FIXTURES_REQUIRED \"\${dynlab_fixtures_\${key}}\"
                         ENVIRONMENT_MODIFICATION \"\${dynlab_fixture_folders_\${key}}\")
  endforeach()
endif()
")
  set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES ${script})
endfunction()
