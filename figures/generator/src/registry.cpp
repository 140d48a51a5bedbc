#include <algorithm>
#include <cctype>
#include <cstdio>
#include <cmath>
#include <fstream>
#include <optional>
#include <stdexcept>
#include <system_error>

#include <unistd.h>

#include "common.hpp"
#include "fig_torque_terms.hpp"
#include "fig_force_ellipse.hpp"
#include "fig_ne_lagrange_cost.hpp"
#include "dynlab/model/robot_file.hpp"
#include "dynlab/plot2d/angle_format.hpp"
#include "dynlab/plot2d/ticks.hpp"
#include "dynlab/util/number_format.hpp"

namespace dynlab::figures {

using namespace detail;

Context::Context(double scale_3d) : scale_3d_(scale_3d) {
  if (!(scale_3d > 0) || !std::isfinite(scale_3d)) throw FigureError("3D scale must be positive");
  puma_ = std::make_unique<Model>(load_robot("puma560").robot);
}
Context::~Context() = default;

void Context::set_scale_3d(double scale) {
  if (!(scale > 0) || !std::isfinite(scale)) throw FigureError("3D scale must be positive");
  scale_3d_ = scale;
}

render3d::Renderer& Context::renderer() {
  if (!renderer_) renderer_ = std::make_unique<render3d::Renderer>();
  return *renderer_;
}
const Model& Context::puma() const { return *puma_; }

namespace {

// A spec whose file is its built figure drawn on a page of its natural size.
FigureSpec spec(std::string name, std::string caption, Kind kind, plot2d::Size size, Builder build) {
  FigureSpec s{std::move(name), std::move(caption), kind, size, std::move(build), {}};
  s.draw = [build = s.build, kind, size](Context& ctx, const fs::path& path) {
    const FigurePtr figure = build(ctx);
    if (kind == Kind::plot) {
      save_plot(*figure, path, size);
      return;
    }
    // PNG: the render's own pixels; SVG/PDF: a page of the print size with the render inside.
    const plot2d::Size pixels{double(scaled(ctx, size.width)), double(scaled(ctx, size.height))};
    const double page = plot2d::format_from_path(path) == plot2d::Format::png
                            ? 1
                            : render_print_width_pt / pixels.width;
    save_page(path, {pixels.width * page, pixels.height * page}, *figure);
  };
  return s;
}

}  // namespace

const std::vector<FigureSpec>& registry() {
  static const std::vector<FigureSpec> specs = [] {
    using K = Kind;
    std::vector<FigureSpec> s;
    // The captions name the worked examples' own numbers (dynlab/examples).
    const examples::ToolboxSession& tb = examples::toolbox_session();
    const std::string jtraj_call = "jtraj(" + pose_plain(tb.jtraj_from) + ", " + pose_plain(tb.jtraj_to) +
                                   ", " + std::to_string(tb.jtraj_steps) + ")";
    const std::string payload_call =
        "payload(" + num(tb.payload_mass, "%g") + ", " + bracket(tb.payload_offset) + ")";
    VecX coriolis_qd = VecX::Zero(6);
    coriolis_qd(tb.coriolis_joint) = 1;
    s.push_back(spec("rigid-body", "A point on a rotating body: velocity, tangential and centripetal acceleration",
                     K::plot, {360, 190}, fig_rigid_body));
    s.push_back(spec("box-inertia", "A solid box, its equivalent inertia ellipsoid and principal axes",
                     K::render, {800, 600}, fig_box_inertia));
    s.push_back(spec("newton-euler-flow", "Newton-Euler on a 3-link arm: ω, ω̇, v̇ outward, f, n inward",
                     K::plot, {440, 175}, fig_newton_euler_flow));
    const std::string& robot = lecture_robot_title();
    for (const std::string& config : puma_pose_names()) {
      s.push_back(spec("puma-" + config, "The " + robot + " at " + pose_plain(config), K::render, {1024, 768},
                       [config](Context& ctx) { return fig_puma_pose(ctx, config); }));
    }
    std::string poses;
    for (std::size_t i = 0; i < puma_pose_names().size(); ++i)
      poses += (i == 0 ? "" : i + 1 == puma_pose_names().size() ? " and " : ", ") + pose_plain(puma_pose_names()[i]);
    s.push_back(spec("puma-poses", "The " + robot + " at " + poses + " (2 × 2 sheet)", K::render,
                     {1024, 768}, fig_puma_poses));
    s.push_back(spec("jtraj", jtraj_call + ": joint angles, velocities and accelerations", K::plot,
                     {360, 480}, fig_jtraj));
    s.push_back(spec("gravity-torques", "Gravity torques of joints 2 and 3 along " + jtraj_call,
                     K::plot, {360, 230}, fig_gravity_torques));
    s.push_back(spec("gravity-path", "The " + lecture_robot_title() + " ghosted along " + jtraj_call + ", tool path",
                     K::render, {1024, 768}, fig_gravity_path));
    const std::string qn = pose_plain(tb.configuration);
    s.push_back(spec("inertia-qn", "The joint-space inertia matrix M(" + qn + ")",
                     K::plot, {360, 300}, fig_inertia_qn));
    s.push_back(spec(
        "payload-effect",
        "M(" + qn + ") before and after " + payload_call + ", and the difference",
        K::plot, {800, 300}, fig_payload_effect));
    s.push_back(spec("inertia-q2q3", "M11 and M22 as functions of q2 and q3", K::plot, {640, 320},
                     fig_inertia_grid));
    s.push_back(
        spec("coriolis-qn",
             "The Coriolis matrix C(" + qn + ", q̇) for q̇ = " + bracket(coriolis_qd),
             K::plot, {360, 300}, fig_coriolis));
    s.push_back(spec("friction-joint1", "Friction torque of joint 1: viscous plus asymmetric Coulomb",
                     K::plot, {360, 230}, fig_friction));
    s.push_back(spec("base-wrench",
                     "The base wrench on the " + robot + " at " + qn + " with " + payload_call,
                     K::render, {1024, 768}, fig_base_wrench));
    s.push_back(spec("two-link-statics",
                     "The two-link arm holding " + num(examples::statics_arm().load_mass, "%g") +
                         " kg: tip force and joint torques",
                     K::plot, {360, 240}, fig_two_link_statics));
    s.push_back(spec("ne-vs-lagrange", "|τ_NE − τ_Lagrange| along a random trajectory", K::plot,
                     {420, 230}, fig_ne_vs_lagrange));
    s.push_back(spec("ne-lagrange-cost",
                     "Operations of one τ(q, q̇, q̈): Newton–Euler against Lagrange over n",
                     K::plot, {460, 280}, fig_ne_lagrange_cost));
    s.push_back(spec("torque-terms", "Torques along the timed " + jtraj_call.substr(0, jtraj_call.rfind(',')) +
                         "): G, F, Mq̈ and Cq̇ stacked per joint, the peak marked",
                     K::plot, {560, 420}, fig_torque_terms));
    s.push_back(spec("force-ellipse", "The two-link arm's force ellipse at a bent pose", K::plot, {460, 320},
                     fig_force_ellipse));
    for (FigureSpec& animated : animated_specs()) s.push_back(std::move(animated));  // motion.hpp
    return s;
  }();
  return specs;
}

const FigureSpec& find(const std::string& name) {
  for (const auto& spec : registry())
    if (spec.name == name) return spec;
  std::string names;
  for (const auto& spec : registry()) names += (names.empty() ? "" : ", ") + spec.name;
  throw FigureError("unknown figure '" + name + "' (known: " + names + ")");
}

plot2d::Format parse_format(const std::string& text) {
  std::string t = text;
  std::transform(t.begin(), t.end(), t.begin(), [](unsigned char c) { return std::tolower(c); });
  if (t == "png") return plot2d::Format::png;
  if (t == "svg") return plot2d::Format::svg;
  if (t == "pdf") return plot2d::Format::pdf;
  throw FigureError("unknown format '" + text + "' (use png, svg or pdf)");
}

std::string extension(plot2d::Format format) {
  switch (format) {
    case plot2d::Format::png: return "png";
    case plot2d::Format::svg: return "svg";
    case plot2d::Format::pdf: return "pdf";
  }
  return "png";
}

std::pair<int, int> png_pixel_size(const FigureSpec& spec, const Context& ctx) {
  if (spec.kind == Kind::plot)
    return {static_cast<int>(std::ceil(spec.size.width * 2 - 1e-9)),
            static_cast<int>(std::ceil(spec.size.height * 2 - 1e-9))};
  return {scaled(ctx, spec.size.width), scaled(ctx, spec.size.height)};
}

plot2d::Size natural_size(const FigureSpec& spec, const Context& ctx) {
  if (spec.kind == Kind::plot) return spec.size;
  const auto [w, h] = png_pixel_size(spec, ctx);
  return {double(w), double(h)};
}

std::shared_ptr<const plot2d::Figure> build(Context& ctx, const std::string& name) {
  const FigureSpec& spec = find(name);
  try {
    return spec.build(ctx);
  } catch (const std::runtime_error& e) {
    if (dynamic_cast<const render3d::RenderError*>(&e)) throw;
    throw FigureError(spec.name + ": " + e.what());
  }
}

void prepare_output_folder(const fs::path& out_dir) {
  std::error_code ec;
  fs::create_directories(out_dir, ec);
  if (ec) throw FigureError("cannot create output folder " + out_dir.string() + ": " + ec.message());
  if (!fs::is_directory(out_dir)) throw FigureError(out_dir.string() + " is not a folder");
  if (::access(out_dir.c_str(), W_OK | X_OK) != 0)
    throw FigureError("output folder " + out_dir.string() + " is not writable");
}

fs::path generate(Context& ctx, const std::string& name, const fs::path& out_dir,
                  plot2d::Format format) {
  const FigureSpec& spec = find(name);
  prepare_output_folder(out_dir);
  fs::path path = out_dir / (spec.name + "." + extension(format));
  try {
    spec.draw(ctx, path);
  } catch (const std::runtime_error& e) {
    // Writing failures (the folder vanished, a full disk) are the user's to fix.
    if (dynamic_cast<const render3d::RenderError*>(&e)) throw;
    throw FigureError(spec.name + ": " + e.what());
  }
  return path;
}

namespace {

/// A positive number from the whole of `text` (no trailing characters), or nothing.
std::optional<double> whole_number(const std::string& text) {
  std::size_t used = 0;
  double value = 0;
  try {
    value = std::stod(text, &used);
  } catch (const std::exception&) {
    return std::nullopt;
  }
  if (used != text.size() || !std::isfinite(value)) return std::nullopt;
  return value;
}

}  // namespace

double parse_dpi(const std::string& text) {
  const std::optional<double> dpi = whole_number(text);
  if (!dpi || *dpi < 18 || *dpi > 2400)
    throw FigureError("--dpi '" + text + "' is not a resolution from 18 to 2400 (dots per inch)");
  return *dpi;
}

double parse_width(const std::string& text, double dpi) {
  auto ends_with = [&](const char* unit) {
    const std::string u = unit;
    return text.size() > u.size() && text.compare(text.size() - u.size(), u.size(), u) == 0;
  };
  const bool mm = ends_with("mm"), px = ends_with("px");
  const std::optional<double> w = whole_number(mm || px ? text.substr(0, text.size() - 2) : text);
  const double pixels = w ? (mm ? *w / 25.4 * dpi : *w) : 0;
  if (!w || !(*w > 0) || pixels < 16 || pixels > 20000)
    throw FigureError("--width '" + text +
                      "' is not a width: give pixels (800, 800px) or millimetres (120mm), "
                      "16 to 20000 px");
  return pixels;
}

fs::path generate(Context& ctx, const std::string& name, const fs::path& out_dir,
                  plot2d::Format format, const ExportOptions& options) {
  const FigureSpec& spec = find(name);
  if (!options.dpi && !options.width_px) return generate(ctx, name, out_dir, format);
  prepare_output_folder(out_dir);
  const fs::path path = out_dir / (spec.name + "." + extension(format));
  const double was = ctx.scale_3d();
  try {
    if (spec.kind == Kind::plot) {
      plot2d::CanvasOptions canvas;
      if (options.dpi) canvas.dpi = *options.dpi;
      if (options.width_px) canvas.dpi = *options.width_px * 72 / spec.size.width;
      plot2d::save_figure(*spec.build(ctx), path, spec.size, canvas);
    } else {
      const double pixels = options.width_px ? *options.width_px
                                             : *options.dpi * render_print_width_pt / 72;
      ctx.set_scale_3d(pixels / spec.size.width);
      spec.draw(ctx, path);
      ctx.set_scale_3d(was);
    }
  } catch (const std::runtime_error& e) {
    ctx.set_scale_3d(was);
    if (dynamic_cast<const render3d::RenderError*>(&e)) throw;
    throw FigureError(spec.name + ": " + e.what());
  }
  return path;
}

namespace detail {

int scaled(const Context& ctx, double pixels) {
  return std::max(16, static_cast<int>(std::lround(pixels * ctx.scale_3d())));
}

VecX puma_config(const Context& ctx, const std::string& name) {
  const VecX* q = ctx.puma().robot().configuration(name);
  if (!q) throw std::logic_error("puma560 has no configuration " + name);
  return *q;
}

namespace {

/// The figures' printf-like shorthand ("%g", "%.2f", "%.4g") as a style of dynlab's one number
/// policy, with the typographic minus of typeset labels. Anything else is a programming error.
NumberStyle figure_style(const std::string& format) {
  const std::size_t n = format.size();
  if (format == "%g") return NumberStyle::shortest().typeset();
  if (n == 4 && format[0] == '%' && format[1] == '.' && std::isdigit(static_cast<unsigned char>(format[2]))) {
    const int digits = format[2] - '0';
    if (format[3] == 'f') return NumberStyle::decimals(digits).typeset();
    if (format[3] == 'g') return NumberStyle::significant(digits).typeset();
  }
  throw std::logic_error("num: '" + format + "' is not one of %g, %.<d>f, %.<d>g");
}

}  // namespace

std::string num(double value, const char* format) { return format_number(value, figure_style(format)); }

const Model& session_robot(const Context& ctx) {
  return ctx.state().robot ? *ctx.state().robot : ctx.puma();
}

std::string robot_title(const Model& model) { return model.robot().display_name(); }

namespace {

const Robot& lecture_robot() {
  static const Robot robot = load_robot(examples::toolbox_session().robot).robot;
  return robot;
}

}  // namespace

const std::string& lecture_robot_title() { return lecture_robot().display_name(); }

const std::vector<std::string>& puma_pose_names() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> out;
    for (const NamedConfiguration& c : lecture_robot().configurations) out.push_back(c.name);
    return out;
  }();
  return names;
}

