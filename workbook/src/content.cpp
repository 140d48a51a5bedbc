// The workbook's content: every chapter of Lecture 14, its numbers computed by lib at build time.
#include <cairo-pdf.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <system_error>

#include "document.hpp"
#include "dynlab/util/files.hpp"
#include "dynlab/dynamics/coriolis.hpp"
#include "dynlab/dynamics/gravity.hpp"
#include "dynlab/dynamics/inertia_matrix.hpp"
#include "dynlab/dynamics/inertia_solids.hpp"
#include "dynlab/dynamics/newton_euler.hpp"
#include "dynlab/dynamics/planar_2r.hpp"
#include "dynlab/dynamics/rigid_body.hpp"
#include "dynlab/dynamics/statics.hpp"
#include "dynlab/examples/worked_examples.hpp"
#include "dynlab/figures/figures.hpp"
#include "dynlab/grader/assignment.hpp"
#include "dynlab/kinematics/jtraj.hpp"
#include "dynlab/model/model.hpp"
#include "dynlab/model/robot_file.hpp"
#include "dynlab/plot2d/figure.hpp"
#include "dynlab/workbook/expected.hpp"
#include "dynlab/workbook/workbook.hpp"
#ifdef DYNLAB_WORKBOOK_HAVE_ETHICS
#include "dynlab/ethics/catalogue.hpp"
#endif

namespace dynlab::workbook {

namespace fs = std::filesystem;

Edition parse_edition(const std::string& text) {
  if (text == "student") return Edition::student;
  if (text == "instructor") return Edition::instructor;
  throw std::invalid_argument("unknown edition '" + text + "' (known: student, instructor)");
}

const char* to_string(Edition edition) {
  return edition == Edition::student ? "student" : "instructor";
}

// ---------------------------------------------------------------------------------------------
// Figures: each built once (data from lib, 3D views rendered) and drawn into the pages.

struct Figures::Impl {
  std::unique_ptr<figures::Context> ctx;
  std::map<std::string, FigureArt> arts;
  int built = 0;
};

Figures::Figures() : impl_(std::make_unique<Impl>()) {
  setenv("MESA_SHADER_CACHE_DISABLE", "true", 1);
}

Figures::~Figures() = default;

int Figures::built() const { return impl_->built; }

const FigureArt& Figures::art(const std::string& name) {
  auto found = impl_->arts.find(name);
  if (found != impl_->arts.end()) return found->second;
  FigureArt art;
  try {
    const figures::FigureSpec& spec = figures::find(name);
    if (!impl_->ctx) impl_->ctx = std::make_unique<figures::Context>(print_scale_3d);
    const plot2d::Size size = figures::natural_size(spec, *impl_->ctx);
    art.width = size.width;
    art.height = size.height;
    art.raster = spec.kind == figures::Kind::render;
    std::shared_ptr<const plot2d::Figure> figure = figures::build(*impl_->ctx, name);
    ++impl_->built;
    art.draw = [figure, size](cairo_t* cr, double x, double y, double w, double h) {
      // A figure printed narrower than it was designed is laid out in a rectangle up to 1/0.8
      // of the printed one and scaled down into it: its type shrinks by at most 20 %.
      const double s = std::clamp(w / size.width, 0.8, 1.0);
      cairo_save(cr);
      cairo_translate(cr, x, y);
      cairo_scale(cr, s, s);
      plot2d::draw_into(cr, plot2d::Rect{0, 0, w / s, h / s}, *figure);
      cairo_restore(cr);
    };
  } catch (const std::exception&) {
    art.draw = nullptr;  // drawn as a marked placeholder
  }
  return impl_->arts.emplace(name, std::move(art)).first->second;
}

std::string Figures::caption(const std::string& name) const {
  try {
    return figures::find(name).caption;
  } catch (const std::exception&) {
    return name;
  }
}

// ---------------------------------------------------------------------------------------------

namespace {

std::string num(double x, int digits = 4) {
  return number(x, digits);
}

/// A parameter of a worked example as typed in prose: its shortest form, a true minus sign.
std::string par(double x) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%g", x == 0 ? 0.0 : x);
  const std::string t = buf;
  return t[0] == '-' ? "−" + t.substr(1) : t;
}

/// "(x, y, z)" of a worked example's parameters.
std::string par3(const Vec3& v) {
  return "(" + par(v.x()) + ", " + par(v.y()) + ", " + par(v.z()) + ")";
}

/// Where an example's numbers come from, as a clause: "the courseware's choice: ...".
std::string origin(const examples::Provenance& p) {
  return std::string(examples::to_string(p.source)) + ": " + p.note;
}

/// "jtraj(qz, qr, 10)" of the toolbox session.
std::string jtraj_call(const examples::ToolboxSession& s) {
  return "jtraj(" + s.jtraj_from + ", " + s.jtraj_to + ", " + std::to_string(s.jtraj_steps) + ")";
}

/// "0, 0, 1, 0, 0, 0" of a vector of parameters.
std::string row_text_commas(const VecX& v) {
  std::string s;
  for (Eigen::Index i = 0; i < v.size(); ++i) s += (i ? ", " : "") + par(v(i));
  return s;
}

std::string row_text(const VecX& v, int digits = 4) {
  std::string s;
  for (int i = 0; i < v.size(); ++i) s += (i ? "  " : "") + num(v(i), digits);
  return s;
}

std::vector<std::string> cells(const VecX& v, int digits = 4) {
  std::vector<std::string> out;
  for (int i = 0; i < v.size(); ++i) out.push_back(num(v(i), digits));
  return out;
}

std::vector<std::vector<std::string>> matrix_cells(const MatX& m, int digits = 4) {
  std::vector<std::vector<std::string>> out(static_cast<std::size_t>(m.rows()));
  for (int i = 0; i < m.rows(); ++i)
    for (int j = 0; j < m.cols(); ++j) out[static_cast<std::size_t>(i)].push_back(num(m(i, j), digits));
  return out;
}

/// Every number the workbook prints, computed once per build.
struct Numbers {
  Model puma, two;
  VecX qn, qz, qr;
  VecX tau_qn, tau_qn_nograv, G_qn, tau_qd1, qd1;
  Eigen::Vector2d lag_theta, lag_thetad, lag_thetadd;  ///< the twolink example's state
  MatX M_qn, M_rigid_qn, M_loaded, C_qn, q_traj, tau_traj;
  Vec6 base_wrench;
  double loaded_mass = 0;
  double puma_g = 0;  ///< |g| of the Puma model (m/s²)
  Eigen::Vector2d statics_tau;
  const examples::StaticsArm& arm = examples::statics_arm();
  const examples::RotatingBody& body = examples::rotating_body();
  const examples::SolidBox& solid = examples::box();
  const examples::ToolboxSession& session = examples::toolbox_session();
  VecX qd_coriolis;
  Planar2rParameters p2;
  Planar2rTerms lag;
  MassProperties box;
  PointAccelerationTerms acc;

  static Model load(const std::string& name) { return Model(load_robot(name).robot); }
  static VecX config(const Model& m, const char* name) {
    const VecX* q = m.robot().configuration(name);
    return q ? *q : VecX::Zero(m.n());
  }

