// The one Eigen <-> JSON codec of dynlab: the calculator's --json, the lessons' documents, the
// grader's cases and the sandboxed harness all read and write vectors and matrices through it.
// Header-only, so that the harness (which links little) has it without another library.
//
// The layout: a vector is a flat array [x1, x2, ...]; a matrix is an array of rows
// [[row 1], [row 2], ...]. Decoding refuses, with an error naming the value: anything that is not
// an array of numbers, a size that does not fit the fixed-size type asked for, ragged rows, and
// non-finite numbers (JSON has none; a null stands for one). Encoding refuses non-finite values
// unless told to write them as null or as text (the harness writes a submission's outputs as
// text, "NaN", "inf" or "-inf", so that the grader can say which it got).
//
// Example:
//   const nlohmann::json j = to_json_vector(Vec3(0, 0, 2));       // [0.0, 0.0, 2.0]
//   const Vec3 w = vector_from_json<Vec3>(j, "omega");             // (0, 0, 2)
//   vector_from_json<Vec3>(nlohmann::json::array({1, 2}), "omega");
//     // throws EigenJsonError: "omega: expected 3 numbers, got 2"
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>

namespace dynlab {

/// A JSON value that does not decode to the vector or matrix asked for, or a value that cannot be
/// encoded.
class EigenJsonError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// What an encoder does with NaN and infinity.
enum class NonFinite {
  refuse,   ///< throw EigenJsonError (the default: dynlab's own results are finite)
  as_null,  ///< write null
  as_text,  ///< write "NaN", "inf" or "-inf" (a submission's outputs: the grader says which)
};

namespace json_detail {

inline std::string where(const std::string& what, Eigen::Index i) {
  return what + "[" + std::to_string(i) + "]";
}

inline nlohmann::json encode(double x, NonFinite non_finite, const std::string& what) {
  if (std::isfinite(x)) return x;
  if (non_finite == NonFinite::as_null) return nullptr;
  if (non_finite == NonFinite::as_text) return std::isnan(x) ? "NaN" : x > 0 ? "inf" : "-inf";
  throw EigenJsonError(what + ": " + (std::isnan(x) ? "NaN" : "an infinite value") +
                       " cannot be written as JSON");
}

inline double decode(const nlohmann::json& j, const std::string& what) {
  if (!j.is_number())
    throw EigenJsonError(what + ": expected a number, got " +
                         (j.is_null() ? std::string("null (a NaN or an infinity)") : j.dump()));
  const double x = j.get<double>();
  if (!std::isfinite(x)) throw EigenJsonError(what + ": the number is not finite");
  return x;
}

inline void check_size(Eigen::Index fixed, std::size_t got, const std::string& what,
                       const char* things) {
  if (fixed != Eigen::Dynamic && static_cast<std::size_t>(fixed) != got)
    throw EigenJsonError(what + ": expected " + std::to_string(fixed) + " " + things + ", got " +
                         std::to_string(got));
}

inline const nlohmann::json& array(const nlohmann::json& j, const std::string& what) {
  if (!j.is_array()) throw EigenJsonError(what + ": expected an array, got " + j.dump());
  return j;
}

}  // namespace json_detail

/// [x1, x2, ...] of a vector (a row or a column). Throws EigenJsonError for a matrix, or for a
/// non-finite element unless `non_finite` is NonFinite::as_null.
template <typename Derived>
nlohmann::json to_json_vector(const Eigen::MatrixBase<Derived>& v, NonFinite non_finite = NonFinite::refuse,
                              const std::string& what = "vector") {
  if (v.rows() != 1 && v.cols() != 1)
    throw EigenJsonError(what + ": a " + std::to_string(v.rows()) + "x" + std::to_string(v.cols()) +
                         " matrix is not a vector");
  nlohmann::json a = nlohmann::json::array();
  for (Eigen::Index i = 0; i < v.size(); ++i)
    a.push_back(json_detail::encode(v(i), non_finite, json_detail::where(what, i)));
  return a;
}

/// [[row 1], [row 2], ...] of a matrix (a column vector gives one row per element).
template <typename Derived>
nlohmann::json to_json_rows(const Eigen::MatrixBase<Derived>& m, NonFinite non_finite = NonFinite::refuse,
                            const std::string& what = "matrix") {
  nlohmann::json a = nlohmann::json::array();
  for (Eigen::Index i = 0; i < m.rows(); ++i)
    a.push_back(to_json_vector(m.row(i), non_finite, json_detail::where(what, i)));
  return a;
}

/// A vector of type V (fixed-size or Eigen::VectorXd) from a flat array of finite numbers.
/// `what` names the value in the error.
template <typename V>
V vector_from_json(const nlohmann::json& j, const std::string& what) {
  static_assert(V::ColsAtCompileTime == 1, "vector_from_json reads column vectors");
  const nlohmann::json& a = json_detail::array(j, what);
  json_detail::check_size(V::RowsAtCompileTime, a.size(), what, "numbers");
  V v;
  v.resize(static_cast<Eigen::Index>(a.size()));
  for (Eigen::Index i = 0; i < v.size(); ++i)
    v(i) = json_detail::decode(a[static_cast<std::size_t>(i)], json_detail::where(what, i));
  return v;
}

/// A matrix of type M (fixed-size or Eigen::MatrixXd) from an array of equally long rows.
template <typename M>
M matrix_from_json(const nlohmann::json& j, const std::string& what) {
  const nlohmann::json& rows = json_detail::array(j, what);
  json_detail::check_size(M::RowsAtCompileTime, rows.size(), what, "rows");
  const std::size_t cols = rows.empty() ? 0 : json_detail::array(rows[0], what + "[0]").size();
  json_detail::check_size(M::ColsAtCompileTime, cols, what + "[0]", "columns");
  M m;
  m.resize(static_cast<Eigen::Index>(rows.size()), static_cast<Eigen::Index>(cols));
  for (Eigen::Index i = 0; i < m.rows(); ++i) {
    const std::string row_name = json_detail::where(what, i);
    const nlohmann::json& row = json_detail::array(rows[static_cast<std::size_t>(i)], row_name);
    if (row.size() != cols)
      throw EigenJsonError(row_name + ": expected " + std::to_string(cols) + " numbers like row 0, got " +
                           std::to_string(row.size()));
    for (Eigen::Index k = 0; k < m.cols(); ++k)
      m(i, k) = json_detail::decode(row[static_cast<std::size_t>(k)], json_detail::where(row_name, k));
  }
  return m;
}

}  // namespace dynlab
