// The lecture's figures: a registry of named figures, each {name, caption, function drawing it},
// and generate(name, out_dir, format). Every number comes from dynlab's lib; this layer only draws.
//
// Example:
//   figures::Context ctx;                                   // one Renderer, shared by all figures
//   figures::generate(ctx, "puma-qn", "figures-out", plot2d::Format::pdf);
//   for (const auto& f : figures::registry()) std::cout << f.name << "  " << f.caption << "\n";
//   auto fig = figures::build(ctx, "jtraj");                // or into a rectangle of any page:
//   plot2d::draw_into(page_cr, {72, 90, 360, 480}, *fig);   // 2D as vectors, 3D as its image
#pragma once

#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "dynlab/examples/worked_examples.hpp"
#include "dynlab/model/model.hpp"
#include "dynlab/plot2d/canvas.hpp"
#include "dynlab/plot2d/figure.hpp"
#include "dynlab/render3d/renderer.hpp"

namespace dynlab::figures {

/// Bad input to the generator (unknown figure or format, unwritable folder): the CLI gives exit 2.
class FigureError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

/// What the figures of the worked examples draw: by default each example's one definition
/// (dynlab/examples); a lesson puts the state it computed here before it writes its figures, so
/// `lesson-statics --angles 0.5,0.5 --figures DIR` draws the arm at those angles.
struct FigureState {
  examples::RotatingBody rotating_body = examples::rotating_body();  ///< figure "rigid-body"
  examples::SolidBox box = examples::box();                          ///< figure "box-inertia"
  examples::StaticsArm statics = examples::statics_arm();            ///< figure "two-link-statics"
  /// The toolbox session's figures (puma-qn, inertia-qn, coriolis-qn, payload-effect,
  /// base-wrench, jtraj, gravity-torques, friction-joint1, ne-vs-lagrange): the session's pose,
  /// payload and trajectory, on `robot` (null: the context's Puma) at `q` (unset: the session's
  /// named configuration of that robot), `q_label` naming q in titles (empty: that name).
  examples::ToolboxSession session = examples::toolbox_session();
  std::shared_ptr<const Model> robot;
  std::optional<VecX> q;
  std::optional<VecX> qd;  ///< the Coriolis figure's q̇ (unset: e of session.coriolis_joint)
  std::string q_label;
  /// The motion of the ne-vs-lagrange figure, on the session's robot (unset: a random jtraj of
  /// 2 s on the Puma, the generator's own audit).
  struct Motion {
    VecX t;
    MatX q, qd, qdd;    ///< samples × n
    std::string label;  ///< what the title calls it, e.g. "the lesson's free swing (2 s)"
  };
  std::optional<Motion> motion;
};

/// Shared state of one generator run: the 3D renderer (made on first use; its first frame is
/// slow), the Puma model, and the size factor of 3D renders (tests use small ones).
class Context {
 public:
  /// `scale_3d` multiplies the pixel size of every 3D render (1: 1024 x 768 for a single view).
  explicit Context(double scale_3d = 1.0);
  ~Context();
  render3d::Renderer& renderer();
  const Model& puma() const;
  double scale_3d() const { return scale_3d_; }
  /// Changes the size factor of the 3D renders built from now on (throws FigureError unless
  /// positive and finite): generate() with ExportOptions sets it per figure.
  void set_scale_3d(double scale);
  /// What the worked examples' figures draw (the examples themselves unless a lesson sets it).
  FigureState& state() { return state_; }
  const FigureState& state() const { return state_; }