std::string pose_name_markup(const std::string& configuration) {
  return configuration.size() > 1 && configuration[0] == 'q' ? "q<sub>" + configuration.substr(1) + "</sub>"
                                                             : configuration;
}

std::string q_markup(const Model& model, const VecX& q) {
  std::string out = "[";
  for (Eigen::Index i = 0; i < q.size(); ++i) {
    const bool revolute = i < model.n() && model.robot().links[static_cast<std::size_t>(i)].type == JointType::revolute;
    out += (i ? " " : "") + (revolute ? plot2d::format_angle(q(i)) : num(q(i), "%g"));
  }
  return out + "]";
}

std::string robot_title(const Context& ctx) { return robot_title(session_robot(ctx)); }

VecX session_config(const Context& ctx, const std::string& name) {
  const VecX* q = session_robot(ctx).robot().configuration(name);
  if (!q) throw FigureError(session_robot(ctx).robot().name + " has no configuration " + name);
  return *q;
}

VecX session_q(const Context& ctx) {
  if (ctx.state().q) return *ctx.state().q;
  const VecX* q = session_robot(ctx).robot().configuration(ctx.state().session.configuration);
  return q ? *q : VecX::Zero(session_robot(ctx).n());
}

std::string session_q_markup(const Context& ctx) {
  if (!ctx.state().q_label.empty()) return ctx.state().q_label;
  return pose_name_markup(ctx.state().session.configuration);
}

