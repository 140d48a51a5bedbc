# solutions/: the model answers, behind the exercises' headers. Each is built into the same
# harness as a submission (build/bin/harness-<name>-solution): make-cases computes the reference
# outputs with it, and solutions_tests checks every answer against lib. A package holds only its
# own assignment's answer (DYNLAB_SOLVED_ASSIGNMENTS).
foreach(name ${DYNLAB_SOLVED_ASSIGNMENTS})
  dynlab_assignment_stem(${name} stem)
  add_library(dynlab_solution_${stem} STATIC ${name}/${stem}.cpp)
  target_include_directories(dynlab_solution_${stem} PUBLIC ${PROJECT_SOURCE_DIR}/exercises/${name})
  target_link_libraries(dynlab_solution_${stem} PUBLIC dynlab_exercise_common PRIVATE dynlab_warnings)
  add_executable(harness-${name}-solution ${name}/${stem}.cpp)
  target_include_directories(harness-${name}-solution PRIVATE ${PROJECT_SOURCE_DIR}/exercises/${name})
  target_link_libraries(harness-${name}-solution PRIVATE dynlab_harness_main dynlab_harness_${stem} dynlab_exercise_common dynlab_warnings)
endforeach()

file(GLOB solution_tests CONFIGURE_DEPENDS tests/*_test.cpp)
if(solution_tests AND DYNLAB_TESTS)
  set(solution_libs dynlab::dynlab)
  foreach(name ${DYNLAB_SOLVED_ASSIGNMENTS})
    dynlab_assignment_stem(${name} stem)
    list(APPEND solution_libs dynlab_solution_${stem})
  endforeach()
  dynlab_add_tests(solutions_tests SOURCES ${solution_tests} ${PROJECT_SOURCE_DIR}/lib/tests/support/test_support.cpp
                   LIBS ${solution_libs})
  target_include_directories(solutions_tests PRIVATE ${PROJECT_SOURCE_DIR}/lib/tests/support)
  target_link_libraries(solutions_tests PRIVATE dynlab_examples)  # the timed trajectory's durations
  foreach(name ${DYNLAB_SOLVED_ASSIGNMENTS})
    target_include_directories(solutions_tests PRIVATE ${PROJECT_SOURCE_DIR}/exercises/${name})
  endforeach()
endif()
