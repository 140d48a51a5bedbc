# lib/: the one home of the mathematics, in three layers whose arrows point down only, on the
# support layer:
#   dynlab_support  <-  dynlab_model  <-  dynlab_kinematics  <-  dynlab_dynamics  <-  dynlab_examples
# dynlab_examples is the course content above the mathematics: the worked examples, defined once
# with their provenance, for lessons, figures and the workbook (lib's own layers never use it).
# Each layer's sources are the files under src/<layer>/ (one algorithm per file); its tests are
# tests/<layer>/*_test.cpp, one test binary per layer.
#
# The four layers are installed and exported (cmake/DynlabInstall.cmake) as dynlab::support,
# dynlab::model, dynlab::kinematics and dynlab::dynamics; the same names are aliases here, for
# projects that add dynlab with add_subdirectory. Their only third-party dependencies are Eigen,
# pugixml, fmt (compiled) and Boost (header-only, inside dynamics' sources).

# Where the shipped models are when nothing else says (load_robot.cpp tries DYNLAB_MODELS_DIR and
# <prefix>/share/dynlab/models beside the running binary first). The answer lives in one tiny
# library with two builds: the build tree's names the source folder, the installed one names the
# install prefix, so an installed libdynlab_model.a never points into a source tree.
add_library(dynlab_location_build_tree STATIC src/location/models_location.cpp)
target_compile_definitions(dynlab_location_build_tree PRIVATE
                           DYNLAB_FALLBACK_MODELS_DIR="${CMAKE_CURRENT_SOURCE_DIR}/models")
add_library(dynlab_location STATIC src/location/models_location.cpp)
target_compile_definitions(dynlab_location PRIVATE
                           DYNLAB_FALLBACK_MODELS_DIR="${CMAKE_INSTALL_FULL_DATADIR}/dynlab/models")
foreach(location dynlab_location_build_tree dynlab_location)
  target_link_libraries(${location} PRIVATE $<BUILD_INTERFACE:dynlab_warnings>)
endforeach()

