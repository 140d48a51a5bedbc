# workbook/: the printable A4 workbook of Lecture 14 (student and instructor editions), laid out with
# the presentation layer's document engine (figures/document); every number in it is computed by lib while it is built, figures come from
# dynlab_figures, the exercise list from the grader, the ethics scenarios from dynlab_ethics.
set(workbook_extra_libs "")
set(workbook_defs "")
if(TARGET dynlab_ethics)
  list(APPEND workbook_extra_libs dynlab_ethics)
  list(APPEND workbook_defs DYNLAB_WORKBOOK_HAVE_ETHICS=1)
endif()

# The exercise list comes from the grader's assignment table (dynlab_grader).
# The chapters (src/chapters/) print the numbers of one computed-numbers module (src/numbers.cpp)
# and are laid out with the presentation layer's document engine (dynlab_document).
file(GLOB workbook_chapters CONFIGURE_DEPENDS src/chapters/*.cpp)
add_library(dynlab_workbook STATIC src/workbook.cpp src/writer.cpp src/numbers.cpp src/figures.cpp
                                   src/front_matter.cpp src/expected.cpp src/class_answers.cpp
                                   ${workbook_chapters})
target_include_directories(dynlab_workbook PUBLIC include PRIVATE src)
target_link_libraries(dynlab_workbook PUBLIC dynlab::dynlab
                      PRIVATE dynlab_document dynlab_grader dynlab_figures dynlab_examples
                              ${workbook_extra_libs} dynlab_warnings)
target_compile_definitions(dynlab_workbook PRIVATE ${workbook_defs})

add_executable(workbook src/main.cpp)
# --roster reads the grader's roster CSV (the one reader, as grade --batch --roster does); the
# workbook already takes its exercise list and expected answers from the grader.
target_link_libraries(workbook PRIVATE dynlab_workbook dynlab_grader dynlab_cli_student dynlab_examples
                      dynlab_warnings)
# --edition instructor --student ID prints the student's own cases, which the model answers'
# harnesses compute (as for make-cases and grade).
foreach(name ${DYNLAB_SOLVED_ASSIGNMENTS})
  add_dependencies(workbook harness-${name}-solution)
endforeach()

if(DYNLAB_TESTS)
  dynlab_add_tests(workbook_tests SOURCES tests/workbook_test.cpp tests/workbook_student_test.cpp tests/polish_test.cpp
                   LIBS PkgConfig::CAIRO dynlab_workbook dynlab_grader dynlab_examples)
  # make-cases --student is the independent check of the instructor edition's --student answers,
  # which need the model answers' harnesses (as make-cases and grade do).
  add_dependencies(workbook_tests workbook make-cases)
  foreach(name ${DYNLAB_SOLVED_ASSIGNMENTS})
    add_dependencies(workbook_tests harness-${name}-solution)
  endforeach()
  # The lecture's editions, the class's roster edition and one student's two editions (--both
  # --student) are each rendered once per ctest run, and read by every test tagged with the
  # fixture's name (tests/fixture_folder.hpp).
  include(DynlabTestFixtures)
  dynlab_test_fixture(workbook_tests FIXTURE workbook-editions
                      SETUP "setup: the lecture's two editions, rendered once for the suite")
  dynlab_test_fixture(workbook_tests FIXTURE workbook-roster
                      SETUP "setup: the class's roster edition, rendered once for the suite")
  dynlab_test_fixture(workbook_tests FIXTURE workbook-student
                      SETUP "setup: student s1234567's two editions and cases, made once for the suite")
endif()
