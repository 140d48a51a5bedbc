// lib and code built with the same flags agree about Eigen's layout (the consumer check in
// scripts/check-package builds with -march=native too, where that changes it, and expects refusal).
#include <catch2/catch.hpp>

#include "dynlab/model/eigen_layout.hpp"

TEST_CASE("lib's Eigen layout is its callers' when the flags match", "[eigen_layout]") {
  const dynlab::EigenLayout lib = dynlab::library_eigen_layout();
  CHECK(lib == dynlab::caller_eigen_layout());
  CHECK(lib.joint_vec_size >= sizeof(double) * dynlab::max_joints);
  CHECK(lib.joint_vec_align % alignof(double) == 0);
}
