#include "joint_arrays.hpp"

#include <stdexcept>

namespace dynlab::python {

VecX vector_of(const Array& a, const std::string& what) {
  if (a.ndim() != 1)
    throw std::invalid_argument(what + ": expected a 1-D array (one joint vector), got " +
                                std::to_string(a.ndim()) + "-D");
  return Eigen::Map<const VecX>(a.data(), a.shape(0));
}

MatX rows_of(const Array& a, const std::string& what) {
  if (a.ndim() != 2)
    throw std::invalid_argument(what + ": expected a 2-D array (one row per sample), got " +
                                std::to_string(a.ndim()) + "-D");
  using RowMajor = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
  return Eigen::Map<const RowMajor>(a.data(), a.shape(0), a.shape(1));
}

}  // namespace dynlab::python