VecX session_qd(const Context& ctx) {
  if (ctx.state().qd) return *ctx.state().qd;
  VecX qd = VecX::Zero(session_robot(ctx).n());
  qd(std::min(ctx.state().session.coriolis_joint, static_cast<int>(qd.size()) - 1)) = 1;
  return qd;
}

std::string bracket(const VecX& v) {
  std::string s = "[";
  for (Eigen::Index i = 0; i < v.size(); ++i) s += (i ? " " : "") + num(v(i), "%g");
  return s + "]";
}

void Panels::draw(plot2d::Canvas& canvas, const plot2d::Rect& area) const {
  plot2d::Rect inner = area;
  if (!title.empty()) {
    plot2d::TextStyle ts{theme.title_size, theme.text, plot2d::Weight::bold};
    ts.family = theme.font_family;
    auto box = canvas.draw_text(title, {area.center().x, area.y + theme.padding},
                                plot2d::Anchor::top, ts);
    inner = area.inset(box.height + theme.padding, 0, 0, 0);
  }
  const double w = inner.width / columns_, h = inner.height / rows_;
  for (std::size_t i = 0; i < cells_.size(); ++i) {
    const int c = static_cast<int>(i) % columns_, r = static_cast<int>(i) / columns_;
    cells_[i]->draw(canvas, {inner.x + c * w, inner.y + r * h, w, h});
  }
}

