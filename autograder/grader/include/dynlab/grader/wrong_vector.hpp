// The first wrong vector of a Newton-Euler case, for the labelled robot picture in report.html:
// which link, which quantity, and the expected and the student's values, read from the diagnosis
// the grader already made (the tag "first-wrong:trace.<quantity>:link-<i>") and the case's
// flattened outputs.
#pragma once

#include <optional>
#include <string>

#include "dynlab/grader/grade.hpp"
#include "dynlab/types.hpp"

namespace dynlab::grader {

struct WrongVector {
  int link = 0;              ///< the lecture's link number, from 1; its frame is {link}
  std::string quantity;      ///< the trace's name: "v_dot"
  std::string symbol;        ///< the lecture's symbol: "v̇"
  std::string unit;          ///< "m/s²"
  bool angular = false;      ///< ω, ω̇, N, n: drawn as double-headed arrows
  Vec3 expected = Vec3::Zero(), actual = Vec3::Zero();  ///< both in frame {link}
};

/// The first wrong vector of a failed case with a trace diagnosis; nothing otherwise (other
/// functions, a passed case, a non-finite value, a trace of the wrong shape).
std::optional<WrongVector> first_wrong_vector(const CaseResult& c);

/// "v̇ of link 2" (the words of the feedback).
std::string wrong_vector_name(const WrongVector& w);

/// A vector as the key prints it: "(0.1, -2.5, 9.81) m/s²", the project's number policy, with
/// rounding noise far below both vectors' size shown as 0.
std::string vector_text(const Vec3& v, const WrongVector& w);

}  // namespace dynlab::grader
