# figures/document/: the one flowing A4 document engine of the presentation layer (Cairo PDF +
# Pango, through plot2d's one Pango setup). The workbook and the ethics reflection PDF are laid
# out with it: pages and their frame, paragraphs that break between lines, headings kept with what
# follows, equations, matrices, tables, boxes, floating figures, links and bookmarks.
if(NOT TARGET dynlab_plot2d)
  add_subdirectory(${PROJECT_SOURCE_DIR}/figures/plot2d ${CMAKE_BINARY_DIR}/figures/plot2d)
endif()

add_library(dynlab_document STATIC src/document.cpp src/blocks.cpp src/figure.cpp src/markup.cpp
                                   src/accents.cpp src/font_size.cpp src/math.cpp src/matrix.cpp
                                   src/plain_math.cpp src/plain_math_text.cpp src/pre_scripts.cpp
                                   src/pdf_output.cpp)
target_include_directories(dynlab_document PUBLIC include)
# Cairo and Pango appear in the public header (cairo_t*, PangoLayout*).
target_link_libraries(dynlab_document PUBLIC dynlab_plot2d PkgConfig::CAIRO PkgConfig::PANGOCAIRO
                      PRIVATE dynlab_support dynlab_warnings)

if(DYNLAB_TESTS)
  dynlab_add_tests(document_tests SOURCES tests/document_test.cpp tests/math_test.cpp LIBS dynlab_document)
endif()
