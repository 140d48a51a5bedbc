// NumPy arrays in the toolbox's shapes: a joint vector is 1-D (n), a trajectory is 2-D with one
// row per sample (M x n), as rne(q, qd, qdd) takes them in the toolbox.
#pragma once

#include <pybind11/numpy.h>

#include <string>

#include "dynlab/types.hpp"

namespace dynlab::python {

using Array = pybind11::array_t<double, pybind11::array::c_style | pybind11::array::forcecast>;

/// A 1-D array as a vector; std::invalid_argument (ValueError) naming `what` otherwise.
VecX vector_of(const Array& a, const std::string& what);
/// A 2-D array as a matrix, one row per sample; std::invalid_argument naming `what` otherwise.
MatX rows_of(const Array& a, const std::string& what);

}  // namespace dynlab::python
