# figures/plot2d/: the 2D drawing layer (Cairo + Pango). One drawing code path produces PNG, SVG and
# PDF, or draws into a rectangle of a caller's cairo_t (the workbook's pages). It takes numbers,
# not robots: it never links dynlab's lib.

file(GLOB plot2d_sources CONFIGURE_DEPENDS src/*.cpp)
add_library(dynlab_plot2d STATIC ${plot2d_sources})
target_include_directories(dynlab_plot2d PUBLIC include)
# Cairo and Eigen appear in the public headers (cairo_t*, Eigen::MatrixXd); Pango and fmt do not.
target_link_libraries(dynlab_plot2d PUBLIC PkgConfig::CAIRO Eigen3::Eigen
                      PRIVATE dynlab_support PkgConfig::PANGOCAIRO fmt::fmt dynlab_warnings)

file(GLOB plot2d_tests CONFIGURE_DEPENDS tests/*_test.cpp)
if(plot2d_tests AND DYNLAB_TESTS)
  dynlab_add_tests(plot2d_tests SOURCES ${plot2d_tests} tests/image_checks.cpp LIBS dynlab_plot2d)
  target_link_libraries(plot2d_tests PRIVATE PkgConfig::PANGOCAIRO dynlab_support)
endif()
