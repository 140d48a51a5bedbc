# All third-party dependencies, found through their CMake targets (Debian packages; see
# scripts/install-deps). Each is looked for only when a room that needs it is built
# (DYNLAB_ROOMS): lib alone needs Eigen, pugixml, fmt and Boost, nothing else.
# Imported targets are GLOBAL, so a room's targets are visible to the rooms above it.
set(CMAKE_FIND_PACKAGE_TARGETS_GLOBAL ON)

# dynlab_rooms_include(out room...): out is TRUE when one of the rooms is built.
function(dynlab_rooms_include out)
  set(found FALSE)
  foreach(room ${ARGN})
    if(room IN_LIST DYNLAB_ROOMS)
      set(found TRUE)
    endif()
  endforeach()
  set(${out} ${found} PARENT_SCOPE)
endfunction()

# lib (the mathematics): Eigen, pugixml, fmt, Boost (header-only). nlohmann-json is optional for
# lib alone: only the header-only Eigen<->JSON codec uses it.
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(pugixml 1.11 REQUIRED)
find_package(fmt REQUIRED)
find_package(Boost 1.74 REQUIRED)

# tools (the command-line layer, which every room above lib uses): CLI11 and nlohmann-json.
dynlab_rooms_include(dynlab_need_cli tools figures lessons exercises solutions ethics autograder workbook)
if(dynlab_need_cli)
  find_package(CLI11 REQUIRED)
  find_package(nlohmann_json 3 REQUIRED)
else()
  find_package(nlohmann_json 3 QUIET)
endif()

option(DYNLAB_TESTS "Build the test binaries (needs Catch2 2); OFF for the Gradescope image" ON)
if(DYNLAB_TESTS)
  find_package(Catch2 2 REQUIRED)
endif()

# The presentation layer (figures/: plot2d and document on Cairo + Pango, render3d on OSMesa),
# used by the figures, ethics, autograder and workbook rooms; the autograder's own pkg-config
# modules (libseccomp, libarchive) are found in its folder.
dynlab_rooms_include(dynlab_need_pkgconfig figures ethics autograder workbook)
dynlab_rooms_include(dynlab_need_2d figures ethics autograder workbook)
dynlab_rooms_include(dynlab_need_3d figures autograder workbook)
if(dynlab_need_pkgconfig)
  find_package(PkgConfig REQUIRED)
endif()
if(dynlab_need_2d)
  pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET GLOBAL cairo cairo-pdf cairo-svg cairo-png)
  pkg_check_modules(PANGOCAIRO REQUIRED IMPORTED_TARGET GLOBAL pangocairo)
endif()
# OFF: no render3d (Mesa 25.1 and later no longer ship OSMesa). Only the grader's image builds
# without it (the figures generator, the workbook and the lessons need it); the grader's reports
# draw the robot as a 2D side view instead.
option(DYNLAB_RENDER3D "Build figures/render3d on OSMesa; OFF for a grader image without OSMesa" ON)
if(dynlab_need_3d AND DYNLAB_RENDER3D)
  pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET GLOBAL osmesa)
  # render3d does not link libOSMesa: it dlopens it by its soname the first time it draws (libOSMesa
  # pulls in libLLVM, ~70 ms of CPU at every start of a process that never draws). The soname is
  # read from the library pkg-config found (its ELF dynamic section, objdump -p), not typed here.
  set(osmesa_library "")
  foreach(candidate ${OSMESA_LINK_LIBRARIES})
    if(candidate MATCHES "/libOSMesa[^/]*$")
      set(osmesa_library ${candidate})
    endif()
  endforeach()
  # Read again at every configure (a Mesa upgrade may change it); -DDYNLAB_OSMESA_SONAME=... sets it.
  if(NOT DEFINED CACHE{DYNLAB_OSMESA_SONAME})
    if(NOT osmesa_library OR NOT CMAKE_OBJDUMP)
      message(FATAL_ERROR "render3d loads libOSMesa by its soname, and CMake cannot read it (pkg-config's "
              "osmesa library: '${osmesa_library}', objdump: '${CMAKE_OBJDUMP}'): install binutils, or "
              "pass -DDYNLAB_OSMESA_SONAME=<soname>")
    endif()
    execute_process(COMMAND ${CMAKE_COMMAND} -E env LC_ALL=C ${CMAKE_OBJDUMP} -p ${osmesa_library}
                    OUTPUT_VARIABLE osmesa_dynamic RESULT_VARIABLE osmesa_objdump ERROR_QUIET)
    if(NOT osmesa_objdump EQUAL 0 OR NOT osmesa_dynamic MATCHES "\n[ \t]*SONAME[ \t]+([^ \t\n]+)")
      message(FATAL_ERROR "render3d: objdump -p ${osmesa_library} shows no SONAME: pass -DDYNLAB_OSMESA_SONAME=<soname>")
    endif()
    set(DYNLAB_OSMESA_SONAME ${CMAKE_MATCH_1})
  endif()
  # GL comes from libOSMesa only, never libGL (see figures/render3d/CMakeLists.txt).
  if(NOT DYNLAB_OSMESA_SONAME MATCHES "^libOSMesa[.]so")
    message(FATAL_ERROR "render3d: DYNLAB_OSMESA_SONAME is '${DYNLAB_OSMESA_SONAME}', not a libOSMesa.so*: GL comes from libOSMesa only")
  endif()
  # The run-time library by that name, for the .deb's dependency (cmake/DynlabInstall.cmake).
  set(DYNLAB_OSMESA_RUNTIME "")
  if(osmesa_library)
    get_filename_component(osmesa_dir ${osmesa_library} DIRECTORY)
    set(DYNLAB_OSMESA_RUNTIME ${osmesa_dir}/${DYNLAB_OSMESA_SONAME})
  endif()
endif()
