# workbook/: the printable A4 workbook of Lecture 14 (student and instructor editions), laid out with
# Cairo + Pango; every number in it is computed by lib while it is built, figures come from
# dynlab_figures, the exercise list from the grader, the ethics scenarios from dynlab_ethics.
set(workbook_extra_libs "")
set(workbook_defs "")
if(TARGET dynlab_ethics)
  list(APPEND workbook_extra_libs dynlab_ethics)
  list(APPEND workbook_defs DYNLAB_WORKBOOK_HAVE_ETHICS=1)
endif()

# The exercise list comes from the grader's assignment table (dynlab_grader).
add_library(dynlab_workbook STATIC src/document.cpp src/content.cpp src/expected.cpp)
target_include_directories(dynlab_workbook PUBLIC include PRIVATE src)
target_link_libraries(dynlab_workbook PUBLIC dynlab::dynlab
                      PRIVATE dynlab_grader dynlab_figures dynlab_examples ${workbook_extra_libs}
                              PkgConfig::CAIRO PkgConfig::PANGOCAIRO dynlab_warnings)
target_compile_definitions(dynlab_workbook PRIVATE ${workbook_defs})

add_executable(workbook src/main.cpp)
target_link_libraries(workbook PRIVATE dynlab_workbook dynlab_cli dynlab_warnings)

if(DYNLAB_TESTS)
  dynlab_add_tests(workbook_tests SOURCES tests/workbook_test.cpp
                   LIBS PkgConfig::CAIRO dynlab_workbook dynlab_grader dynlab_examples)
  add_dependencies(workbook_tests workbook)
endif()
