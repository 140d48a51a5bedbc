# ethics/: the reflection module of Lecture 14. Data (scenarios/, data/) is read at run time from
# this folder (DYNLAB_ETHICS_DIR or --data override it); dynlab_ethics holds the loading, grading,
# session, export and summary code the tool and (later) the autograder call.
# The figures are drawn with figures/plot2d, the PDF laid out with figures/document. Built without the figures room (-DDYNLAB_ROOMS=
# "lib;tools;ethics"), plot2d alone is added from its own folder.
if(NOT TARGET dynlab_plot2d)
  add_subdirectory(${PROJECT_SOURCE_DIR}/figures/plot2d ${CMAKE_BINARY_DIR}/figures/plot2d)
endif()
if(NOT TARGET dynlab_document)  # the reflection PDF's document engine, likewise
  add_subdirectory(${PROJECT_SOURCE_DIR}/figures/document ${CMAKE_BINARY_DIR}/figures/document)
endif()
if(NOT TARGET dynlab_html)  # the class summary's page builder, likewise
  add_subdirectory(${PROJECT_SOURCE_DIR}/figures/html ${CMAKE_BINARY_DIR}/figures/html)
endif()

file(GLOB ethics_sources CONFIGURE_DEPENDS src/*.cpp)
add_library(dynlab_ethics STATIC ${ethics_sources})
target_include_directories(dynlab_ethics PUBLIC include PRIVATE src)
target_link_libraries(dynlab_ethics PUBLIC dynlab::dynlab
                      PRIVATE dynlab_plot2d dynlab_document dynlab_html pugixml::pugixml fmt::fmt nlohmann_json::nlohmann_json
                              PkgConfig::CAIRO PkgConfig::PANGOCAIRO dynlab_warnings)
# The source tree's path on the one file that reads it (catalogue.cpp): on the target it was on every
# file's command line, and none of them was a ccache hit in another clone.
set_source_files_properties(src/catalogue.cpp PROPERTIES
                            COMPILE_DEFINITIONS "DYNLAB_ETHICS_DEFAULT_DIR=\"${CMAKE_CURRENT_SOURCE_DIR}\"")

add_executable(ethics-reflection tools/main.cpp)
target_link_libraries(ethics-reflection PRIVATE dynlab_ethics dynlab_cli dynlab_warnings)

file(GLOB ethics_tests CONFIGURE_DEPENDS tests/*_test.cpp)
if(ethics_tests AND DYNLAB_TESTS)
  dynlab_add_tests(ethics_tests SOURCES ${ethics_tests} tests/support.cpp LIBS dynlab_ethics)
  # the summary test compares stylesheets; the scenario test works the torque limits out with the examples
  target_link_libraries(ethics_tests PRIVATE dynlab_html dynlab_examples)
  add_dependencies(ethics_tests ethics-reflection)
endif()
