# The suite as a whole: which tests ctest starts first. `ctest -j2` starts tests in descending
# COST. After a run it takes each test's time from build/Testing/Temporary/CTestCostData.txt, but a
# clean clone (CI) has none: every cost is 0, tests start in the order they were registered, and a
# slow one registered late (the top-level script tests come after every room's) runs alone at the
# end. costs.txt gives the slow tests their cost. It is read when ctest runs, after every room's
# tests are registered (catch_discover_tests registers its tests then), which is why this folder is
# added last.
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
