// The lessons' shared presentation: headings, equations in the lecture's Unicode notation, aligned
// vectors and matrices with units, a closing "try this" line, colour only on a terminal, and a
// JSON document that carries the same numbers. Lessons compute nothing: they call lib.
#pragma once

#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "dynlab/cli/cli.hpp"
#include "dynlab/cli/format.hpp"
#include "dynlab/cli/student.hpp"  // --student: the lessons that print a worked example
#include "dynlab/examples/worked_examples.hpp"
#include "dynlab/model/model.hpp"
#include "dynlab/types.hpp"
#include "dynlab/util/eigen_json.hpp"     // the one Eigen<->JSON codec, for the lessons' documents
#include "dynlab/util/number_format.hpp"  // the one number policy, for the lessons' text

namespace dynlab::lesson {

/// Unicode superscript / subscript of text made of digits, i, n, +, -, (, ) ("i+1" -> "ⁱ⁺¹").
std::string sup(const std::string& text);
std::string sub(const std::string& text);
/// The lecture's pre-superscript frame notation: framed("ω", "i+1", "i+1") -> "ⁱ⁺¹ωᵢ₊₁".
std::string framed(const std::string& symbol, const std::string& frame, const std::string& index);

/// Collects the text (or, with json, the document) of one lesson run. Every number it is given
/// passes the input policy's result check (cli::require_finite_result): a NaN or an infinity is
/// refused with exit code 2, naming the input that overflowed, never printed.
class Page {
 public:
  explicit Page(bool json);

  bool json() const { return json_; }
  nlohmann::json& doc() { return doc_; }

  void title(const std::string& text);
  void section(const std::string& text);
  void text(const std::string& paragraph);
  /// An equation line, indented and (on a terminal) highlighted.
  void equation(const std::string& formula);
  /// "  label = [ x  y  z ]  unit    note" with fixed 4-decimal columns.
  void vector(const std::string& label, const VecX& v, const std::string& unit = "",
              const std::string& note = "");
  /// A labelled matrix, one row per line.
  void matrix(const std::string& label, const MatX& m, const std::string& unit = "");
  void try_this(const std::string& suggestion);
  /// Prints the text, or the JSON document; returns 0.
  int finish();

 private:
  bool json_;
  bool color_;
  nlohmann::json doc_;
  std::string out_;
  std::string style(const char* code, const std::string& text) const;
};

/// Adds --figures DIR to a lesson when the figures library is built (the option is absent
/// otherwise, never a stub), and --figure NAME (repeatable, with --figures): only these diagrams.
void add_figures_option(CLI::App& app, std::string& dir);
/// The state a lesson computed, for the figures that draw a worked example: each one set is drawn
/// instead of the example's own definition (its options changed it), each one unset as defined.
struct FigureState {
  std::optional<examples::RotatingBody> rotating_body;  ///< figure "rigid-body"
  std::optional<examples::SolidBox> box;                ///< figure "box-inertia"
  std::optional<examples::StaticsArm> statics;          ///< figure "two-link-statics"
  /// The toolbox session's figures (puma-qn, inertia-qn, coriolis-qn, payload-effect,
  /// base-wrench, jtraj, gravity-torques, friction-joint1): the lesson's session parameters,
  /// robot, pose (q, named in titles by q_label, markup) and Coriolis velocity.
  std::optional<examples::ToolboxSession> session;
  std::shared_ptr<const Model> robot;
  std::optional<VecX> q, qd;
  std::string q_label;
  /// The motion of the ne-vs-lagrange figure, on `robot`: samples × n, and its name in the title.
  struct Motion {
    VecX t;
    MatX q, qd, qdd;
    std::string label;
  };
  std::optional<Motion> motion;
};

/// Writes the named lecture figures into dir as PNG and SVG (a line per file on stderr), drawing
/// `state` where it is set; with --figure, only the chosen ones. Throws cli::UsageError for a
/// folder that cannot be written or a chosen name not among `names`. Does nothing when dir is
/// empty.
void write_figures(const std::string& dir, const std::vector<std::string>& names,
                   const FigureState& state = {});

/// "x,y,z" as an option takes it, 4 significant digits (for --help and headings), through
/// dynlab's one number policy (dynlab/util/number_format.hpp).
std::string csv(const Vec3& v);
/// The option's 3-vector, or `example_value` exactly when the option was not given (empty text).
Vec3 vector_or(const std::string& text, const std::string& what, const Vec3& example_value);

/// One number in dynlab's one policy (4 decimals, "0" for an exact zero, never "-0.0000"),
/// right-aligned in 10 columns. A non-finite value is refused (cli::require_finite_result).
std::string cell(double value);
/// Terminal columns of UTF-8 text (combining marks such as the dot of q̇ take none).
std::size_t display_width(const std::string& text);
/// text padded with spaces to `width` columns.
std::string pad(const std::string& text, std::size_t width);

}  // namespace dynlab::lesson