# The support layer under them all (no mathematics): files and the one atomic write, the XML
# scaffold (one file:line:column rule), the one markup escape, base64, number parsing. Every room
# that writes or reads files uses it.
file(GLOB support_sources CONFIGURE_DEPENDS src/util/*.cpp)
add_library(dynlab_support STATIC ${support_sources})
target_include_directories(dynlab_support PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                                 $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
# It also holds the one number display policy (util/number_format) and the one header-only
# Eigen<->JSON codec (util/eigen_json.hpp), hence Eigen and nlohmann-json. The codec is a header
# no lib source includes: nlohmann-json is optional for lib alone (dynlabConfig adds it when found).
target_link_libraries(dynlab_support PUBLIC pugixml::pugixml Eigen3::Eigen
                      PRIVATE fmt::fmt $<BUILD_INTERFACE:dynlab_warnings>)
if(TARGET nlohmann_json::nlohmann_json)
  target_link_libraries(dynlab_support PUBLIC $<BUILD_INTERFACE:nlohmann_json::nlohmann_json>)
endif()

file(GLOB model_sources CONFIGURE_DEPENDS src/types.cpp src/model/*.cpp)
add_library(dynlab_model STATIC ${model_sources})
target_link_libraries(dynlab_model PUBLIC Eigen3::Eigen dynlab_support
                      PRIVATE pugixml::pugixml fmt::fmt ${CMAKE_DL_LIBS} $<BUILD_INTERFACE:dynlab_warnings>
                              $<BUILD_INTERFACE:dynlab_location_build_tree> $<INSTALL_INTERFACE:dynlab::location>)
target_include_directories(dynlab_model PRIVATE src/location)

file(GLOB kinematics_sources CONFIGURE_DEPENDS src/kinematics/*.cpp)
add_library(dynlab_kinematics STATIC ${kinematics_sources})
target_link_libraries(dynlab_kinematics PUBLIC dynlab_model PRIVATE fmt::fmt $<BUILD_INTERFACE:dynlab_warnings>)

file(GLOB dynamics_sources CONFIGURE_DEPENDS src/dynamics/*.cpp)
add_library(dynlab_dynamics STATIC ${dynamics_sources})
# Boost is header-only and used inside the sources only: an installed dynamics does not need it.
target_link_libraries(dynlab_dynamics PUBLIC dynlab_kinematics
                      PRIVATE fmt::fmt $<BUILD_INTERFACE:Boost::boost> $<BUILD_INTERFACE:dynlab_warnings>)

foreach(layer support model kinematics dynamics)
  set_target_properties(dynlab_${layer} PROPERTIES EXPORT_NAME ${layer})
  add_library(dynlab::${layer} ALIAS dynlab_${layer})
endforeach()
set_target_properties(dynlab_location PROPERTIES EXPORT_NAME location)

# The course content is for the rooms: lib alone (-DDYNLAB_ROOMS=lib, the installed package) builds
# the mathematics only and needs no OpenSSL (scripts/check-package configures it without pkg-config).
if(NOT DYNLAB_ROOMS STREQUAL "lib")
  file(GLOB examples_sources CONFIGURE_DEPENDS src/examples/*.cpp)
  # The students' variant ranges are data (data/student-variants.xml), embedded as text so that every
  # room reads the same file without finding it at run time; CMake re-configures when it changes.
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS data/student-variants.xml)
  file(READ data/student-variants.xml DYNLAB_VARIANT_RANGES_TEXT)
  set(DYNLAB_VARIANT_RANGES_FILE lib/data/student-variants.xml)
  configure_file(src/examples/variant_ranges_data.cpp.in variant_ranges_data.cpp @ONLY)
  add_library(dynlab_examples STATIC ${examples_sources} ${CMAKE_CURRENT_BINARY_DIR}/variant_ranges_data.cpp)
  # The keyed PRF of the students' variants is HMAC-SHA256 from OpenSSL's libcrypto (libssl-dev):
  # well kept, in every distribution, and no cryptography of ours.
  find_package(OpenSSL REQUIRED COMPONENTS Crypto)
  target_link_libraries(dynlab_examples PUBLIC dynlab_dynamics PRIVATE OpenSSL::Crypto fmt::fmt dynlab_warnings)
endif()

# One precompiled header for lib's three layers (the same flags): model makes it, the others reuse it.
target_precompile_headers(dynlab_model PRIVATE <Eigen/Dense> <string> <vector>)
foreach(layer kinematics dynamics)
  target_precompile_headers(dynlab_${layer} REUSE_FROM dynlab_model)
endforeach()

# dynlab::dynlab, the umbrella of the existing users (and of installed ones): all four layers.
add_library(dynlab_lib INTERFACE)
target_link_libraries(dynlab_lib INTERFACE dynlab_dynamics)
set_target_properties(dynlab_lib PROPERTIES EXPORT_NAME dynlab)
add_library(dynlab::dynlab ALIAS dynlab_lib)

# The support layer's own tests (tests/util): the number policy, the JSON codec, and the check
# that no second number formatter appears in the rooms.
file(GLOB util_tests CONFIGURE_DEPENDS tests/util/*_test.cpp)
if(util_tests AND DYNLAB_TESTS)
  dynlab_add_tests(util_tests SOURCES ${util_tests} LIBS dynlab_support)
endif()

foreach(layer model kinematics dynamics examples)
  file(GLOB tests CONFIGURE_DEPENDS tests/${layer}/*_test.cpp)
  if(tests AND DYNLAB_TESTS AND TARGET dynlab_${layer})
    dynlab_add_tests(${layer}_tests SOURCES ${tests} tests/support/test_support.cpp
                     LIBS dynlab_${layer})
    target_include_directories(${layer}_tests PRIVATE tests/support)
  endif()
endforeach()
