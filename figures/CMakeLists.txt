# figures/: the presentation layer's drawing libraries and the figure generator.
#   plot2d/    Cairo + Pango: plots, bar charts, heat maps, planar diagrams (PNG, SVG, PDF)
#   render3d/  OSMesa (offscreen, CPU): robots, frames, arrows, ellipsoids
#   document/  the one flowing A4 document engine (Cairo PDF + Pango) of the workbook and ethics PDF
#   html/      the one HTML page builder (stylesheet, tables, embedded PNGs) of the reports
foreach(part plot2d render3d document html generator)
  if(NOT DYNLAB_RENDER3D AND (part STREQUAL "render3d" OR part STREQUAL "generator"))
    continue()  # no OSMesa (cmake/DynlabDependencies.cmake): the grader's image only
  endif()
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${part}/CMakeLists.txt)
    add_subdirectory(${part})
  endif()
endforeach()
