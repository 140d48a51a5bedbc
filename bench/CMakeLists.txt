# bench/: dynlab-bench, lib's dynamics on the Puma 560 against Orocos KDL and MuJoCo in one process
# (Google Benchmark). bench/run builds it, pins it to a core and prints the medians and ratios.
# Each peer is optional: when one is missing the benchmark is built without it (a message says so).

find_package(benchmark QUIET)
if(NOT benchmark_FOUND)
  message(STATUS "bench: Google Benchmark not found (libbenchmark-dev); dynlab-bench is not built")
  return()
endif()

add_executable(dynlab-bench dynlab_bench.cpp)
target_link_libraries(dynlab-bench PRIVATE dynlab::dynlab benchmark::benchmark Eigen3::Eigen
                                           dynlab_warnings)
# -O3, but deliberately NOT -march=native: the binary shares Eigen objects with lib, KDL and MuJoCo,
# which are all built for generic x86-64, and -march=native (AVX-512 here) changes Eigen's ABI.
# It raises the alignment of fixed-capacity types (JointVec), which moves members of lib's
# NewtonEulerData (data.tau: offset 4624 -> 4672), and it switches Eigen's heap allocator to its
# hand-made 64-byte-aligned one, so freeing a VecX that lib or KDL allocated crashes (seen:
# SIGSEGV in free() on gravload's result). EIGEN_MAX_ALIGN_BYTES=16 fixes the layout, not that.
# What is timed is lib's, KDL's and MuJoCo's code anyway, built as each library is.
target_compile_options(dynlab-bench PRIVATE -O3)

# Orocos KDL (liborocos-kdl-dev): its config gives orocos_kdl_INCLUDE_DIRS and orocos_kdl_LIBRARIES
# (a bare library name), no imported target.
find_package(orocos_kdl QUIET)
find_path(DYNLAB_KDL_INCLUDE_DIR kdl/chainidsolver_recursive_newton_euler.hpp)
if(orocos_kdl_FOUND)
  find_library(DYNLAB_KDL_LIBRARY NAMES ${orocos_kdl_LIBRARIES} orocos-kdl)
endif()
if(orocos_kdl_FOUND AND DYNLAB_KDL_INCLUDE_DIR AND DYNLAB_KDL_LIBRARY)
  target_include_directories(dynlab-bench SYSTEM PRIVATE ${DYNLAB_KDL_INCLUDE_DIR}
                                                         ${orocos_kdl_INCLUDE_DIRS})
  target_link_libraries(dynlab-bench PRIVATE ${DYNLAB_KDL_LIBRARY})
  target_compile_definitions(dynlab-bench PRIVATE DYNLAB_BENCH_HAVE_KDL)
else()
  message(STATUS "bench: Orocos KDL not found (liborocos-kdl-dev); dynlab-bench runs without it")
endif()

# MuJoCo (libmujoco-dev): its CMake config names a qhull folder that Debian does not ship, so the
# library and header are found directly.
find_library(DYNLAB_MUJOCO_LIBRARY NAMES mujoco)
find_path(DYNLAB_MUJOCO_INCLUDE_DIR mujoco/mujoco.h)
if(DYNLAB_MUJOCO_LIBRARY AND DYNLAB_MUJOCO_INCLUDE_DIR)
  target_include_directories(dynlab-bench SYSTEM PRIVATE ${DYNLAB_MUJOCO_INCLUDE_DIR})
  target_link_libraries(dynlab-bench PRIVATE ${DYNLAB_MUJOCO_LIBRARY})
  target_compile_definitions(dynlab-bench PRIVATE DYNLAB_BENCH_HAVE_MUJOCO
                             DYNLAB_BENCH_MJCF="${CMAKE_CURRENT_SOURCE_DIR}/puma560_mujoco.xml")
else()
  message(STATUS "bench: MuJoCo not found (libmujoco-dev); dynlab-bench runs without it")
endif()

# The agreement checks (dynlab against KDL and MuJoCo) as a test: an independent cross-check of
# lib's dynamics that runs in CI (well under a second, no timing).
add_test(NAME "bench: dynlab agrees with KDL and MuJoCo" COMMAND dynlab-bench --check)

# The presentation layer's long jobs: grading one submission end to end, rendering a 3D frame.
if(TARGET dynlab_grader AND TARGET dynlab_render3d)
  add_executable(dynlab-bench-presentation presentation_bench.cpp bench_main.cpp goals.cpp)
  target_link_libraries(dynlab-bench-presentation PRIVATE dynlab_grader dynlab_render3d benchmark::benchmark
                                                          dynlab_warnings)
  if(TARGET dynlab_figures)  # the animation's frame time against a still (issue 18)
    target_link_libraries(dynlab-bench-presentation PRIVATE dynlab_figures)
    target_compile_definitions(dynlab-bench-presentation PRIVATE DYNLAB_BENCH_HAVE_FIGURES)
  endif()
endif()

# The workbook, both editions end to end (issue 8: under 20 s on this 2-core machine).
if(TARGET dynlab_workbook)
  add_executable(dynlab-bench-workbook workbook_bench.cpp bench_main.cpp goals.cpp)
  target_link_libraries(dynlab-bench-workbook PRIVATE dynlab_workbook benchmark::benchmark dynlab_warnings)
endif()

# Newton-Euler against Lagrange on generated chains of n = 2..12 (issue 18): time per τ(q, q̇, q̈).
# Its own main: --plot FILE draws the measured times with plot2d (when the figures room is built).
add_executable(dynlab-bench-cost ne_vs_lagrange_bench.cpp)
target_link_libraries(dynlab-bench-cost PRIVATE dynlab::dynlab benchmark::benchmark dynlab_warnings)
target_compile_options(dynlab-bench-cost PRIVATE -O3)
if(TARGET dynlab_plot2d)
  target_link_libraries(dynlab-bench-cost PRIVATE dynlab_plot2d fmt::fmt)
  target_compile_definitions(dynlab-bench-cost PRIVATE DYNLAB_BENCH_HAVE_PLOT2D)
endif()
