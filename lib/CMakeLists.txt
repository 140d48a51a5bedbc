# lib/: the one home of the mathematics, in three layers whose arrows point down only, on the
# support layer:
#   dynlab_support  <-  dynlab_model  <-  dynlab_kinematics  <-  dynlab_dynamics  <-  dynlab_examples
# dynlab_examples is the course content above the mathematics: the worked examples, defined once
# with their provenance, for lessons, figures and the workbook (lib's own layers never use it).
# Each layer's sources are the files under src/<layer>/ (one algorithm per file); its tests are
# tests/<layer>/*_test.cpp, one test binary per layer.

set(DYNLAB_MODELS_DIR ${CMAKE_CURRENT_SOURCE_DIR}/models)

# The support layer under them all (no mathematics): files and the one atomic write, the XML
# scaffold (one file:line:column rule), the one markup escape, base64, number parsing. Every room
# that writes or reads files uses it.
file(GLOB support_sources CONFIGURE_DEPENDS src/util/*.cpp)
add_library(dynlab_support STATIC ${support_sources})
target_include_directories(dynlab_support PUBLIC include)
# It also holds the one number display policy (util/number_format) and the one header-only
# Eigen<->JSON codec (util/eigen_json.hpp), hence Eigen and nlohmann-json.
target_link_libraries(dynlab_support PUBLIC pugixml::pugixml Eigen3::Eigen nlohmann_json::nlohmann_json
                      PRIVATE fmt::fmt dynlab_warnings)

file(GLOB model_sources CONFIGURE_DEPENDS src/types.cpp src/model/*.cpp)
add_library(dynlab_model STATIC ${model_sources})
target_include_directories(dynlab_model PUBLIC include)
target_link_libraries(dynlab_model PUBLIC Eigen3::Eigen dynlab_support PRIVATE pugixml::pugixml fmt::fmt dynlab_warnings)
target_compile_definitions(dynlab_model PRIVATE DYNLAB_DEFAULT_MODELS_DIR="${DYNLAB_MODELS_DIR}")

file(GLOB kinematics_sources CONFIGURE_DEPENDS src/kinematics/*.cpp)
add_library(dynlab_kinematics STATIC ${kinematics_sources})
target_link_libraries(dynlab_kinematics PUBLIC dynlab_model PRIVATE fmt::fmt dynlab_warnings)

file(GLOB dynamics_sources CONFIGURE_DEPENDS src/dynamics/*.cpp)
add_library(dynlab_dynamics STATIC ${dynamics_sources})
target_link_libraries(dynlab_dynamics PUBLIC dynlab_kinematics PRIVATE fmt::fmt Boost::boost dynlab_warnings)

file(GLOB examples_sources CONFIGURE_DEPENDS src/examples/*.cpp)
add_library(dynlab_examples STATIC ${examples_sources})
target_link_libraries(dynlab_examples PUBLIC dynlab_dynamics PRIVATE dynlab_warnings)

foreach(layer model kinematics dynamics)
  target_precompile_headers(dynlab_${layer} PRIVATE <Eigen/Dense> <string> <vector>)
endforeach()

add_library(dynlab_lib INTERFACE)
target_link_libraries(dynlab_lib INTERFACE dynlab_dynamics)
add_library(dynlab::dynlab ALIAS dynlab_lib)

# The support layer's own tests (tests/util): the number policy, the JSON codec, and the check
# that no second number formatter appears in the rooms.
file(GLOB util_tests CONFIGURE_DEPENDS tests/util/*_test.cpp)
if(util_tests AND DYNLAB_TESTS)
  dynlab_add_tests(util_tests SOURCES ${util_tests} LIBS dynlab_support)
endif()

foreach(layer model kinematics dynamics examples)
  file(GLOB tests CONFIGURE_DEPENDS tests/${layer}/*_test.cpp)
  if(tests AND DYNLAB_TESTS)
    dynlab_add_tests(${layer}_tests SOURCES ${tests} tests/support/test_support.cpp
                     LIBS dynlab_${layer})
    target_include_directories(${layer}_tests PRIVATE tests/support)
  endif()
endforeach()
