# The project's version as a header of the support layer, dynlab/version.hpp, generated from
# project(VERSION): --version of every executable and dynlab.__version__ in Python print it.
# Included after the rooms, because the include folder is attached to dynlab_support (which lib
# defines); the folder is a build-tree one, so installed headers are unaffected.
configure_file(${CMAKE_CURRENT_LIST_DIR}/version.hpp.in
               ${PROJECT_BINARY_DIR}/generated/include/dynlab/version.hpp @ONLY)
if(TARGET dynlab_support)
  target_include_directories(dynlab_support PUBLIC $<BUILD_INTERFACE:${PROJECT_BINARY_DIR}/generated/include>)
endif()
