# The suite as a whole: which tests ctest starts first, and how many run at once.
#
# Order: `ctest` starts tests in descending COST. After a run it takes each test's time from
# build/Testing/Temporary/CTestCostData.txt, but a clean clone (CI) has none: every cost is 0, tests
# start in the order they were registered, and a slow one registered late (the top-level script
# tests come after every room's) runs alone at the end. costs.txt gives the slow tests their cost.
#
# How many at once: the test presets run up to 3 tests with the resources of resources.json, 2
# "cores" and 1 "waiting" slot. Every test takes a core, except the few Catch2 tests tagged [waits]
# (cmake/DynlabTesting.cmake): they spend most of their time waiting out a submission's timeout, and
# take the waiting slot instead, so that they run beside two others rather than leave a core idle
# (a third test that needs a core only made the two others slower, issue 20). Without a resource
# spec (a plain `ctest -jN`) ctest ignores the resources.
#
# The costs are read when ctest runs, after every room's tests are registered (catch_discover_tests
# registers its tests then), which is why this folder is added last.
set(costs ${CMAKE_CURRENT_SOURCE_DIR}/costs.txt)
set(script ${CMAKE_CURRENT_BINARY_DIR}/test-costs.cmake)
file(WRITE ${script}
     "file(STRINGS [==[${costs}]==] lines REGEX \"^[0-9]\")\n"
     "foreach(line IN LISTS lines)\n"
     "  string(REGEX MATCH \"^([0-9.]+)[ \\t]+(.+)$\" matched \"\${line}\")\n"
     "  set_tests_properties(\"\${CMAKE_MATCH_2}\" PROPERTIES COST \${CMAKE_MATCH_1})\n"
     "endforeach()\n")
set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES ${script})
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${costs})
# ctest ignores a cost for a name it does not know: a renamed test would silently lose its place.
add_test(NAME "every test named in tests/costs.txt exists"
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check-costs ${costs} ${CMAKE_BINARY_DIR})
set_tests_properties("every test named in tests/costs.txt exists" PROPERTIES RESOURCE_GROUPS cores:1)

# A core for every test added by add_test, written into the script too (set_tests_properties here
# reaches only this folder's tests); the rooms' test programs give their Catch2 tests one in
# cmake/DynlabTesting.cmake.
function(dynlab_tests_taking_a_core dir)
  if(NOT dir STREQUAL CMAKE_CURRENT_SOURCE_DIR)  # this folder's one test has its core above
    get_property(tests DIRECTORY ${dir} PROPERTY TESTS)
    foreach(test IN LISTS tests)
      file(APPEND ${script} "set_tests_properties([==[${test}]==] PROPERTIES RESOURCE_GROUPS cores:1)\n")
    endforeach()
  endif()
  get_property(subdirs DIRECTORY ${dir} PROPERTY SUBDIRECTORIES)
  foreach(sub IN LISTS subdirs)
    dynlab_tests_taking_a_core(${sub})
  endforeach()
endfunction()
dynlab_tests_taking_a_core(${PROJECT_SOURCE_DIR})
