// The Eigen layout of this build of lib (see eigen_layout.hpp).
#include "dynlab/model/eigen_layout.hpp"

namespace dynlab {

EigenLayout library_eigen_layout() {
  return {EIGEN_MAX_STATIC_ALIGN_BYTES, alignof(JointVec), sizeof(JointVec)};
}

}  // namespace dynlab