 private:
  double scale_3d_ = 1;
  FigureState state_;
  std::unique_ptr<render3d::Renderer> renderer_;
  std::unique_ptr<Model> puma_;
};

/// Whether a figure is drawn in 2D (plot2d, sizes in points, PNG at 144 dpi) or rendered in 3D
/// (render3d; the page is the image's pixel size in points, PNG at 72 dpi: 1 px per pt).
enum class Kind { plot, render };

/// A figure's data computed (and, for a render, its 3D views rendered) once, ready to draw into
/// any rectangle of any canvas or Cairo context: plots as vectors; renders as their image(s), 1
/// pixel per point of natural_size(), with the labels as text on top, scaled to the rectangle.
using Builder = std::function<std::shared_ptr<const plot2d::Figure>(Context&)>;

struct FigureSpec {
  std::string name;     ///< file stem, e.g. "puma-qn"
  std::string caption;  ///< one line, plain text
  Kind kind = Kind::plot;
  plot2d::Size size{};  ///< points (plot), or pixels at scale 1 (render)
  Builder build;        ///< computes the figure (see build() below)
  std::function<void(Context&, const std::filesystem::path&)> draw;  ///< builds and writes the file
};

/// Every figure, in lecture order.
const std::vector<FigureSpec>& registry();
/// The figure of that name; throws FigureError listing the names otherwise.
const FigureSpec& find(const std::string& name);

/// "png", "svg" or "pdf" (case-insensitive) → Format; throws FigureError otherwise.
plot2d::Format parse_format(const std::string& text);
/// "png", "svg", "pdf".
std::string extension(plot2d::Format format);

/// The PNG pixel size that generate() produces for `spec` in this context.
std::pair<int, int> png_pixel_size(const FigureSpec& spec, const Context& ctx);

/// The size a built figure is designed for, in points: `spec.size` for a plot; for a render its
/// pixel size in this context (png_pixel_size), so printed W points wide it has
/// natural_size().width × 72 / W pixels per inch.
plot2d::Size natural_size(const FigureSpec& spec, const Context& ctx);

/// The figure of that name, built (numbers from lib, 3D views rendered by the context's
/// renderer). Draw it into a rectangle with plot2d::draw_into or Figure::draw; a rectangle of
/// natural_size() gives what generate() writes. Throws FigureError for an unknown name.
/// Example: `auto f = figures::build(ctx, "friction-joint1"); plot2d::draw_into(cr, r, *f);`
std::shared_ptr<const plot2d::Figure> build(Context& ctx, const std::string& name);

/// The width (pt) a 3D figure is designed to be printed at: its text is set on the figures' one
/// type scale (plot2d::Theme) at that width, and its SVG/PDF page is that wide.
inline constexpr double render_print_width_pt = 432;

/// Publication exports: the resolution or pixel width of raster output. 2D figures: the PNG's
/// dpi (default 144), or the dpi that gives `width_px`. 3D figures: the render's pixel width is
/// `width_px`, or `dpi` × the print width (render_print_width_pt) in inches; in SVG/PDF the page is
/// the print size and the render is embedded at that resolution. Unset: the context's scale.
struct ExportOptions {
  std::optional<double> dpi;
  std::optional<double> width_px;
};

/// `--dpi` text: a number from 18 to 2400; throws FigureError naming the text otherwise.
double parse_dpi(const std::string& text);
/// `--width` text: "W", "Wpx" or "Wmm" (W > 0) → pixels; millimetres at `dpi` (the --dpi given,
/// or 144). Throws FigureError naming the text for anything else or a width beyond 20000 px.
/// Example: `parse_width("120mm", 300)` → 1417.3 px.
double parse_width(const std::string& text, double dpi);

/// Creates `out_dir` if needed and checks it is writable (FigureError otherwise).
void prepare_output_folder(const std::filesystem::path& out_dir);

/// Draws one figure into out_dir/<name>.<ext> and returns the path. Throws FigureError for an
/// unknown name or an unwritable folder.
std::filesystem::path generate(Context& ctx, const std::string& name,
                               const std::filesystem::path& out_dir, plot2d::Format format);
/// The same with publication options (resolution, pixel width; see ExportOptions).
std::filesystem::path generate(Context& ctx, const std::string& name,
                               const std::filesystem::path& out_dir, plot2d::Format format,
                               const ExportOptions& options);

/// A named configuration in the plain maths of captions and headings: "q_n" (set as qₙ by the
/// workbook's document engine, as the figures write it); a name that is not q plus a suffix
/// stays as it is.
std::string pose_plain(const std::string& configuration);

// The 3D scenes, exposed for tests that check the projection against fkine.
/// The Puma at a named configuration (qz, qr, qn, qs), a magenta marker on the tool point.
render3d::Image render_puma_pose(Context& ctx, const std::string& configuration, int width,
                                 int height);

}  // namespace dynlab::figures
