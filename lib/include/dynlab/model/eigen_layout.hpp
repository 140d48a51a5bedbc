// What of Eigen's layout the compile flags decide: -march=native (AVX, AVX-512) raises the
// alignment of fixed-size and fixed-capacity types, so a program built with it and a lib built
// without it disagree about the same objects (README: "Compile flags must match").
#pragma once

#include <cstddef>

#include "dynlab/types.hpp"

namespace dynlab {

struct EigenLayout {
  std::size_t max_static_align = 0;  ///< EIGEN_MAX_STATIC_ALIGN_BYTES
  std::size_t joint_vec_align = 0;   ///< alignof(JointVec)
  std::size_t joint_vec_size = 0;    ///< sizeof(JointVec)
  bool operator==(const EigenLayout& other) const {
    return max_static_align == other.max_static_align && joint_vec_align == other.joint_vec_align &&
           joint_vec_size == other.joint_vec_size;
  }
  bool operator!=(const EigenLayout& other) const { return !(*this == other); }
};

/// The layout lib was compiled with.
EigenLayout library_eigen_layout();

/// The layout of the code that calls this (inline, so compiled with the caller's flags). A program
/// linking an installed lib checks library_eigen_layout() == caller_eigen_layout().
inline EigenLayout caller_eigen_layout() {
  return {EIGEN_MAX_STATIC_ALIGN_BYTES, alignof(JointVec), sizeof(JointVec)};
}

}  // namespace dynlab
