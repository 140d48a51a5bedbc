# lessons/: one small executable per lesson; each only presents what lib computes.
add_library(dynlab_lesson STATIC common/lesson.cpp common/commentary.cpp)
target_include_directories(dynlab_lesson PUBLIC common)
target_link_libraries(dynlab_lesson PUBLIC dynlab_cli_student dynlab::dynlab dynlab_examples PRIVATE dynlab_warnings)
if(TARGET dynlab_figures)
  target_link_libraries(dynlab_lesson PRIVATE dynlab_figures)
  target_compile_definitions(dynlab_lesson PRIVATE DYNLAB_HAVE_FIGURES=1)
endif()

file(GLOB lesson_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
set(lesson_targets "")
foreach(source ${lesson_sources})
  get_filename_component(stem ${source} NAME_WE)
  string(REPLACE "_" "-" name "lesson-${stem}")
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE dynlab_lesson dynlab_warnings)
  list(APPEND lesson_targets ${name})
endforeach()
add_custom_target(lessons DEPENDS ${lesson_targets})

file(GLOB lesson_tests CONFIGURE_DEPENDS tests/*_test.cpp)
if(lesson_tests AND DYNLAB_TESTS)
  dynlab_add_tests(lessons_tests SOURCES ${lesson_tests} tests/lesson_figures.cpp
                                         ${PROJECT_SOURCE_DIR}/tools/tests/run_support.cpp
                   LIBS nlohmann_json::nlohmann_json dynlab_examples)
  target_include_directories(lessons_tests PRIVATE ${PROJECT_SOURCE_DIR}/tools/tests)
  # Each lesson's figures as defined, and the generator's, made once per ctest run and read by the
  # tests tagged [lesson-figures] (tests/lesson_figures.cpp).
  include(DynlabTestFixtures)
  dynlab_test_fixture(lessons_tests FIXTURE lesson-figures
                      SETUP "setup: each lesson's figures and the generator's, made once for the suite")
  add_dependencies(lessons_tests lessons)
  if(TARGET figures)
    add_dependencies(lessons_tests figures)  # the lessons' figures are compared with the generator's
  endif()
endif()
