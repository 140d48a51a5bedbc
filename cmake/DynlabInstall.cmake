# What `cmake --install` puts under the prefix, the CMake package a consumer finds with
# find_package(dynlab COMPONENTS dynamics), dynlab.pc for pkg-config, and the .deb (cpack -G DEB).
#   include/dynlab/...                    lib's headers (the worked examples are course content, not installed)
#   lib/libdynlab_{support,model,kinematics,dynamics,location}.a
#   lib/cmake/dynlab/                     dynlabConfig.cmake, dynlabConfigVersion.cmake, dynlabTargets.cmake
#   lib/pkgconfig/dynlab.pc
#   share/dynlab/models                   the shipped robots (load_robot finds them from bin/ or lib/)
#   share/dynlab/ethics                   the scenarios and data of ethics-reflection
#   bin/                                  the calculator, the lessons, figures, ethics-reflection, workbook
include(CMakePackageConfigHelpers)
set(dynlab_cmake_dir ${CMAKE_INSTALL_LIBDIR}/cmake/dynlab)

# lib's layers, exported as dynlab::support, ::model, ::kinematics, ::dynamics and the umbrella
# dynlab::dynlab. dynlab_location is the installed answer to "where are the models" (lib/CMakeLists.txt).
install(TARGETS dynlab_support dynlab_location dynlab_model dynlab_kinematics dynlab_dynamics dynlab_lib
        EXPORT dynlabTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/lib/include/dynlab DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}
        PATTERN examples EXCLUDE)
install(EXPORT dynlabTargets NAMESPACE dynlab:: DESTINATION ${dynlab_cmake_dir})
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/dynlabConfig.cmake.in
                              ${CMAKE_BINARY_DIR}/package/dynlabConfig.cmake INSTALL_DESTINATION ${dynlab_cmake_dir})
write_basic_package_version_file(${CMAKE_BINARY_DIR}/package/dynlabConfigVersion.cmake
                                 COMPATIBILITY SameMajorVersion)
install(FILES ${CMAKE_BINARY_DIR}/package/dynlabConfig.cmake ${CMAKE_BINARY_DIR}/package/dynlabConfigVersion.cmake
        DESTINATION ${dynlab_cmake_dir})

# dynlab.pc, relocatable: its prefix is found from the file's own folder.
file(RELATIVE_PATH dynlab_pc_to_prefix ${CMAKE_INSTALL_FULL_LIBDIR}/pkgconfig ${CMAKE_INSTALL_PREFIX})
string(REGEX REPLACE "/$" "" dynlab_pc_to_prefix "${dynlab_pc_to_prefix}")
set(dynlab_pc_dl "")
if(CMAKE_DL_LIBS)
  set(dynlab_pc_dl "-l${CMAKE_DL_LIBS}")
endif()
configure_file(${PROJECT_SOURCE_DIR}/cmake/dynlab.pc.in ${CMAKE_BINARY_DIR}/package/dynlab.pc @ONLY)
install(FILES ${CMAKE_BINARY_DIR}/package/dynlab.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)

install(DIRECTORY ${PROJECT_SOURCE_DIR}/lib/models/ DESTINATION ${CMAKE_INSTALL_DATADIR}/dynlab/models
        FILES_MATCHING PATTERN "*.xml" PATTERN "README.md")

