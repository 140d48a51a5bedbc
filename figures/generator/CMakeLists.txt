# figures/generator/: the lecture's figures, every number from lib, drawn with plot2d (2D) and
# render3d (3D). `figures --out DIR [--only NAME[,NAME...]] [--format png|svg|pdf]`, `figures --list`.
file(GLOB figures_sources CONFIGURE_DEPENDS src/*.cpp)
add_library(dynlab_figures STATIC ${figures_sources})
target_include_directories(dynlab_figures PUBLIC include PRIVATE src)
target_link_libraries(dynlab_figures
  PUBLIC dynlab_plot2d dynlab_render3d dynlab::dynlab dynlab_examples
  PRIVATE PkgConfig::PANGOCAIRO fmt::fmt dynlab_warnings)

add_executable(figures main.cpp)
target_link_libraries(figures PRIVATE dynlab_figures dynlab_cli fmt::fmt dynlab_warnings)

file(GLOB figures_tests CONFIGURE_DEPENDS tests/*_test.cpp)
if(figures_tests AND DYNLAB_TESTS)
  dynlab_add_tests(figures_tests SOURCES ${figures_tests} LIBS dynlab_figures)
  target_include_directories(figures_tests PRIVATE ${PROJECT_SOURCE_DIR}/lib/tests/support)  # own_folder.hpp
  # The animations the motion tests decode, drawn once per ctest run (tests/motion_test.cpp).
  include(DynlabTestFixtures)
  dynlab_test_fixture(figures_tests FIXTURE figures-animations
                      SETUP "setup: each animation at the tests' scale, drawn once for the suite")
  add_dependencies(figures_tests figures)
endif()
