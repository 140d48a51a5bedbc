# figures/html/: the one HTML page builder of the presentation layer. The grader's per-student
# report, its class report and the ethics class summary are built with it: one stylesheet, one
# way to embed a PNG (a base64 data URI), text escaped by default. It takes strings and PNG bytes,
# not figures: the rooms render their charts with plot2d (or render3d) and hand over the bytes.
add_library(dynlab_html STATIC src/page.cpp)
target_include_directories(dynlab_html PUBLIC include)
target_link_libraries(dynlab_html PUBLIC dynlab_support PRIVATE dynlab_warnings)

if(DYNLAB_TESTS)
  dynlab_add_tests(html_tests SOURCES tests/page_test.cpp LIBS dynlab_html)
endif()