# The executables of the rooms built that work from an installed prefix (the grader and its
# helpers need a source tree, so they stay in build/bin).
foreach(folder tools lessons figures/generator ethics workbook)
  string(REGEX REPLACE "/.*" "" room ${folder})
  if(NOT room IN_LIST DYNLAB_ROOMS OR NOT EXISTS ${PROJECT_SOURCE_DIR}/${folder}/CMakeLists.txt)
    continue()
  endif()
  if(folder STREQUAL "figures/generator" AND NOT DYNLAB_RENDER3D)  # not built without OSMesa
    continue()
  endif()
  get_property(known DIRECTORY ${PROJECT_SOURCE_DIR}/${folder} PROPERTY BUILDSYSTEM_TARGETS)
  foreach(target ${known})
    get_target_property(type ${target} TYPE)
    if(type STREQUAL "EXECUTABLE")
      install(TARGETS ${target} RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
    endif()
  endforeach()
endforeach()
if(TARGET dynlab_ethics)
  install(DIRECTORY ${PROJECT_SOURCE_DIR}/ethics/scenarios ${PROJECT_SOURCE_DIR}/ethics/data
          DESTINATION ${CMAKE_INSTALL_DATADIR}/dynlab/ethics)
endif()

# The .deb for lab machines: `cpack -G DEB` in a tree configured with -DCMAKE_INSTALL_PREFIX=/usr
# (scripts/check-deb builds and inspects one). Run-time dependencies come from dpkg-shlibdeps, and
# libOSMesa's package, which it cannot see, from below; the development packages a
# find_package(dynlab) user needs are recommended.
set(CPACK_PACKAGE_NAME dynlab)
set(CPACK_PACKAGE_VENDOR "dynlab")
set(CPACK_PACKAGE_CONTACT "dynlab maintainers <dynlab@localhost>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "${PROJECT_DESCRIPTION}")
set(CPACK_PACKAGE_DESCRIPTION "The mathematics of Lecture 14 as a C++17 library (headers, static libraries, CMake package, pkg-config), the dynlab calculator, the lessons, the figures, the ethics reflection and the workbook, with the shipped robot models and ethics scenarios.")
if(EXISTS ${PROJECT_SOURCE_DIR}/LICENSE)  # a source subset (the Gradescope package) may lack it
  set(CPACK_RESOURCE_FILE_LICENSE ${PROJECT_SOURCE_DIR}/LICENSE)
endif()
set(CPACK_PACKAGING_INSTALL_PREFIX ${CMAKE_INSTALL_PREFIX})
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
# render3d dlopens libOSMesa (figures/render3d/src/gl.hpp), which dpkg-shlibdeps cannot see in the
# binaries: the package that holds the library by its soname is named here, with the version bound
# of that package's own shlibs file (what dpkg-shlibdeps would have written), else bare.
if(TARGET dynlab_render3d)
  set(osmesa_depends "")
  find_program(DYNLAB_DPKG_QUERY dpkg-query)
  if(DYNLAB_DPKG_QUERY AND DYNLAB_OSMESA_RUNTIME)
    get_filename_component(osmesa_real ${DYNLAB_OSMESA_RUNTIME} REALPATH)
    foreach(path ${DYNLAB_OSMESA_RUNTIME} ${osmesa_real})
      execute_process(COMMAND ${DYNLAB_DPKG_QUERY} -S ${path} OUTPUT_VARIABLE owner RESULT_VARIABLE owner_rc ERROR_QUIET)
      if(owner_rc EQUAL 0 AND owner MATCHES "^([^:, ]+)")  # "libosmesa6:amd64: /usr/lib/.../libOSMesa.so.8"
        set(osmesa_depends ${CMAKE_MATCH_1})
        break()
      endif()
    endforeach()
  endif()
  if(osmesa_depends AND DYNLAB_OSMESA_SONAME MATCHES "^(.+)[.]so[.](.+)$")
    set(shlibs_key "${CMAKE_MATCH_1} ${CMAKE_MATCH_2} ")  # shlibs lines: "libOSMesa 8 libosmesa6 (>= 10.2~)"
    execute_process(COMMAND ${DYNLAB_DPKG_QUERY} --control-show ${osmesa_depends} shlibs
                    OUTPUT_VARIABLE shlibs RESULT_VARIABLE shlibs_rc ERROR_QUIET)
    string(REPLACE "\n" ";" shlibs "${shlibs}")
    foreach(line ${shlibs})
      string(FIND "${line}" "${shlibs_key}" at)
      if(shlibs_rc EQUAL 0 AND at EQUAL 0)
        string(LENGTH "${shlibs_key}" key_length)
        string(SUBSTRING "${line}" ${key_length} -1 osmesa_depends)
        break()
      endif()
    endforeach()
  endif()
  if(osmesa_depends)
    set(CPACK_DEBIAN_PACKAGE_DEPENDS "${osmesa_depends}")  # dpkg-shlibdeps' findings are added to it
  else()
    message(WARNING "the .deb will not depend on ${DYNLAB_OSMESA_SONAME}, which render3d dlopens: dpkg-query "
            "knows no package holding ${DYNLAB_OSMESA_RUNTIME}")
  endif()
endif()
set(CPACK_DEBIAN_PACKAGE_RECOMMENDS "libeigen3-dev, libpugixml-dev, libfmt-dev, nlohmann-json3-dev")
set(CPACK_GENERATOR DEB)
include(CPack)

# The package from a user's side (scripts/check-package): lib alone configures with the
# presentation libraries and the rooms' dependencies hidden, installs into a temporary prefix, and
# a 10-line consumer project outside the tree prints rne(qn) = 31.6399. Its lib build sits beside
# this build folder (build-package beside build/), so ccache answers its compiler calls.
if(DYNLAB_TESTS)
  add_test(NAME "package: lib alone installs and a consumer project prints rne(qn)"
           COMMAND ${PROJECT_SOURCE_DIR}/scripts/check-package ${CMAKE_BINARY_DIR}-package
                   -DCMAKE_BUILD_TYPE=${CMAKE_BUILD_TYPE} -DDYNLAB_WERROR=${DYNLAB_WERROR})
  set_tests_properties("package: lib alone installs and a consumer project prints rne(qn)"
                       PROPERTIES LABELS package TIMEOUT 1200)
endif()