void save_plot(const plot2d::Figure& figure, const fs::path& path, plot2d::Size size_pt) {
  plot2d::save_figure(figure, path, size_pt);
}

void Page::draw(plot2d::Canvas& canvas, const plot2d::Rect& area) const {
  // The page scaled uniformly into the area and centred in it.
  const double s = std::min(area.width / size_.width, area.height / size_.height);
  cairo_t* cr = canvas.cairo();
  cairo_save(cr);
  cairo_translate(cr, area.x + (area.width - s * size_.width) / 2,
                  area.y + (area.height - s * size_.height) / 2);
  cairo_scale(cr, s, s);
  cairo_rectangle(cr, 0, 0, size_.width, size_.height);
  cairo_clip(cr);
  paint_(canvas);
  cairo_restore(cr);
}

void save_page(const fs::path& path, plot2d::Size size, const plot2d::Figure& figure) {
  plot2d::CanvasOptions options;
  options.dpi = 72;
  plot2d::Canvas canvas(plot2d::format_from_path(path), size, options);
  figure.draw(canvas, {0, 0, size.width, size.height});
  canvas.save(path);
}

void paint_image(plot2d::Canvas& canvas, const render3d::Image& image, double x, double y) {
  render3d::CairoSurface surface = image.to_cairo();
  cairo_t* cr = canvas.cairo();
  cairo_save(cr);
  cairo_set_source_surface(cr, surface.get(), x, y);
  cairo_paint(cr);
  cairo_restore(cr);
}

