// The one Eigen <-> JSON codec: layout, round trips exact to the bit, and clear refusals.
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>

#include "dynlab/util/eigen_json.hpp"

using dynlab::EigenJsonError;
using dynlab::matrix_from_json;
using dynlab::NonFinite;
using dynlab::to_json_rows;
using dynlab::to_json_vector;
using dynlab::vector_from_json;
using Catch::Matchers::Contains;
using nlohmann::json;

TEST_CASE("a vector is a flat array, a matrix an array of rows", "[eigen_json]") {
  const Eigen::Vector3d v(1, 2, 3);
  CHECK(to_json_vector(v) == json::array({1.0, 2.0, 3.0}));
  CHECK(to_json_vector(v.transpose()) == to_json_vector(v));
  Eigen::Matrix<double, 2, 3> m;
  m << 1, 2, 3, 4, 5, 6;
  CHECK(to_json_rows(m) == json::array({json::array({1.0, 2.0, 3.0}), json::array({4.0, 5.0, 6.0})}));
  CHECK(to_json_rows(v.transpose()).size() == 1);
}

TEST_CASE("round trips through the JSON text are exact, fixed and dynamic sizes alike", "[eigen_json]") {
  const Eigen::Matrix3d R = Eigen::Matrix3d::Random();
  const Eigen::VectorXd q = Eigen::VectorXd::Random(6) * 1e3;
  const Eigen::MatrixXd wide = Eigen::MatrixXd::Random(2, 7) * 1e-9;
  CHECK(matrix_from_json<Eigen::Matrix3d>(json::parse(to_json_rows(R).dump()), "R") == R);
  CHECK(vector_from_json<Eigen::VectorXd>(json::parse(to_json_vector(q).dump()), "q") == q);
  CHECK(matrix_from_json<Eigen::MatrixXd>(json::parse(to_json_rows(wide).dump()), "W") == wide);
  const Eigen::Vector3d w = Eigen::Vector3d::Random();
  CHECK(vector_from_json<Eigen::Vector3d>(to_json_vector(w), "w") == w);
  CHECK(vector_from_json<Eigen::VectorXd>(json::array(), "empty").size() == 0);
}

TEST_CASE("wrong sizes are refused, naming the value", "[eigen_json]") {
  CHECK_THROWS_WITH(vector_from_json<Eigen::Vector3d>(json::array({1, 2}), "omega"),
                    Contains("omega") && Contains("expected 3 numbers, got 2"));
  CHECK_THROWS_WITH(matrix_from_json<Eigen::Matrix3d>(json::array({json::array({1, 2, 3})}), "R"),
                    Contains("expected 3 rows, got 1"));
  CHECK_THROWS_WITH(matrix_from_json<Eigen::Matrix3d>(json::array({json::array({1, 2}), json::array({1, 2}),
                                                                   json::array({1, 2})}),
                                                      "R"),
                    Contains("R[0]") && Contains("expected 3 columns, got 2"));
  CHECK_THROWS_WITH(matrix_from_json<Eigen::MatrixXd>(json::array({json::array({1, 2}), json::array({1})}), "J"),
                    Contains("J[1]") && Contains("like row 0"));
  const Eigen::Matrix2d m = Eigen::Matrix2d::Identity();
  CHECK_THROWS_WITH(to_json_vector(m, NonFinite::refuse, "tau"), Contains("tau") && Contains("not a vector"));
}

TEST_CASE("what is not an array of numbers is refused", "[eigen_json]") {
  CHECK_THROWS_WITH(vector_from_json<Eigen::VectorXd>(json(3.0), "q"), Contains("q: expected an array"));
  CHECK_THROWS_WITH(vector_from_json<Eigen::VectorXd>(json::array({1, "x"}), "q"),
                    Contains("q[1]") && Contains("expected a number"));
  CHECK_THROWS_WITH(matrix_from_json<Eigen::MatrixXd>(json::array({1, 2}), "M"), Contains("M[0]: expected an array"));
}

TEST_CASE("non-finite values: refused both ways, or written as null or text when asked", "[eigen_json]") {
  const double inf = std::numeric_limits<double>::infinity();
  const Eigen::Vector3d bad(1, std::nan(""), inf);
  CHECK_THROWS_WITH(to_json_vector(bad, NonFinite::refuse, "tau"), Contains("tau[1]") && Contains("NaN"));
  CHECK_THROWS_AS(to_json_rows(Eigen::Matrix2d::Constant(-inf)), EigenJsonError);
  const json written = to_json_vector(bad, NonFinite::as_null);
  CHECK(written[0] == 1.0);
  CHECK(written[1].is_null());
  CHECK(written[2].is_null());
  CHECK_THROWS_WITH(vector_from_json<Eigen::Vector3d>(written, "tau"), Contains("tau[1]") && Contains("null"));
  const json text = to_json_vector(Eigen::Vector3d(std::nan(""), inf, -inf), NonFinite::as_text);
  CHECK(text == json::array({"NaN", "inf", "-inf"}));
  CHECK_THROWS_WITH(vector_from_json<Eigen::Vector3d>(text, "tau"), Contains("tau[0]") && Contains("expected a number"));
}