  Numbers() : puma(load("puma560")), two(load("twolink")) {
    qn = config(puma, "qn");
    qz = config(puma, "qz");
    qr = config(puma, "qr");
    const VecX zero = VecX::Zero(puma.n());
    tau_qn = rne(puma, qn, zero, zero);
    RneOptions nog;
    nog.gravity = Vec3::Zero();
    tau_qn_nograv = rne(puma, qn, zero, zero, nog);
    qd1 = zero;
    qd1(0) = 1;
    tau_qd1 = rne(puma, qn, qd1, zero, nog);
    G_qn = gravload(puma, qn);
    M_qn = inertia(puma, qn);
    InertiaOptions rigid;
    rigid.motor_inertia = false;
    M_rigid_qn = inertia(puma, qn, rigid);
    VecX qd3 = zero;
    qd3(session.coriolis_joint) = 1;
    qd_coriolis = qd3;
    C_qn = coriolis(puma, qn, qd3);
    const Model loaded(with_payload(puma.robot(), session.payload_mass, session.payload_offset));
    M_loaded = inertia(loaded, qn);
    NewtonEulerData data;
    rne(loaded, qn, zero, zero, {}, data);
    base_wrench = data.base_wrench;
    loaded_mass = loaded.total_mass();
    puma_g = loaded.robot().gravity.norm();
    const auto traj = jtraj(config(puma, session.jtraj_from.c_str()),
                            config(puma, session.jtraj_to.c_str()), session.jtraj_steps);
    q_traj = traj.q;
    tau_traj = rne_trajectory(puma, q_traj, MatX::Zero(q_traj.rows(), q_traj.cols()),
                              MatX::Zero(q_traj.rows(), q_traj.cols()));
    statics_tau = arm.torques();
    p2 = planar_2r_parameters(two);
    lag_theta = config(two, "qn");  // the toolbox's qn of mdl_twolink: (π/6, −π/6)
    lag_thetad = Eigen::Vector2d(1, 0);
    lag_thetadd = Eigen::Vector2d::Zero();
    lag = planar_2r_dynamics(p2, lag_theta, lag_thetad, lag_thetadd);
    box = solid.mass_properties();
    acc = point_acceleration(body.body, body.point);
  }
};

/// The cases file from the source tree's top ("autograder/cases/..."), or as given.
std::string short_path(const std::string& path) {
  const auto at = path.find("autograder/");
  return at == std::string::npos ? path : path.substr(at);
}

/// The grader's tolerances of an assignment's outputs, as "|a − e| ≤ abs + rel |e|" (each
/// distinct pair once).
std::string tolerances(const grader::Assignment& a) {
  std::vector<std::pair<double, double>> seen;
  std::string out;
  for (const auto& f : a.functions)
    for (const auto& o : f.outputs) {
      const std::pair<double, double> t{o.abs_tol, o.rel_tol};
      if (std::find(seen.begin(), seen.end(), t) != seen.end()) continue;
      seen.push_back(t);
      char buf[96];
      std::snprintf(buf, sizeof buf, "|a − e| ≤ %g + %g |e|", t.first, t.second);
      out += (out.empty() ? "" : ", or ") + std::string(buf);
    }
  return out;
}

struct Writer {
  Document& d;
  Figures& figs;
  Edition edition;
  const Numbers& n;
  std::map<std::string, int>& pages;  ///< dest -> page (filled by the dry pass, read by the real one)
  int chapter = 0, fig = 0, eq = 0, question = 0, sections = 0;
  int outline_parent = 0;

  bool instructor() const { return edition == Edition::instructor; }

  void begin_chapter(const std::string& title, const std::string& dest) {
    write_questions(0);
    ++chapter;
    fig = eq = question = 0;
    d.set_header("Chapter " + std::to_string(chapter) + " · " + title);
    d.chapter_heading("Chapter " + std::to_string(chapter), title, dest);
    pages[dest] = d.page();
    if (!d.dry())
      outline_parent = cairo_pdf_surface_add_outline(
          d.surface(), CAIRO_PDF_OUTLINE_ROOT, (std::to_string(chapter) + ". " + title).c_str(),
          ("dest='" + dest + "'").c_str(), CAIRO_PDF_OUTLINE_FLAG_OPEN);
  }
  void section(const std::string& title) {
    const std::string dest = "s" + std::to_string(++sections);
    d.section(title, dest);
    if (!d.dry() && outline_parent)
      cairo_pdf_surface_add_outline(d.surface(), outline_parent, title.c_str(),
                                    ("dest='" + dest + "'").c_str(), static_cast<cairo_pdf_outline_flags_t>(0));
  }
  std::string next_eq() { return std::to_string(chapter) + "." + std::to_string(++eq); }
  std::string next_fig() { return "Figure " + std::to_string(chapter) + "." + std::to_string(++fig); }
  void figure(const std::string& label, const std::string& name, double w = 0.8) {
    d.figure(figs.art(name), "<b>" + label + "</b>  " + escape_markup(figs.caption(name)), w);
  }
  void goals(const std::vector<std::string>& items) {
    d.box("Learning goals", items, 0.92, 0.95, 1.0);
  }
  struct Question {
    std::string text, answer;
    int lines;
  };
  std::vector<Question> questions{};  ///< written by check_yourself, the last kept with its box

