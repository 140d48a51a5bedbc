# A project of an instructor's that uses an installed dynlab (scripts/check-package builds it
# against a temporary prefix, with dynlab's source tree out of reach).
cmake_minimum_required(VERSION 3.16)
project(dynlab_consumer LANGUAGES CXX)
find_package(dynlab 0.1 REQUIRED COMPONENTS dynamics)
add_executable(rne_qn rne_qn.cpp)
target_compile_features(rne_qn PRIVATE cxx_std_17)
target_link_libraries(rne_qn PRIVATE dynlab::dynamics)
