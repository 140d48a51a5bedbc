# tools/: the command-line layer shared by every executable (robot/vector options, toolbox-style
# tables, JSON, exit codes) and the dynlab calculator.
add_library(dynlab_cli STATIC common/src/cli.cpp common/src/completion.cpp common/src/format.cpp
                              common/src/input_policy.cpp)
target_include_directories(dynlab_cli PUBLIC common/include)
target_link_libraries(dynlab_cli PUBLIC dynlab_model CLI11::CLI11 nlohmann_json::nlohmann_json fmt::fmt
                      PRIVATE dynlab_warnings)

# --student and --course-secret (the students' own worked examples): apart from dynlab_cli, so that
# only the rooms that print or grade an example link the examples and libcrypto.
add_library(dynlab_cli_student STATIC common/src/student.cpp)
target_link_libraries(dynlab_cli_student PUBLIC dynlab_cli dynlab_examples PRIVATE dynlab_warnings)

add_executable(dynlab dynlab/main.cpp dynlab/model_commands.cpp dynlab/dynamics_commands.cpp)
target_link_libraries(dynlab PRIVATE dynlab_cli dynlab::dynlab dynlab_warnings)
target_precompile_headers(dynlab PRIVATE <Eigen/Dense> <CLI/CLI.hpp> <nlohmann/json.hpp>)

file(GLOB tool_tests CONFIGURE_DEPENDS tests/*_test.cpp)
if(tool_tests AND DYNLAB_TESTS)
  dynlab_add_tests(tools_tests SOURCES ${tool_tests} tests/run_support.cpp LIBS dynlab_cli)
  add_dependencies(tools_tests dynlab)
endif()
if(DYNLAB_TESTS)
  add_test(NAME "bash completion: dynlab r<TAB> offers rne"
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/tests/check-completion $<TARGET_FILE:dynlab>)
endif()
