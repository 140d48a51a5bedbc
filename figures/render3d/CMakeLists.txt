# figures/render3d/: offscreen 3D drawings of robots for slides and print (OSMesa on llvmpipe: no
# display, no GPU). Robots at any configuration, frames, wrench / velocity arrows, inertia
# ellipsoids, ghosted trajectories; output as an RGBA image, a Cairo surface or a PNG.
#
# GL comes from libOSMesa ONLY: linking libGL (OpenGL::GL) as well lets glvnd take the gl* calls
# and the images come out black (see /work/shared/stack-notes.md). Nothing links libOSMesa either:
# src/gl.cpp dlopens it by its soname (DYNLAB_OSMESA_SONAME, read by cmake/DynlabDependencies.cmake)
# the first time a context is made, so a process that never draws never maps it nor its libLLVM
# (~70 ms of CPU per process start). Only OSMesa's headers are used here (GL/osmesa.h, GL/glext.h).
# zlib (zlib1g-dev) deflates and checksums the animated PNGs (apng.hpp).
find_package(ZLIB REQUIRED)
file(GLOB render3d_sources CONFIGURE_DEPENDS src/*.cpp)
add_library(dynlab_render3d STATIC ${render3d_sources})
target_include_directories(dynlab_render3d PUBLIC include PRIVATE src)
target_include_directories(dynlab_render3d SYSTEM PRIVATE ${OSMESA_INCLUDE_DIRS})
target_compile_options(dynlab_render3d PRIVATE ${OSMESA_CFLAGS_OTHER})
target_link_libraries(dynlab_render3d
  PUBLIC dynlab_dynamics PkgConfig::CAIRO
  PRIVATE ${CMAKE_DL_LIBS} ZLIB::ZLIB fmt::fmt dynlab_warnings)
target_compile_definitions(dynlab_render3d PRIVATE GL_GLEXT_PROTOTYPES=1)
set_source_files_properties(src/gl.cpp PROPERTIES COMPILE_DEFINITIONS DYNLAB_OSMESA_SONAME="${DYNLAB_OSMESA_SONAME}")

file(GLOB render3d_tests CONFIGURE_DEPENDS tests/*_test.cpp)
if(render3d_tests AND DYNLAB_TESTS)
  dynlab_add_tests(render3d_tests SOURCES ${render3d_tests} LIBS dynlab_render3d)
  # The library the loading test hides (gl_loading_test.cpp).
  target_compile_definitions(render3d_tests PRIVATE DYNLAB_OSMESA_SONAME="${DYNLAB_OSMESA_SONAME}")
endif()