  void paper_question(const std::string& q, const std::string& answer, int lines = 4) {
    questions.push_back({q, answer, lines});
  }
  /// Each question stays on one page with its answer space (or answer); the last one also with
  /// the `keep_last` points that follow it.
  void write_questions(double keep_last) {
    for (std::size_t i = 0; i < questions.size(); ++i) {
      const Question& q = questions[i];
      const std::string id = std::to_string(chapter) + "." + std::to_string(++question);
      const std::string text = "<b>Q" + id + "</b>  " + q.text;
      double need = d.paragraph_height(text);
      need += instructor() ? d.box_height("Answer Q" + id, {q.answer})
                           : q.lines * Document::answer_line_step + 10;
      if (i + 1 == questions.size()) need += keep_last;
      d.ensure(need);
      d.paragraph(text);
      if (instructor())
        d.box("Answer Q" + id, {q.answer}, 0.93, 0.98, 0.92);
      else
        d.answer_lines(q.lines);
    }
    questions.clear();
  }
  /// The assignment's functions; the instructor edition adds, per function, the grader's own
  /// reference outputs for its first visible case (expected_answers: read from the cases the
  /// grader uses, not recomputed), then the grading notes.
  void exercises(const std::string& assignment) {
    section("Programming exercises");
    const grader::Assignment* a = nullptr;
    try {
      a = &grader::find_assignment(assignment);
    } catch (const std::exception&) {
      a = nullptr;
    }
    if (!a) {
      d.paragraph("<i>(This lesson has no programming assignment.)</i>");
      return;
    }
    d.paragraph("Assignment <b>" + escape_markup(a->name) + "</b> — " + escape_markup(a->title) +
                ". Implement the functions below in <tt>exercises/" + escape_markup(a->name) + "/" +
                escape_markup(a->stem) + ".cpp</tt> (the declarations are in the matching <tt>.hpp</tt>), "
                "then run the grader:");
    d.code("cmake --build build --target grade\nbuild/bin/grade --assignment " + a->name);
    std::vector<std::vector<std::string>> rows;
    for (const auto& f : a->functions) {
      std::string outs;
      for (const auto& o : f.outputs) outs += (outs.empty() ? "" : "; ") + escape_markup(o.name) + ": " + escape_markup(o.equation);
      rows.push_back({"<tt>" + escape_markup(f.name) + "</tt>", num(f.points, 0), outs});
    }
    d.table({"Function", "Points", "Outputs and the lecture equation"}, rows, {0.28, 0.1, 0.62});
    if (!instructor()) return;
    for (const ExpectedAnswer& e : expected_answers(a->name)) {
      std::vector<std::string> lines;
      lines.push_back("Case <tt>" + escape_markup(e.case_id) + "</tt>" +
                      (e.note.empty() ? "" : " — " + escape_markup(e.note)) + ".");
      std::string inputs;
      for (const CaseValue& v : e.inputs) {
        const bool shown = v.values.size() <= 9;
        inputs += (inputs.empty() ? "" : "; ") + escape_markup(v.name) + " = " +
                  (shown ? escape_markup(v.text)
                         : std::to_string(v.rows) + "×" + std::to_string(v.cols) +
                               " matrix (in the cases file)");
      }
      lines.push_back("<i>Inputs:</i> " + inputs + ".");
      for (const CaseValue& v : e.outputs)
        lines.push_back("<i>Expected</i> " + escape_markup(v.name) + " = " + escape_markup(v.text));
      d.box("Expected outputs of " + e.function + " (the grader's reference)", lines, 0.93, 0.98,
            0.92);
    }
    d.box(
        "Grading notes",
        {"The expected outputs above are the grader's own references for its first visible case of "
         "each function (<tt>" +
             escape_markup(short_path(visible_cases_path(a->name))) +
             "</tt>, written by <tt>make-cases</tt> from the model answers).",
         "The grader compares every output with " + tolerances(*a) +
             " on its own cases (not only the "
             "lecture's examples); points are shared by the cases in proportion to their weights. "
             "Check that "
             "the student's code does not special-case the examples above."},
        0.93, 0.98, 0.92);
  }
  void check_yourself(const std::vector<std::string>& items) {
    write_questions(d.box_height("Check yourself", items));
    d.box("Check yourself", items, 1.0, 0.97, 0.88);
  }
};

// ---------------------------------------------------------------------------------------------

void title_page(Writer& w) {
  Document& d = w.d;
  d.new_page(true);
  cairo_t* cr = d.cr();
  cairo_save(cr);
  cairo_set_source_rgb(cr, 0.12, 0.27, 0.50);
  cairo_rectangle(cr, 0, 0, Document::page_w, 250);
  cairo_fill(cr);
  cairo_set_source_rgb(cr, 1, 1, 1);
  PangoLayout* a = d.layout("WPI · Lecture 14", "DejaVu Sans 14", d.width());
  d.show(a, d.left(), 110);
  g_object_unref(a);
  PangoLayout* t = d.layout("<b>Manipulator Dynamics\nand Ethics in Robotics</b>", "DejaVu Sans 28", d.width());
  d.show(t, d.left(), 140);
  g_object_unref(t);
  cairo_set_source_rgb(cr, 0.1, 0.1, 0.1);
  PangoLayout* s = d.layout(std::string("The dynlab workbook — <b>") +
                                (w.instructor() ? "Instructor" : "Student") + " edition</b>",
                            "DejaVu Sans 16", d.width());
  d.show(s, d.left(), 290);
  g_object_unref(s);
  PangoLayout* b = d.layout(
      "Rigid-body acceleration · inertia tensors · the iterative Newton-Euler formulation · the "
      "equations of motion · the Lagrangian formulation · static forces · ethics in robotics.\n\n"
      "Every number in this workbook is computed by dynlab's library while the workbook is built; "
      "the figures come from the same code. Programming exercises are graded with "
      "<tt>build/bin/grade</tt>." +
          std::string(w.instructor() ? "\n\nThis edition contains the answers to the paper questions, "
                                       "the expected outputs of the programming exercises and grading "
                                       "notes. Do not hand it out to students."
                                     : "\n\nWrite your answers in the ruled spaces."),
      Document::body_font, d.width());
  d.show(b, d.left(), 340);
  g_object_unref(b);
  PangoLayout* f = d.layout("Name: ______________________________   Date: ______________",
                            Document::body_font, d.width());
  d.show(f, d.left(), 720);
  g_object_unref(f);
  cairo_restore(cr);
}

struct TocEntry {
  std::string title, dest;
};

void contents_page(Writer& w, const std::vector<TocEntry>& entries) {
  Document& d = w.d;
  d.set_header("Contents");
  d.new_page();
  d.space(30);
  PangoLayout* h = d.layout("<b>Contents</b>", "DejaVu Sans 22", d.width());
  d.show(h, d.left(), d.y());
  d.space(Document::height_of(h) + 20);
  g_object_unref(h);
  for (const auto& e : entries) {
    const auto p = w.pages.find(e.dest);
    const std::string page = p == w.pages.end() ? "" : std::to_string(p->second);
    if (!d.dry()) cairo_tag_begin(d.cr(), CAIRO_TAG_LINK, ("dest='" + e.dest + "'").c_str());
    PangoLayout* t = d.layout(escape_markup(e.title), "DejaVu Sans 11.5", d.width() - 40);
    PangoLayout* n = d.layout(page, "DejaVu Sans 11.5", 0);
    d.show(t, d.left(), d.y());
    d.show(n, d.right() - Document::width_of(n), d.y());
    // dotted leader
    cairo_save(d.cr());
    cairo_set_source_rgb(d.cr(), 0.6, 0.6, 0.6);
    const double dash[] = {0.8, 3};
    cairo_set_dash(d.cr(), dash, 2, 0);
    cairo_set_line_width(d.cr(), 0.8);
    PangoLayout* tight = d.layout(escape_markup(e.title), "DejaVu Sans 11.5", 0);
    cairo_move_to(d.cr(), d.left() + Document::width_of(tight) + 6, d.y() + 11);
    cairo_line_to(d.cr(), d.right() - Document::width_of(n) - 6, d.y() + 11);
    cairo_stroke(d.cr());
    cairo_restore(d.cr());
    g_object_unref(tight);
    if (!d.dry()) cairo_tag_end(d.cr(), CAIRO_TAG_LINK);
    d.space(Document::height_of(t) + 9);
    g_object_unref(t);
    g_object_unref(n);
  }
  d.space(16);
  d.paragraph("Entries are links; the PDF's bookmarks list every section.", Document::sans_font);
}

// ---------------------------------------------------------------------------------------------
// Chapter 1

void chapter_rigid_body(Writer& w) {
  Document& d = w.d;
  const Numbers& n = w.n;
  w.begin_chapter("Rigid-body acceleration", "ch1");
  w.goals({"• Define the linear and angular acceleration of a rigid body as time derivatives.",
           "• Compute the acceleration of a point of a rotating frame, term by term.",
           "• Compose the angular accelerations of two frames."});
  w.section("Theory");
  d.paragraph("The linear and angular accelerations are the time derivatives of the linear and "
              "angular velocity:");
  d.equations({"<sup>B</sup>V̇<sub>Q</sub>\t = d/dt <sup>B</sup>V<sub>Q</sub> = lim<sub>Δt→0</sub> "
               "[<sup>B</sup>V<sub>Q</sub>(t+Δt) − <sup>B</sup>V<sub>Q</sub>(t)] / Δt",
               "<sup>A</sup>Ω̇<sub>B</sub>\t = d/dt <sup>A</sup>Ω<sub>B</sub> = lim<sub>Δt→0</sub> "
               "[<sup>A</sup>Ω<sub>B</sub>(t+Δt) − <sup>A</sup>Ω<sub>B</sub>(t)] / Δt",
               "v̇<sub>A</sub>\t = <sup>U</sup>V̇<sub>AORG</sub>,   ω̇<sub>A</sub> = <sup>U</sup>Ω̇<sub>A</sub>"},
              w.next_eq());
  const std::string e_lin = w.next_eq();
  d.paragraph("<b>Linear acceleration.</b> For a point Q fixed in {B}, the rate of change of its "
              "velocity seen from {A} is (Equation " + e_lin + ")");
  d.equations({"<sup>A</sup>V̇<sub>Q</sub>\t = <sup>A</sup>V̇<sub>BORG</sub> + <sup>A</sup>Ω<sub>B</sub> × "
               "(<sup>A</sup>Ω<sub>B</sub> × <sup>A</sup><sub>B</sub>R <sup>B</sup>Q)",
               "\t + <sup>A</sup>Ω̇<sub>B</sub> × <sup>A</sup><sub>B</sub>R <sup>B</sup>Q"},
              e_lin);
  d.paragraph("<b>Angular acceleration.</b> For a frame {C} rotating in {B}, which rotates in {A}:");
  d.equations({"<sup>A</sup>Ω̇<sub>C</sub>\t = <sup>A</sup>Ω̇<sub>B</sub> + <sup>A</sup><sub>B</sub>R "
               "<sup>B</sup>Ω̇<sub>C</sub> + <sup>A</sup>Ω<sub>B</sub> × <sup>A</sup><sub>B</sub>R "
               "<sup>B</sup>Ω<sub>C</sub>"},
              w.next_eq());
  const std::string f1 = w.next_fig();
  d.paragraph("The terms are drawn in " + f1 + ".");
  w.figure(f1, "rigid-body", 0.7);
  w.section("Worked example");
  const examples::RotatingBody& e = n.body;
  d.paragraph("An arm {B} on a turntable is turned by ᴬ<sub>B</sub>R = rpy" + par3(e.rpy) + " (" +
              par(e.rpy.z() * 180 / M_PI) + "° about z) from {A}; it turns with Ω = " +
              par3(e.body.omega) + " rad/s and speeds up with Ω̇ = " + par3(e.body.omegadot) +
              " rad/s², on a cart whose "
              "acceleration is <sup>A</sup>V̇<sub>BORG</sub> = " +
              par3(e.body.vdot) + " m/s². The point Q = " + par3(e.point.position) +
              " m is fixed in {B}. (The numbers are " + escape_markup(origin(e.provenance)) +
              "; the lesson and the figure use the same.) lib's <tt>point_acceleration</tt> gives, "
              "term by term:");
  auto v3 = [](const Vec3& v) { return "(" + num(v(0)) + ", " + num(v(1)) + ", " + num(v(2)) + ")"; };
  d.table({"Term", "Expression", "Value (m/s²)"},
          {{"origin", "<sup>A</sup>V̇<sub>BORG</sub>", v3(n.acc.origin)},
           {"tangential", "Ω̇ × R Q", v3(n.acc.tangential)},
           {"centripetal", "Ω × (Ω × R Q)", v3(n.acc.centripetal)},
           {"total", "<sup>A</sup>V̇<sub>Q</sub>", v3(n.acc.total)}},
          {0.25, 0.35, 0.4});
  w.exercises("rigid-body-acceleration");
  w.section("Paper questions");
  w.paper_question("Why does a point fixed in a frame that rotates at constant angular velocity "
                   "still accelerate? Name the term and its direction.",
                   "The centripetal term Ω × (Ω × R Q) is non-zero whenever Ω ≠ 0 and Q is off the "
                   "axis; it points from Q towards the rotation axis (here " +
                       v3(n.acc.centripetal) + " m/s²).");
  w.paper_question("Q moves in {B} with velocity <sup>B</sup>V<sub>Q</sub>. Which two terms must be added "
                   "to Equation " + e_lin + "?",
                   "The Coriolis term 2 Ω × R <sup>B</sup>V<sub>Q</sub> and the relative acceleration "
                   "R <sup>B</sup>V̇<sub>Q</sub>.");
  w.check_yourself({"□ I can write <sup>A</sup>V̇<sub>Q</sub> from memory and name each term.",
                    "□ I know why the angular accelerations of chained frames need a cross-product term."});
}

// Chapter 2

void chapter_inertia(Writer& w) {
  Document& d = w.d;
  const Numbers& n = w.n;
  w.begin_chapter("Inertia tensors", "ch2");
  w.goals({"• Describe the mass distribution of a rigid body by its inertia tensor.",
           "• Compute the moments and products of inertia of a box.",
           "• Move a tensor to another point with the parallel-axis theorem."});
  w.section("Theory");
  d.paragraph("The inertia tensor of a body in frame {A}:");
  d.math_row({MathItem::t("<sup>A</sup>I = "),
              MathItem::m({{"I<sub>xx</sub>", "−I<sub>xy</sub>", "−I<sub>xz</sub>"},
                           {"−I<sub>xy</sub>", "I<sub>yy</sub>", "−I<sub>yz</sub>"},
                           {"−I<sub>xz</sub>", "−I<sub>yz</sub>", "I<sub>zz</sub>"}})},
             w.next_eq());
  d.equations({"I<sub>xx</sub>\t = ∭<sub>V</sub> (y² + z²) ρ dV,   I<sub>xy</sub> = ∭<sub>V</sub> x y ρ dV",
               "I<sub>yy</sub>\t = ∭<sub>V</sub> (x² + z²) ρ dV,   I<sub>xz</sub> = ∭<sub>V</sub> x z ρ dV",
               "I<sub>zz</sub>\t = ∭<sub>V</sub> (x² + y²) ρ dV,   I<sub>yz</sub> = ∭<sub>V</sub> y z ρ dV"},
              w.next_eq());
  d.paragraph("The diagonal entries are the <i>moments</i> of inertia, the others the <i>products</i> "
              "of inertia. In the principal axes the products vanish. The parallel-axis theorem "
              "moves the tensor from the centre of mass C to a point A at P<sub>C</sub>:");
  d.equations({"<sup>A</sup>I\t = <sup>C</sup>I + m (P<sub>C</sub><sup>T</sup>P<sub>C</sub> 𝟙 − "
               "P<sub>C</sub>P<sub>C</sub><sup>T</sup>)"},
              w.next_eq());
  const std::string f = w.next_fig();
  w.section("Worked example");
  d.paragraph("A solid box of mass " + par(n.solid.mass) +
              " kg with sides a = " + par(n.solid.size.x()) + ", b = " + par(n.solid.size.y()) +
              ", c = " + par(n.solid.size.z()) + " m (" + f + "; " +
              escape_markup(origin(n.solid.provenance)) +
              ", as in the lesson); lib's <tt>solid_box</tt> gives the tensor "
              "about its centre:");
  d.math_row({MathItem::t("<sup>C</sup>I = "), MathItem::m(matrix_cells(n.box.I_com, 5)),
              MathItem::t(" kg m²")});
  w.figure(f, "box-inertia", 0.6);
  w.exercises("inertia-tensors");
  w.section("Paper questions");
  w.paper_question("Show that I<sub>xx</sub> of a box with sides a, b, c is m (b² + c²)/12.",
                   "∭ (y² + z²) ρ dV over the box: ρ a c b³/12 + ρ a b c³/12 = m (b² + c²)/12. For "
                   "the example: " + num(n.box.I_com(0, 0), 5) + " kg m².", 5);
  w.paper_question("Why are the products of inertia of the box zero in its centre frame?",
                   "The box is symmetric about each coordinate plane through C, so the odd integrands "
                   "x y, x z, y z integrate to zero.");
  w.check_yourself({"□ I know the sign convention of the off-diagonal entries.",
                    "□ I can apply the parallel-axis theorem to a tensor."});
}

// Chapter 3

void chapter_newton_euler(Writer& w) {
  Document& d = w.d;
  const Numbers& n = w.n;
  w.begin_chapter("The iterative Newton-Euler formulation", "ch3");
  w.goals({"• State Newton's and Euler's equations for one link.",
           "• Run the outward iterations (velocities, accelerations) and the inward iterations "
           "(forces, torques).",
           "• Compute the gravity torques of the Puma 560 at its nominal pose."});
  w.section("Theory");
  d.equations({"F\t = m v̇<sub>C</sub>", "N\t = <sup>C</sup>I ω̇ + ω × <sup>C</sup>I ω"}, w.next_eq());
  d.paragraph(
      "<i>Determine the joint torques required to follow a specified trajectory, assuming "
      "the joint positions, velocities and accelerations are known.</i> "
      "<b>Outward iterations</b>, i : 0 → " +
      std::to_string(n.puma.n() - 1) + ":");
  d.equations(
      {"<sup>i+1</sup>ω<sub>i+1</sub>\t = <sup>i+1</sup><sub>i</sub>R <sup>i</sup>ω<sub>i</sub> + "
       "θ̇<sub>i+1</sub> <sup>i+1</sup>Ẑ<sub>i+1</sub>",
       "<sup>i+1</sup>ω̇<sub>i+1</sub>\t = <sup>i+1</sup><sub>i</sub>R <sup>i</sup>ω̇<sub>i</sub> + "
       "<sup>i+1</sup><sub>i</sub>R <sup>i</sup>ω<sub>i</sub> × θ̇<sub>i+1</sub> <sup>i+1</sup>Ẑ<sub>i+1</sub> "
       "+ θ̈<sub>i+1</sub> <sup>i+1</sup>Ẑ<sub>i+1</sub>",
       "<sup>i+1</sup>v̇<sub>i+1</sub>\t = <sup>i+1</sup><sub>i</sub>R (<sup>i</sup>ω̇<sub>i</sub> × "
       "<sup>i</sup>P<sub>i+1</sub> + <sup>i</sup>ω<sub>i</sub> × (<sup>i</sup>ω<sub>i</sub> × "
       "<sup>i</sup>P<sub>i+1</sub>) + <sup>i</sup>v̇<sub>i</sub>)",
       "<sup>i+1</sup>v̇<sub>C<sub>i+1</sub></sub>\t = <sup>i+1</sup>ω̇<sub>i+1</sub> × "
       "<sup>i+1</sup>P<sub>C<sub>i+1</sub></sub> + <sup>i+1</sup>ω<sub>i+1</sub> × "
       "(<sup>i+1</sup>ω<sub>i+1</sub> × <sup>i+1</sup>P<sub>C<sub>i+1</sub></sub>)",
       "\t + <sup>i+1</sup>v̇<sub>i+1</sub>",
       "<sup>i+1</sup>F<sub>i+1</sub>\t = m<sub>i+1</sub> <sup>i+1</sup>v̇<sub>C<sub>i+1</sub></sub>",
       "<sup>i+1</sup>N<sub>i+1</sub>\t = <sup>C<sub>i+1</sub></sup>I<sub>i+1</sub> "
       "<sup>i+1</sup>ω̇<sub>i+1</sub> + <sup>i+1</sup>ω<sub>i+1</sub> × <sup>C<sub>i+1</sub></sup>I<sub>i+1</sub> "
       "<sup>i+1</sup>ω<sub>i+1</sub>"},
      w.next_eq());
  d.paragraph("<b>Inward iterations</b>, i : " + std::to_string(n.puma.n()) + " → 1:");
  d.equations({"<sup>i</sup>f<sub>i</sub>\t = <sup>i</sup><sub>i+1</sub>R <sup>i+1</sup>f<sub>i+1</sub> + "
               "<sup>i</sup>F<sub>i</sub>",
               "<sup>i</sup>n<sub>i</sub>\t = <sup>i</sup>N<sub>i</sub> + <sup>i</sup><sub>i+1</sub>R "
               "<sup>i+1</sup>n<sub>i+1</sub> + <sup>i</sup>P<sub>C<sub>i</sub></sub> × <sup>i</sup>F<sub>i</sub>",
               "\t + <sup>i</sup>P<sub>i+1</sub> × <sup>i</sup><sub>i+1</sub>R <sup>i+1</sup>f<sub>i+1</sub>",
               "τ<sub>i</sub>\t = <sup>i</sup>n<sub>i</sub><sup>T</sup> <sup>i</sup>Ẑ<sub>i</sub>"},
              w.next_eq());
  const std::string f1 = w.next_fig();
  d.paragraph("The data flow of both passes is drawn in " + f1 + ".");
  w.figure(f1, "newton-euler-flow", 1.0);
  w.section("Worked example: the Puma 560 at qn");
  d.paragraph("At rest (q̇ = q̈ = 0) only gravity loads the joints. lib's <tt>rne</tt> gives, as the "
              "toolbox's <tt>p560.rne(qn, qz, qz)</tt>:");
  d.math_row({MathItem::t("τ(q<sub>n</sub>) = "), MathItem::m({cells(n.tau_qn)}), MathItem::t(" N m")});
  d.paragraph("so joint 2 needs " + num(n.tau_qn(1)) + " N m and joint 3 " + num(n.tau_qn(2)) +
              " N m. Without gravity, <tt>rne(qn, qz, qz, 'gravity', [0 0 0])</tt> = " +
              row_text(n.tau_qn_nograv) + ". Spinning joint 1 at " + par(n.qd1(0)) +
              " rad/s without gravity: " + row_text(n.tau_qd1) + ".");
  const std::string f2 = w.next_fig();
  d.paragraph("The pose is shown in " + f2 + ".");
  w.figure(f2, "puma-qn", 0.6);
  w.exercises("newton-euler");
  w.section("Paper questions");
  w.paper_question("Why does the algorithm start the outward iterations with v̇<sub>0</sub> = (0, 0, g) "
                   "instead of adding gravity to every link?",
                   "Accelerating the base upward by g is equivalent to gravity acting on every link; "
                   "it propagates through the outward pass at no extra cost.");
  w.paper_question("What is the cost of RNE for an n-joint arm and why?",
                   "O(n): one outward and one inward pass, each a fixed amount of work per link.");
  w.check_yourself({"□ I can say which quantities flow outward and which inward.",
                    "□ I can reproduce τ(q<sub>n</sub>)<sub>2</sub> = " + num(n.tau_qn(1)) + " N m."});
}

// Chapter 4

void chapter_eom(Writer& w) {
  Document& d = w.d;
  const Numbers& n = w.n;
  w.begin_chapter("The equations of motion", "ch4");
  w.goals({"• Read the rigid-body equations of motion term by term.",
           "• Obtain M(q), C(q, q̇), G(q), friction and the base wrench from inverse dynamics.",
           "• See the effect of a payload on the inertia and on the base force."});
  w.section("Theory");
  d.equations({"Q\t = M(q) q̈ + C(q, q̇) q̇ + F(q̇) + G(q) + J(q)<sup>T</sup> W"}, w.next_eq());
  d.paragraph("M is the joint-space inertia matrix, C the Coriolis and centripetal matrix, F the "
              "friction, G the gravity load and J<sup>T</sup>W the torque of a wrench W at the "
              "end-effector. Each term is one call of inverse dynamics: G(q) = rne(q, 0, 0), "
              "column j of M(q) = rne(q, 0, e<sub>j</sub>) without gravity, C(q, q̇) q̇ = rne(q, q̇, 0) "
              "without gravity.");
  w.section("The toolbox session, computed by lib");
  d.paragraph("Gravity load at the nominal pose (<tt>p560.gravload(qn)</tt>):");
  d.math_row({MathItem::t("G(q<sub>n</sub>) = "), MathItem::m({cells(n.G_qn)})});
  d.paragraph("Inertia matrix (<tt>p560.inertia(qn)</tt>), diagonal " + row_text(n.M_qn.diagonal()) + ":");
  d.math_row({MathItem::t("M(q<sub>n</sub>) = "), MathItem::m(matrix_cells(n.M_qn))}, w.next_eq());
  d.paragraph(
      "Like the toolbox's, this M includes the motors' inertia G²J<sub>m</sub> on the diagonal. "
      "The rigid-body M of the links alone, which the programming exercise asks for, has "
      "diagonal " +
      row_text(n.M_rigid_qn.diagonal()) + ".");
  const std::string f1 = w.next_fig(), f2 = w.next_fig();
  d.paragraph(f1 + " shows M(q<sub>n</sub>) as an image; " + f2 +
              " the joint trajectory "
              "<tt>" +
              jtraj_call(n.session) + "</tt> whose gravity torques are listed in Table " +
              std::to_string(w.chapter) + ".1.");
  w.figure(f1, "inertia-qn", 0.55);
  w.figure(f2, "jtraj", 0.75);
  std::vector<std::vector<std::string>> rows;
  for (int i = 0; i < n.q_traj.rows(); ++i)
    rows.push_back({std::to_string(i + 1), num(n.q_traj(i, 1)), num(n.q_traj(i, 2)),
                    num(n.tau_traj(i, 1)), num(n.tau_traj(i, 2))});
  d.table(
      {"step", "q<sub>2</sub>", "q<sub>3</sub>", "τ<sub>2</sub> (N m)", "τ<sub>3</sub> (N m)"},
      rows, {0.12, 0.22, 0.22, 0.22, 0.22},
      "Table " + std::to_string(w.chapter) + ".1  rne(q, 0·q, 0·q) along " + jtraj_call(n.session));
  d.paragraph("Coriolis matrix for q̇ = (" + row_text_commas(n.qd_coriolis) +
              ") (<tt>p560.coriolis(qn, qd)</tt>):");
  d.math_row({MathItem::t("C = "), MathItem::m(matrix_cells(n.C_qn))});
  const std::string f3 = w.next_fig();
  d.paragraph("Friction of joint 1 (viscous and Coulomb, motor side times the gear ratio) is "
              "plotted in " + f3 + ".");
  w.figure(f3, "friction-joint1", 0.7);
  w.section("Payload and base force");
  d.paragraph("After <tt>p560.payload(" + par(n.session.payload_mass) + ", [" +
              par(n.session.payload_offset.x()) + " " + par(n.session.payload_offset.y()) + " " +
              par(n.session.payload_offset.z()) + "])</tt> the inertia grows:");
  d.math_row({MathItem::t("M<sub>loaded</sub>(q<sub>n</sub>) = "), MathItem::m(matrix_cells(n.M_loaded))});
  d.paragraph("The wrench the base exerts on link 1 (<tt>[Q, Wb] = rne(qn, qz, qz)</tt>):");
  std::vector<std::string> wb;
  for (int i = 0; i < 6; ++i) wb.push_back(num(n.base_wrench(i)));
  d.math_row({MathItem::t("W<sub>b</sub><sup>T</sup> = "), MathItem::m({wb})});
  d.paragraph("The vertical force " + num(n.base_wrench(2)) + " N equals the total mass " +
              num(n.loaded_mass, 2) + " kg times g = " + par(n.puma_g) +
              " m/s²: at rest the base carries the whole arm.");
  const std::string f4 = w.next_fig();
  d.paragraph(f4 + " draws this wrench at the base of the loaded arm.");
  w.figure(f4, "base-wrench", 0.7);
  w.exercises("equations-of-motion");
  w.section("Paper questions");
  w.paper_question(
      "Why is the vertical base force " + num(n.base_wrench(2)) + " N, independent of the pose?",
      "At rest the base must carry the weight of every link: Σ m g = " + num(n.loaded_mass, 2) +
          " × " + par(n.puma_g) + " = " + num(n.loaded_mass * n.puma_g) + " N.");
  w.paper_question("Which entries of M change most with the payload, and why?",
                   "M<sub>11</sub>, M<sub>22</sub>, M<sub>33</sub> (the big joints) gain most: the payload "
                   "sits far from their axes; M<sub>66</sub> is unchanged because the payload is on joint 6's axis.");
  w.check_yourself({"□ I can obtain each term of the equations of motion from rne.",
                    "□ I can explain " + num(n.base_wrench(2)) + " N = " + num(n.loaded_mass, 2) +
                        " kg × " + par(n.puma_g) + " m/s²."});
}

// Chapter 5

void chapter_lagrange(Writer& w) {
  Document& d = w.d;
  const Numbers& n = w.n;
  w.begin_chapter("The Lagrangian formulation", "ch5");
  w.goals({"• Build the Lagrangian L = k − u of the two-link arm.",
           "• Apply the Euler-Lagrange equation and collect M, C and G.",
           "• Compare with the Newton-Euler result."});
  w.section("Theory");
  d.equations({"ℒ(Θ, Θ̇)\t = k(Θ, Θ̇) − u(Θ)", "d/dt ∂ℒ/∂Θ̇ − ∂ℒ/∂Θ\t = τ"}, w.next_eq());
  d.paragraph("For the planar two-link arm (θ<sub>1</sub> from x<sub>0</sub>, θ<sub>2</sub> from link 1, "
              "gravity along −y<sub>0</sub>):");
  d.equations({"k<sub>1</sub>\t = ½ m<sub>1</sub> l<sub>c1</sub>² θ̇<sub>1</sub>² + ½ I<sub>1</sub> θ̇<sub>1</sub>²",
               "k<sub>2</sub>\t = ½ m<sub>2</sub> (l<sub>1</sub>² θ̇<sub>1</sub>² + l<sub>c2</sub>² (θ̇<sub>1</sub>+θ̇<sub>2</sub>)² "
               "+ 2 l<sub>1</sub> l<sub>c2</sub> c<sub>2</sub> θ̇<sub>1</sub>(θ̇<sub>1</sub>+θ̇<sub>2</sub>)) + ½ I<sub>2</sub> (θ̇<sub>1</sub>+θ̇<sub>2</sub>)²",
               "u<sub>1</sub>\t = m<sub>1</sub> g l<sub>c1</sub> s<sub>1</sub>,   u<sub>2</sub> = m<sub>2</sub> g "
               "(l<sub>1</sub> s<sub>1</sub> + l<sub>c2</sub> s<sub>12</sub>)",
               "M<sub>11</sub>\t = m<sub>1</sub> l<sub>c1</sub>² + m<sub>2</sub> (l<sub>1</sub>² + l<sub>c2</sub>² + "
               "2 l<sub>1</sub> l<sub>c2</sub> c<sub>2</sub>) + I<sub>1</sub> + I<sub>2</sub>",
               "M<sub>12</sub>\t = M<sub>21</sub> = m<sub>2</sub> (l<sub>c2</sub>² + l<sub>1</sub> l<sub>c2</sub> c<sub>2</sub>) + I<sub>2</sub>,"
               "   M<sub>22</sub> = m<sub>2</sub> l<sub>c2</sub>² + I<sub>2</sub>",
               "G<sub>1</sub>\t = (m<sub>1</sub> l<sub>c1</sub> + m<sub>2</sub> l<sub>1</sub>) g c<sub>1</sub> + "
               "m<sub>2</sub> l<sub>c2</sub> g c<sub>12</sub>,   G<sub>2</sub> = m<sub>2</sub> l<sub>c2</sub> g c<sub>12</sub>"},
              w.next_eq());
  w.section("Worked example: the twolink model");
  d.paragraph("With m<sub>1</sub> = " + num(n.p2.m1, 1) + ", m<sub>2</sub> = " + num(n.p2.m2, 1) +
              " kg, l<sub>1</sub> = " + num(n.p2.l1, 1) +
              " m, l<sub>c1</sub> = l<sub>c2</sub> = " + num(n.p2.lc1, 2) +
              " m, at θ = q<sub>n</sub> = (" + num(n.lag_theta(0)) + ", " + num(n.lag_theta(1)) +
              ") rad, θ̇ = (" + par(n.lag_thetad(0)) + ", " + par(n.lag_thetad(1)) +
              ") rad/s, θ̈ = (" + par(n.lag_thetadd(0)) + ", " + par(n.lag_thetadd(1)) +
              ") rad/s², lib's "
              "<tt>planar_2r_dynamics</tt> gives:");
  d.table({"Quantity", "Value"},
          {{"k<sub>1</sub>, k<sub>2</sub> (J)", num(n.lag.k1) + ", " + num(n.lag.k2)},
           {"u<sub>1</sub>, u<sub>2</sub> (J)", num(n.lag.u1) + ", " + num(n.lag.u2)},
           {"ℒ = k − u (J)", num(n.lag.L)},
           {"M<sub>11</sub>, M<sub>12</sub>, M<sub>22</sub>", num(n.lag.M(0, 0)) + ", " + num(n.lag.M(0, 1)) + ", " + num(n.lag.M(1, 1))},
           {"G (N m)", num(n.lag.G(0)) + ", " + num(n.lag.G(1))},
           {"τ (N m)", num(n.lag.tau(0)) + ", " + num(n.lag.tau(1))}},
          {0.4, 0.6});
  const std::string f = w.next_fig();
  d.paragraph(f + " compares the Lagrangian torques with Newton-Euler along a motion.");
  w.figure(f, "ne-vs-lagrange", 0.75);
  w.exercises("lagrange");
  w.section("Paper questions");
  w.paper_question("Show that ∂ℒ/∂θ̇ = M(θ) θ̇ for the two-link arm.",
                   "k = ½ θ̇<sup>T</sup> M(θ) θ̇ with M symmetric and u independent of θ̇, so "
                   "∂ℒ/∂θ̇ = ∂k/∂θ̇ = M θ̇. Here: (" + num(n.lag.dL_dthetad(0)) + ", " +
                       num(n.lag.dL_dthetad(1)) + ").",
                   5);
  w.paper_question("When would you prefer Lagrange over Newton-Euler?",
                   "For closed-form, symbolic models of small arms (insight, control design); "
                   "Newton-Euler is O(n) and better for numeric inverse dynamics of long chains.");
  w.check_yourself({"□ I can write k and u for a two-link arm.",
                    "□ I know that both formulations give the same τ."});
}

// Chapter 6

void chapter_statics(Writer& w) {
  Document& d = w.d;
  const Numbers& n = w.n;
  w.begin_chapter("Static forces", "ch6");
  w.goals({"• Relate joint torques and task-space forces: τ = J(q)<sup>T</sup> F<sub>tip</sub>.",
           "• State the dimensions of τ, J and F.",
           "• Compute the torques that hold a " + par(n.arm.load_mass) +
               " kg weight with a two-link arm."});
  w.section("Theory");
  d.paragraph("<b>Kinematics</b> studies motion without the forces causing it; <b>kinetics</b> (dynamics) "
              "studies the forces. Statics tells us the joint torques that counteract external "
              "forces at the end-effector:");
  d.equations({"τ\t = J(q)<sup>T</sup> F<sub>tip</sub>,   τ: n×1,  J: 6×n,  F<sub>tip</sub>: 6×1"}, w.next_eq());
  d.paragraph("With forces only (F<sub>x</sub>, F<sub>y</sub>, F<sub>z</sub>) use the upper half "
              "J<sub>p</sub> of the Jacobian. For the planar two-link arm:");
  d.math_row({MathItem::t("J<sup>T</sup> = "),
              MathItem::m({{"−l<sub>1</sub>s<sub>1</sub> − l<sub>2</sub>s<sub>12</sub>",
                            "l<sub>1</sub>c<sub>1</sub> + l<sub>2</sub>c<sub>12</sub>"},
                           {"−l<sub>2</sub>s<sub>12</sub>", "l<sub>2</sub>c<sub>12</sub>"}})},
             w.next_eq());
  const examples::StaticsArm& arm = n.arm;
  const std::string F = par(-arm.tip_force()(1));  // the weight m g, printed as the lecture does
  w.section("Worked example: holding " + par(arm.load_mass) + " kg");
  d.paragraph("At θ<sub>1</sub> = " + par(arm.theta(0)) + ", θ<sub>2</sub> = " + par(arm.theta(1)) +
              " the tip force is the weight, F<sub>tip</sub> = (0, −m g) = (0, " +
              par(arm.tip_force()(1)) + ") N with m = " + par(arm.load_mass) +
              " kg and g = " + par(arm.g) + " m/s² (" + escape_markup(origin(arm.load)) + "):");
  d.math_row(
      {MathItem::t("τ = "),
       MathItem::m({{"0", "l<sub>1</sub> + l<sub>2</sub>"}, {"0", "l<sub>2</sub>"}}),
       MathItem::m({{"0"}, {"−" + F}}), MathItem::t(" = "),
       MathItem::m({{"−" + F + "(l<sub>1</sub> + l<sub>2</sub>)"}, {"−" + F + " l<sub>2</sub>"}})},
      w.next_eq());
  const std::string f = w.next_fig();
  d.paragraph("Result: τ<sub>1</sub> = −" + F + "(l1+l2) and τ<sub>2</sub> = −" + F +
              " l2. With l<sub>1</sub> = " + par(arm.l1) + " m, l<sub>2</sub> = " + par(arm.l2) +
              " m (" + escape_markup(origin(arm.arm)) + ") lib's <tt>planar_2r_statics</tt> gives τ = (" +
              num(n.statics_tau(0), 0) + ", " + num(n.statics_tau(1), 0) + ") N m, i.e. −" + F +
              "(l1+l2) = " + num(n.statics_tau(0), 0) + " (" + f +
              "; the lesson and the figure use the same arm).");
  w.figure(f, "two-link-statics", 0.65);
  w.exercises("statics");
  w.section("Paper questions");
  w.paper_question("What are the dimensions of τ, J and F for a 6-joint arm and a full wrench?",
                   "τ is 6×1 (n×1), J is 6×6 (6×n), so Jᵀ is n×6, F is 6×1.");
  const Eigen::Vector2d raised(M_PI / 2, 0);  // the arm pointing straight up
  const Eigen::Vector2d up =
      planar_2r_statics(arm.l1, arm.l2, raised(0), raised(1), arm.tip_force());
  w.paper_question("Compute τ for the " + par(arm.load_mass) +
                       " kg example at θ<sub>1</sub> = " + par(raised(0) * 180 / M_PI) +
                       "°, θ<sub>2</sub> = " + par(raised(1) * 180 / M_PI) + "°. Explain.",
                   "J<sup>T</sup> first row = (−(l1+l2), 0): τ = (" + num(up(0), 0) + ", " +
                       num(up(1), 0) +
                       ") — the weight acts along the vertical arm, no moment about the joints.",
                   5);
  w.check_yourself({"□ I can write Jᵀ for the two-link arm.",
                    "□ I get " + num(n.statics_tau(0), 0) + " N m for l1 = " + par(arm.l1) +
                        " m, l2 = " + par(arm.l2) + " m."});
}

// Chapter 7

void chapter_ethics(Writer& w) {
  Document& d = w.d;
  const Numbers& n = w.n;
  w.begin_chapter("Ethics in robotics", "ch7");
  w.goals({"• Define ethics in robotics and its impact areas.",
           "• Discuss dilemmas of human-robot interaction and autonomous weapons.",
           "• Apply the principles for ethical robotics to a scenario."});
  w.section("Understanding the impact");
  d.paragraph("Ethics in robotics refers to the moral principles that govern the design, development, "
              "deployment and use of robots and autonomous systems. It involves considering the "
              "societal, environmental and individual implications of these technologies. Table 7.1 "
              "lists the areas the lecture names, with the question each raises.");
  d.table({"Impact area", "Question to ask"},
          {{"Safety", "Can the robot harm people around it? What forces can it exert? (Chapter 4–6)"},
           {"Privacy", "What does it sense and record, and who sees it?"},
           {"Employment", "Whose work does it change or replace?"},
           {"Autonomy", "Which decisions does it take without a human?"},
           {"Bias", "Does it work equally well for everyone?"}},
          {0.25, 0.75}, "Table 7.1  The lecture's impact areas");
  w.section("Ethical dilemmas");
  d.bullets({"<b>Human-robot interaction.</b> As robots become integrated into society, dilemmas arise in "
             "how humans interact with them; robot rights, responsibilities and moral agency challenge "
             "traditional frameworks.",
             "<b>Autonomous weapons.</b> Delegating life-and-death decisions to machines raises grave "
             "concerns; international regulation to prevent misuse is paramount."});
  w.section("Principles and moving forward");
  d.paragraph("<b>Principles for ethical robotics:</b> transparency, accountability, privacy, fairness, "
              "beneficence. <b>Moving forward:</b> a collaborative approach, education and awareness, "
              "continuous evaluation. Company statements such as Boston Dynamics' ethical principles "
              "(curiosity and respect for humans and animals; the human element in human-robot "
              "partnerships) are one example of putting these into words.");
  w.section("Scenarios");
  bool listed = false;
#ifdef DYNLAB_WORKBOOK_HAVE_ETHICS
  try {
    const ethics::Catalogue cat = ethics::load_catalogue();
    d.paragraph("The reflection module (<tt>build/bin/ethics-reflection</tt>) ships these scenarios; "
                "pick one, answer its questions there, and use the space below for notes.");
    for (const auto& s : cat.scenarios) {
      std::vector<std::string> lines{escape_markup(s.summary)};
      for (const auto& q : s.questions) lines.push_back("• " + escape_markup(q));
      d.box(s.title + "  (" + s.id + ")", lines, 0.96, 0.96, 0.96);
    }
    listed = !cat.scenarios.empty();
  } catch (const std::exception&) {
    listed = false;
  }
#endif
  if (!listed)
    d.box("Scenarios — to be filled in",
          {"The ethics module's scenario list was not available when this workbook was built. "
           "Your instructor will hand out the scenarios; note the one you discuss here."},
          1.0, 0.93, 0.93);
  w.section("Paper questions");
  w.paper_question(
      "A collaborative arm holds a " + par(n.arm.load_mass) +
          " kg part near a worker. Which impact "
          "areas and principles apply, and which number from Chapter 6 matters?",
      "Safety first (the arm must exert " + num(n.statics_tau(0), 0) +
          " N m at joint 1 just to hold the part; a fault "
          "could release or swing it), then accountability and transparency: the worker must know "
          "the arm's limits. Look for force limits and a protective stop.",
      6);
  w.paper_question("Name one argument for and one against autonomous weapons, and the principle each uses.",
                   "For: fewer soldiers at risk (beneficence, contested). Against: no human accountable "
                   "for a lethal decision (accountability); calls for international regulation.",
                   6);
  w.check_yourself({"□ I can name the five impact areas and the five principles.",
                    "□ I can connect a torque or force number to a safety argument."});
}

// Appendix

void appendix(Writer& w) {
  Document& d = w.d;
  const Numbers& n = w.n;
  d.set_header("Appendix");
  d.chapter_heading("Appendix", "Model parameters and notation", "appendix");
  w.pages["appendix"] = d.page();
  if (!d.dry())
    w.outline_parent = cairo_pdf_surface_add_outline(d.surface(), CAIRO_PDF_OUTLINE_ROOT,
                                                     "Appendix: parameters and notation",
                                                     "dest='appendix'", static_cast<cairo_pdf_outline_flags_t>(0));
  w.chapter = 8;
  auto params = [&](const Model& m, const std::string& title) {
    std::vector<std::vector<std::string>> rows;
    const Robot& r = m.robot();
    for (int i = 0; i < r.n(); ++i) {
      const Link& l = r.links[static_cast<std::size_t>(i)];
      rows.push_back({std::to_string(i + 1), num(l.dh.d, 4), num(l.dh.a, 4), num(l.dh.alpha, 4),
                      num(l.dyn.m, 2),
                      num(l.dyn.r(0), 3) + " " + num(l.dyn.r(1), 3) + " " + num(l.dyn.r(2), 3),
                      num(l.dyn.I(0, 0), 3) + " " + num(l.dyn.I(1, 1), 3) + " " + num(l.dyn.I(2, 2), 3),
                      num(l.dyn.Jm, 5), num(l.dyn.G, 2)});
    }
    d.table({"j", "d (m)", "a (m)", "α (rad)", "m (kg)", "r (m)", "I<sub>xx</sub> I<sub>yy</sub> I<sub>zz</sub>",
             "J<sub>m</sub>", "G"},
            rows, {0.05, 0.09, 0.09, 0.1, 0.09, 0.19, 0.19, 0.1, 0.1}, title);
  };
  w.section("Puma 560");
  params(n.puma, "Table A.1  Puma 560 (standard DH), total mass " + num(n.puma.total_mass(), 2) + " kg");
  d.paragraph("Named configurations: q<sub>z</sub> = (" + row_text(n.qz) + "), q<sub>r</sub> = (" +
              row_text(n.qr) + "), q<sub>n</sub> = (" + row_text(n.qn) + ").");
  w.section("Two-link arm");
  params(n.two, "Table A.2  twolink, total mass " + num(n.two.total_mass(), 2) + " kg");
  w.section("Notation");
  d.table({"Symbol", "Meaning"},
          {{"{A}, {B}", "coordinate frames"},
           {"<sup>A</sup><sub>B</sub>R", "rotation of {B} relative to {A}"},
           {"<sup>A</sup>V<sub>Q</sub>, <sup>A</sup>V̇<sub>Q</sub>", "velocity and acceleration of point Q in {A}"},
           {"<sup>A</sup>Ω<sub>B</sub>, <sup>A</sup>Ω̇<sub>B</sub>", "angular velocity and acceleration of {B} in {A}"},
           {"<sup>C</sup>I", "inertia tensor about the centre of mass"},
           {"<sup>i</sup>P<sub>C<sub>i</sub></sub>", "centre of mass of link i in {i}"},
           {"<sup>i</sup>f<sub>i</sub>, <sup>i</sup>n<sub>i</sub>", "force and moment exerted on link i by link i−1"},
           {"q, q̇, q̈ (θ, θ̇, θ̈)", "joint positions, velocities, accelerations"},
           {"M, C, F, G", "inertia matrix, Coriolis matrix, friction, gravity load"},
           {"J, J<sub>p</sub>", "manipulator Jacobian and its upper (force) half"},
           {"W, F<sub>tip</sub>", "end-effector wrench and tip force"},
           {"s<sub>12</sub>, c<sub>12</sub>", "sin(θ<sub>1</sub>+θ<sub>2</sub>), cos(θ<sub>1</sub>+θ<sub>2</sub>)"}},
          {0.3, 0.7}, "Table A.3  Notation");
}

void render(Writer& w) {
  title_page(w);
  const std::vector<TocEntry> toc{{"1. Rigid-body acceleration", "ch1"},
                                  {"2. Inertia tensors", "ch2"},
                                  {"3. The iterative Newton-Euler formulation", "ch3"},
                                  {"4. The equations of motion", "ch4"},
                                  {"5. The Lagrangian formulation", "ch5"},
                                  {"6. Static forces", "ch6"},
                                  {"7. Ethics in robotics", "ch7"},
                                  {"Appendix: model parameters and notation", "appendix"}};
  contents_page(w, toc);
  chapter_rigid_body(w);
  chapter_inertia(w);
  chapter_newton_euler(w);
  chapter_eom(w);
  chapter_lagrange(w);
  chapter_statics(w);
  chapter_ethics(w);
  appendix(w);
  w.d.flush_floats();
}

cairo_status_t discard(void*, const unsigned char*, unsigned int) { return CAIRO_STATUS_SUCCESS; }

}  // namespace