void page_label(plot2d::Canvas& canvas, const std::string& markup, plot2d::Point at,
                plot2d::Anchor anchor, double size) {
  plot2d::TextStyle style{size};
  auto ext = canvas.measure_text(markup, style);
  plot2d::Rect box{0, 0, ext.width, ext.height};
  plot2d::Point corner = plot2d::anchor_point(box, anchor);
  plot2d::Rect placed{at.x - corner.x, at.y - corner.y, ext.width, ext.height};
  const double pad = size * 0.35;
  canvas.rectangle({placed.x - pad, placed.y - pad, placed.width + 2 * pad, placed.height + 2 * pad},
                   plot2d::white.with_alpha(0.8), std::nullopt);
  canvas.draw_text(markup, {placed.x, placed.y}, plot2d::Anchor::top_left, style);
}

double render_text_px(double page_width, double points) {
  return points * page_width / render_print_width_pt;
}

int caption_strip_px(double page_width, int lines) {
  const double size = render_text_px(page_width, plot2d::Theme{}.base_size);
  return static_cast<int>(std::ceil(size * (1.35 * lines + 1.0)));
}

void strip_caption(plot2d::Canvas& canvas, const std::string& markup, const plot2d::Rect& strip,
                   double page_width) {
  const double size = render_text_px(page_width, plot2d::Theme{}.base_size);
  canvas.rectangle(strip, plot2d::white, std::nullopt);
  plot2d::TextStyle style{size};
  canvas.draw_text(markup, {strip.x + size, strip.center().y}, plot2d::Anchor::left, style);
}

void log_view_data(plot2d::Canvas& canvas, const render3d::Image& image,
                   const std::vector<Vec3>& points, double x, double y) {
  std::vector<plot2d::Point> drawn;
  for (const Vec3& p : points) {
    const render3d::PixelPoint at = image.project(p);
    if (at.in_front) drawn.push_back({x + at.x, y + at.y});
  }
  canvas.log_data(drawn, {x, y, double(image.width()), double(image.height())});
}

std::string markup_colour(const render3d::Colour& colour) {
  auto byte = [](float c) { return static_cast<int>(std::lround(std::clamp(c, 0.0f, 1.0f) * 255)); };
  char buffer[8];
  std::snprintf(buffer, sizeof buffer, "#%02X%02X%02X", byte(colour.r), byte(colour.g), byte(colour.b));
  return buffer;
}

}  // namespace detail

std::string pose_plain(const std::string& configuration) {
  return configuration.size() > 1 && configuration[0] == 'q' ? "q_" + configuration.substr(1) : configuration;
}

}  // namespace dynlab::figures