Result write_workbook(const Options& options, Figures& figures, const fs::path& out) {
  const fs::path folder = out.parent_path().empty() ? fs::path(".") : out.parent_path();
  std::error_code ec;
  if (!fs::is_directory(folder, ec)) throw OutputError("output folder '" + folder.string() + "' does not exist");
  if (access(folder.c_str(), W_OK) != 0)
    throw OutputError("output folder '" + folder.string() + "' is not writable");
  static const Numbers numbers;
  const std::string label = options.edition == Edition::student ? "Student edition" : "Instructor edition";
  std::map<std::string, int> pages;
  {  // pass 1: page numbers for the contents
    cairo_surface_t* s = cairo_pdf_surface_create_for_stream(discard, nullptr, Document::page_w, Document::page_h);
    {
      Document d(s, true, label);
      Writer w{d, figures, options.edition, numbers, pages};
      render(w);
    }
    cairo_surface_finish(s);
    cairo_surface_destroy(s);
  }
  Result result;
  try {
    check_writable_target(out.string());  // before the work: never onto a device, FIFO, link or read-only file
    // The support layer's one atomic write; Cairo writes the PDF by name into its temporary file.
    write_file_atomically_with(out.string(), [&](const std::string& tmp) {
      cairo_surface_t* s = cairo_pdf_surface_create(tmp.c_str(), Document::page_w, Document::page_h);
      if (cairo_surface_status(s) != CAIRO_STATUS_SUCCESS) {
        cairo_surface_destroy(s);
        throw OutputError("cannot write '" + out.string() + "'");
      }
      cairo_pdf_surface_set_metadata(s, CAIRO_PDF_METADATA_TITLE,
                                     ("Lecture 14 workbook: manipulator dynamics and ethics (" + label + ")").c_str());
      cairo_pdf_surface_set_metadata(s, CAIRO_PDF_METADATA_AUTHOR, "dynlab");
      cairo_pdf_surface_set_metadata(s, CAIRO_PDF_METADATA_CREATOR, "dynlab workbook");
      cairo_pdf_surface_set_metadata(s, CAIRO_PDF_METADATA_SUBJECT, "Manipulator dynamics and ethics in robotics");
      {
        std::map<std::string, int> pages2 = pages;
        Document d(s, false, label);
        Writer w{d, figures, options.edition, numbers, pages2};
        render(w);
        result.pages = d.page();
      }
      cairo_surface_finish(s);
      const cairo_status_t st = cairo_surface_status(s);
      cairo_surface_destroy(s);
      if (st != CAIRO_STATUS_SUCCESS) throw OutputError(std::string("cannot write the PDF: ") + cairo_status_to_string(st));
    });
  } catch (const WriteError& e) {
    throw OutputError(e.what());
  }
  return result;
}

}  // namespace dynlab::workbook
