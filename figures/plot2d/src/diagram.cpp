// Planar mechanics sketches: the world→canvas transform, the primitives and the retained Diagram.
#include "dynlab/plot2d/diagram.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "plot_frame.hpp"

namespace dynlab::plot2d {

namespace {

constexpr double pi = 3.14159265358979323846;

double norm(Point p) {
  return std::hypot(p.x, p.y);
}
Point unit(Point p) {
  double n = norm(p);
  return n > 0 ? Point{p.x / n, p.y / n} : Point{0, 0};
}
double dot(Point a, Point b) {
  return a.x * b.x + a.y * b.y;
}

TextStyle sized(const TextStyle& base, double size) {
  TextStyle s = base;
  if (size > 0) s.size = size;
  return s;
}

// The whole canvas: diagram data is not clipped.
const Rect unclipped{-1e6, -1e6, 2e6, 2e6};

// A filled arrow head with its tip at `tip`, pointing along unit `u`.
void head(Canvas& canvas, Point tip, Point u, double length, double width, const Color& color) {
  Point n{-u.y, u.x};
  Point base = tip - length * u;
  canvas.polygon({tip, base + (width / 2) * n, base - (width / 2) * n}, color, {});
}

// An arrow in canvas coordinates; the head shrinks on arrows shorter than it.
void canvas_arrow(Canvas& canvas, Point from, Point to, const Color& color, double width,
                  double head_length, double head_width) {
  Point d = to - from;
  double len = norm(d);
  if (len < 1e-9) return;
  Point u = unit(d);
  double hl = std::min(head_length, len), hw = head_width * hl / head_length;
  // The shaft stops inside the head so its butt end never shows beside the tip.
  Point shaft_end = to - std::max(hl * 0.7, 0.0) * u;
  if (norm(shaft_end - from) > 0.01 && dot(shaft_end - from, u) > 0) {
    canvas.line(from, shaft_end, Stroke{color, width});
  }
  head(canvas, to, u, hl, hw, color);
  canvas.log_data({from, to}, unclipped, width / 2);
}

}  // namespace

WorldTransform::WorldTransform(double scale, Point origin) : scale_(scale), origin_(origin) {}

WorldTransform WorldTransform::fit(const Eigen::AlignedBox2d& world, const Rect& area,
                                   double margin) {
  Rect inner = area.inset(margin);
  Eigen::Vector2d lo = world.isEmpty() ? Eigen::Vector2d::Zero() : world.min();
  Eigen::Vector2d hi = world.isEmpty() ? Eigen::Vector2d::Zero() : world.max();
  Eigen::Vector2d size = hi - lo;
  double s;
  if (size.x() > 0 && size.y() > 0) {
    s = std::min(inner.width / size.x(), inner.height / size.y());
  } else if (size.x() > 0) {
    s = inner.width / size.x();
  } else if (size.y() > 0) {
    s = inner.height / size.y();
  } else {
    s = 100;
  }
  Eigen::Vector2d c = (lo + hi) / 2;
  Point ic = inner.center();
  return WorldTransform(s, {ic.x - s * c.x(), ic.y + s * c.y()});
}

Point WorldTransform::to_canvas(const Eigen::Vector2d& p) const {
  return {origin_.x + scale_ * p.x(), origin_.y - scale_ * p.y()};
}

Eigen::Vector2d WorldTransform::to_world(Point p) const {
  return {(p.x - origin_.x) / scale_, (origin_.y - p.y) / scale_};
}

Point WorldTransform::direction_to_canvas(const Eigen::Vector2d& d) const {
  return unit(Point{d.x(), -d.y()});
}

void draw_link(Canvas& canvas, const WorldTransform& transform, const Eigen::Vector2d& a,
               const Eigen::Vector2d& b, const LinkStyle& style) {
  Point A = transform.to_canvas(a), B = transform.to_canvas(b);
  cairo_t* cr = canvas.cairo();
  cairo_save(cr);
  cairo_set_line_cap(cr, CAIRO_LINE_CAP_ROUND);
  cairo_new_path(cr);
  cairo_move_to(cr, A.x, A.y);
  cairo_line_to(cr, B.x, B.y);
  set_color(cr, style.outline);
  cairo_set_line_width(cr, style.width + 2 * style.outline_width);
  cairo_stroke_preserve(cr);
  set_color(cr, style.fill);
  cairo_set_line_width(cr, style.width);
  cairo_stroke(cr);
  cairo_restore(cr);
  canvas.log_data({A, B}, unclipped, style.width / 2 + style.outline_width);
}

void draw_joint(Canvas& canvas, const WorldTransform& transform, const Eigen::Vector2d& at,
                const JointStyle& style) {
  Point P = transform.to_canvas(at);
  canvas.circle(P, style.radius, style.fill, Stroke{style.outline, style.outline_width});
  if (style.pin) canvas.circle(P, std::max(0.8, style.radius * 0.28), style.outline, {});
}

namespace {
// Pivot geometry relative to the joint centre (canvas, y down, ground angle 0): apex at the
// centre, base `depth` below, `half` wide each side.
struct PivotShape {
  double depth, half;
};
PivotShape pivot_shape(const JointStyle& joint) {
  return {joint.radius * 2.8, joint.radius * 1.7};
}
}  // namespace

void draw_pivot(Canvas& canvas, const WorldTransform& transform, const Eigen::Vector2d& at,
                const JointStyle& joint, const GroundStyle& ground) {
  Point P = transform.to_canvas(at);
  Point u = transform.direction_to_canvas({std::cos(ground.angle), std::sin(ground.angle)});
  Point down =
      -1 * transform.direction_to_canvas({-std::sin(ground.angle), std::cos(ground.angle)});
  PivotShape shape = pivot_shape(joint);
  Point base = P + shape.depth * down;
  canvas.polygon({P, base + shape.half * u, base - shape.half * u}, Color::hex(0xE4E4E4),
                 Stroke{joint.outline, joint.outline_width});
  draw_ground(canvas, transform, transform.to_world(base), ground);
}

void draw_ground(Canvas& canvas, const WorldTransform& transform, const Eigen::Vector2d& at,
                 const GroundStyle& style) {
  Point P = transform.to_canvas(at);
  Point u = transform.direction_to_canvas({std::cos(style.angle), std::sin(style.angle)});
  Point up = transform.direction_to_canvas({-std::sin(style.angle), std::cos(style.angle)});
  double half = style.width / 2;
  Stroke stroke{style.color, style.line_width};
  canvas.line(P - half * u, P + half * u, stroke);
  Point slant = (style.hatch_length / std::sqrt(2.0)) * (Point{-up.x - u.x, -up.y - u.y});
  Stroke thin{style.color, style.line_width * 0.6};
  for (double t = -half + style.hatch_length * 0.7; t <= half + 1e-9; t += style.hatch_spacing) {
    Point s = P + t * u;
    canvas.line(s, s + slant, thin);
  }
}

void draw_angle_arc(Canvas& canvas, const WorldTransform& transform, const Eigen::Vector2d& center,
                    double from, double to, std::string_view label, const ArcStyle& style,
                    const TextStyle& label_style) {
  Point C = transform.to_canvas(center);
  double r = style.radius;
  double sweep = to - from;
  if (std::abs(sweep) < 1e-9) return;
  double sign = sweep > 0 ? 1 : -1;
  double hl = std::min(style.width * 6.0, r * std::abs(sweep) * 0.6);
  bool with_head = style.arrow_head && hl > 1;
  double end = with_head ? to - sign * (hl * 0.7) / r : to;  // the arc stops inside the head
  cairo_t* cr = canvas.cairo();
  cairo_save(cr);
  cairo_new_path(cr);
  // World angles are counter-clockwise with y up; on the canvas (y down) they change sign.
  if (sign > 0) {
    cairo_arc_negative(cr, C.x, C.y, r, -from, -end);
  } else {
    cairo_arc(cr, C.x, C.y, r, -from, -end);
  }
  apply_stroke(cr, Stroke{style.color, style.width});
  cairo_stroke(cr);
  cairo_restore(cr);
  auto on_arc = [&](double angle) {
    return C + r * transform.direction_to_canvas({std::cos(angle), std::sin(angle)});
  };
  if (with_head) {
    Point tip = on_arc(to);
    Point back = on_arc(to - sign * hl / r);
    head(canvas, tip, unit(tip - back), hl, hl * 0.75, style.color);
  }
  if (!label.empty()) {
    double mid = (from + to) / 2;
    Point dir = transform.direction_to_canvas({std::cos(mid), std::sin(mid)});
    TextStyle ts = sized(label_style, style.label_size);
    canvas.draw_text_outward(label, C + r * dir, dir, style.label_gap, ts);
  }
}

void draw_arrow(Canvas& canvas, const WorldTransform& transform, const Eigen::Vector2d& tail,
                const Eigen::Vector2d& head_point, std::string_view label, const ArrowStyle& style,
                const TextStyle& label_style) {
  Point A = transform.to_canvas(tail), B = transform.to_canvas(head_point);
  canvas_arrow(canvas, A, B, style.color, style.width, style.head_length, style.head_width);
  if (label.empty()) return;
  Point u = unit(B - A);
  TextStyle ts = sized(label_style, style.label_size);
  switch (style.label_place) {
    case LabelPlace::head:
      canvas.draw_text_outward(label, B, u, style.label_gap, ts);
      break;
    case LabelPlace::tail:
      canvas.draw_text_outward(label, A, -1 * u, style.label_gap, ts);
      break;
    case LabelPlace::middle: {
      Point n{-u.y, u.x};
      if (n.y > 0 || (n.y == 0 && n.x < 0)) n = -1 * n;  // above, or right of, the shaft
      canvas.draw_text_outward(label, 0.5 * (A + B), n, style.label_gap + style.width / 2, ts);
      break;
    }
  }
}

void draw_frame(Canvas& canvas, const WorldTransform& transform, const Eigen::Vector2d& origin,
                double angle, std::string_view x_label, std::string_view y_label,
                const FrameStyle& style, const TextStyle& label_style) {
  Point O = transform.to_canvas(origin);
  Point ux = transform.direction_to_canvas({std::cos(angle), std::sin(angle)});
  Point uy = transform.direction_to_canvas({-std::sin(angle), std::cos(angle)});
  TextStyle ts = sized(label_style, style.label_size);
  Point tx = O + style.length * ux, ty = O + style.length * uy;
  canvas_arrow(canvas, O, tx, style.x_color, style.width, style.head_length, style.head_width);
  canvas_arrow(canvas, O, ty, style.y_color, style.width, style.head_length, style.head_width);
  canvas.circle(O, style.width * 1.1, Color::hex(0x2B2B2B), {});
  if (!x_label.empty()) canvas.draw_text_outward(x_label, tx, ux, 2, ts);
  if (!y_label.empty()) canvas.draw_text_outward(y_label, ty, uy, 2, ts);
}

void draw_dimension(Canvas& canvas, const WorldTransform& transform, const Eigen::Vector2d& a,
                    const Eigen::Vector2d& b, std::string_view label, const DimensionStyle& style,
                    const TextStyle& label_style) {
  Point A = transform.to_canvas(a), B = transform.to_canvas(b);
  Point u = unit(B - A);
  if (norm(u) == 0) return;
  Eigen::Vector2d d = b - a;
  Point n = transform.direction_to_canvas({-d.y(), d.x()});  // left of a → b in the world
  double side = style.offset >= 0 ? 1 : -1;
  Point out = side * n;  // away from the measured object
  double off = std::abs(style.offset);
  Point A2 = A + off * out, B2 = B + off * out;
  Stroke stroke{style.color, style.width};
  if (style.gap < off) {
    canvas.line(A + style.gap * out, A2 + 3 * out, stroke);
    canvas.line(B + style.gap * out, B2 + 3 * out, stroke);
  }
  canvas.line(A2 + style.head_length * 0.7 * u, B2 - style.head_length * 0.7 * u, stroke);
  head(canvas, A2, -1 * u, style.head_length, style.head_width, style.color);
  head(canvas, B2, u, style.head_length, style.head_width, style.color);
  if (label.empty()) return;
  // Along the line, kept upright, on the side away from the object.
  double angle = -std::atan2(u.y, u.x) * 180 / pi;
  if (angle > 90.001) angle -= 180;
  if (angle < -89.999) angle += 180;
  TextStyle ts = sized(label_style, style.label_size);
  ts.rotation = angle;
  double phi = angle * pi / 180;
  Point text_up{-std::sin(phi), -std::cos(phi)};
  Anchor anchor = dot(out, text_up) >= 0 ? Anchor::bottom : Anchor::top;
  canvas.draw_text(label, 0.5 * (A2 + B2) + 1.5 * out, anchor, ts);
}

void draw_center_of_mass(Canvas& canvas, const WorldTransform& transform, const Eigen::Vector2d& at,
                         double radius) {
  Point P = transform.to_canvas(at);
  cairo_t* cr = canvas.cairo();
  canvas.circle(P, radius, white, {});
  cairo_save(cr);
  set_color(cr, Color::hex(0x1A1A1A));
  for (double start : {0.0, pi}) {
    cairo_new_path(cr);
    cairo_move_to(cr, P.x, P.y);
    cairo_arc(cr, P.x, P.y, radius, start, start + pi / 2);
    cairo_close_path(cr);
    cairo_fill(cr);
  }
  cairo_restore(cr);
  canvas.circle(P, radius, {}, Stroke{Color::hex(0x1A1A1A), std::max(0.6, radius * 0.18)});
}

// --- Diagram ---------------------------------------------------------------------------------

Diagram& Diagram::add(Element element) {
  elements_.push_back(std::move(element));
  return *this;
}

namespace {

using Extent = std::pair<Eigen::Vector2d, Rect>;

// The diagram's label style for a given size (0: the theme's base size).
TextStyle label_of(const Theme& theme, double size) {
  TextStyle s{size > 0 ? size : theme.base_size, theme.text};
  s.family = theme.font_family;
  return s;
}

// Directions do not depend on the scale: any transform gives the same canvas directions.
const WorldTransform unit_transform(1, {0, 0});

Rect square(double half) {
  return {-half, -half, 2 * half, 2 * half};
}

Rect bounding(const std::vector<Point>& points) {
  double x0 = 1e300, y0 = 1e300, x1 = -1e300, y1 = -1e300;
  for (Point p : points) {
    x0 = std::min(x0, p.x);
    y0 = std::min(y0, p.y);
    x1 = std::max(x1, p.x);
    y1 = std::max(y1, p.y);
  }
  return {x0, y0, x1 - x0, y1 - y0};
}

Rect unite(const Rect& a, const Rect& b) {
  return bounding({{a.x, a.y}, {a.right(), a.bottom()}, {b.x, b.y}, {b.right(), b.bottom()}});
}

// Where Canvas::draw_text_outward puts a label relative to its point (the same rule).
Rect outward_box(const Canvas& canvas, std::string_view label, const TextStyle& style, Point at,
                 Point direction, double gap) {
  if (label.empty()) return {at.x, at.y, 0, 0};
  TextExtents e = canvas.measure_text(label, style);
  Point d = unit(direction);
  double reach = gap + std::abs(d.x) * e.width / 2 + std::abs(d.y) * e.height / 2;
  Point c = at + reach * d;
  return {c.x - e.width / 2, c.y - e.height / 2, e.width, e.height};
}

}  // namespace

Diagram& Diagram::link(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const LinkStyle& style) {
  double h = style.width / 2 + style.outline_width;
  return add(
      {2,
       [=](const Canvas&, const Theme&) {
         return std::vector<Extent>{{a, square(h)}, {b, square(h)}};
       },
       [=](Canvas& c, const WorldTransform& t, const Theme&) { draw_link(c, t, a, b, style); }});
}

Diagram& Diagram::joint(const Eigen::Vector2d& at, const JointStyle& style) {
  return add(
      {3,
       [=](const Canvas&, const Theme&) {
         return std::vector<Extent>{{at, square(style.radius + style.outline_width)}};
       },
       [=](Canvas& c, const WorldTransform& t, const Theme&) { draw_joint(c, t, at, style); }});
}

Diagram& Diagram::pivot(const Eigen::Vector2d& at, const JointStyle& joint_style,
                        const GroundStyle& ground) {
  add({0,
       [=](const Canvas&, const Theme&) {
         PivotShape shape = pivot_shape(joint_style);
         double half = std::max(shape.half, ground.width / 2);
         double r = joint_style.radius + joint_style.outline_width;
         Rect box{-half, -r, 2 * half, r + shape.depth + ground.hatch_length + ground.line_width};
         return std::vector<Extent>{{at, box}};
       },
       [=](Canvas& c, const WorldTransform& t, const Theme&) {
         draw_pivot(c, t, at, joint_style, ground);
       }});
  return joint(at, joint_style);
}

Diagram& Diagram::ground(const Eigen::Vector2d& at, const GroundStyle& style) {
  return add(
      {0,
       [=](const Canvas&, const Theme&) {
         Point u =
             unit_transform.direction_to_canvas({std::cos(style.angle), std::sin(style.angle)});
         Point up =
             unit_transform.direction_to_canvas({-std::sin(style.angle), std::cos(style.angle)});
         Point half = (style.width / 2) * u, deep = -style.hatch_length * up;
         Rect box = bounding({half, -1 * half, half + deep, deep - half});
         return std::vector<Extent>{{at, box.inset(-style.line_width)}};
       },
       [=](Canvas& c, const WorldTransform& t, const Theme&) { draw_ground(c, t, at, style); }});
}

Diagram& Diagram::line(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Stroke& stroke) {
  return add({1,
              [=](const Canvas&, const Theme&) {
                return std::vector<Extent>{{a, square(stroke.width)}, {b, square(stroke.width)}};
              },
              [=](Canvas& c, const WorldTransform& t, const Theme&) {
                c.line(t.to_canvas(a), t.to_canvas(b), stroke);
                c.log_data({t.to_canvas(a), t.to_canvas(b)}, unclipped, stroke.width / 2);
              }});
}

Diagram& Diagram::angle_arc(const Eigen::Vector2d& center, double from, double to,
                            std::string label, const ArcStyle& style) {
  return add({5,
              [=](const Canvas& c, const Theme& th) {
                std::vector<Point> pts{{0, 0}};
                for (int k = 0; k <= 16; ++k) {
                  double a = from + (to - from) * k / 16.0;
                  pts.push_back(style.radius *
                                unit_transform.direction_to_canvas({std::cos(a), std::sin(a)}));
                }
                Rect box = bounding(pts).inset(-style.width * 3);
                double mid = (from + to) / 2;
                Point dir = unit_transform.direction_to_canvas({std::cos(mid), std::sin(mid)});
                TextStyle ts = label_of(th, style.label_size);
                box =
                    unite(box, outward_box(c, label, ts, style.radius * dir, dir, style.label_gap));
                return std::vector<Extent>{{center, box}};
              },
              [=](Canvas& c, const WorldTransform& t, const Theme& th) {
                draw_angle_arc(c, t, center, from, to, label, style, label_of(th, 0));
              }});
}

Diagram& Diagram::arrow(const Eigen::Vector2d& tail, const Eigen::Vector2d& head_point,
                        std::string label, const ArrowStyle& style) {
  return add(
      {8,
       [=](const Canvas& c, const Theme& th) {
         double h = std::max(style.head_width / 2, style.width);
         std::vector<Extent> out{{tail, square(h)}, {head_point, square(h)}};
         if (label.empty()) return out;
         Point u = unit_transform.direction_to_canvas(head_point - tail);
         TextStyle ts = label_of(th, style.label_size);
         switch (style.label_place) {
           case LabelPlace::head:
             out.push_back({head_point, outward_box(c, label, ts, {0, 0}, u, style.label_gap)});
             break;
           case LabelPlace::tail:
             out.push_back({tail, outward_box(c, label, ts, {0, 0}, -1 * u, style.label_gap)});
             break;
           case LabelPlace::middle: {
             Point n{-u.y, u.x};
             if (n.y > 0 || (n.y == 0 && n.x < 0)) n = -1 * n;
             out.push_back(
                 {(tail + head_point) / 2,
                  outward_box(c, label, ts, {0, 0}, n, style.label_gap + style.width / 2)});
             break;
           }
         }
         return out;
       },
       [=](Canvas& c, const WorldTransform& t, const Theme& th) {
         draw_arrow(c, t, tail, head_point, label, style, label_of(th, 0));
       }});
}

Diagram& Diagram::frame(const Eigen::Vector2d& origin, double angle, std::string x_label,
                        std::string y_label, const FrameStyle& style) {
  return add(
      {7,
       [=](const Canvas& c, const Theme& th) {
         TextStyle ts = label_of(th, style.label_size);
         Point ux = unit_transform.direction_to_canvas({std::cos(angle), std::sin(angle)});
         Point uy = unit_transform.direction_to_canvas({-std::sin(angle), std::cos(angle)});
         Rect box =
             bounding({{0, 0}, style.length * ux, style.length * uy}).inset(-style.head_width / 2);
         box = unite(box, outward_box(c, x_label, ts, style.length * ux, ux, 2));
         box = unite(box, outward_box(c, y_label, ts, style.length * uy, uy, 2));
         return std::vector<Extent>{{origin, box}};
       },
       [=](Canvas& c, const WorldTransform& t, const Theme& th) {
         draw_frame(c, t, origin, angle, x_label, y_label, style, label_of(th, 0));
       }});
}

Diagram& Diagram::dimension(const Eigen::Vector2d& a, const Eigen::Vector2d& b, std::string label,
                            const DimensionStyle& style) {
  return add({6,
              [=](const Canvas& c, const Theme& th) {
                Eigen::Vector2d d = b - a;
                Point n = unit_transform.direction_to_canvas({-d.y(), d.x()});
                Point out = (style.offset >= 0 ? 1.0 : -1.0) * n;
                TextStyle ts = label_of(th, style.label_size > 0 ? style.label_size : th.tick_size);
                double h = label.empty() ? 0 : c.measure_text(label, ts).height;
                double w = label.empty() ? 0 : c.measure_text(label, ts).width;
                double reach = std::abs(style.offset) + 3;
                Rect end = bounding({{0, 0}, reach * out}).inset(-style.head_width);
                // The label (rotated along the line) sits beyond the line, centred on it.
                Point far = (std::abs(style.offset) + 1.5 + h) * out;
                Rect mid = bounding({far, {0, 0}}).inset(-std::min(w, h) / 2 - 1);
                Rect along = unite(mid, square(w / 2));
                return std::vector<Extent>{{a, end}, {b, end}, {(a + b) / 2, unite(along, end)}};
              },
              [=](Canvas& c, const WorldTransform& t, const Theme& th) {
                draw_dimension(c, t, a, b, label, style, label_of(th, th.tick_size));
              }});
}

Diagram& Diagram::center_of_mass(const Eigen::Vector2d& at, double radius) {
  return add({4,
              [=](const Canvas&, const Theme&) {
                return std::vector<Extent>{{at, square(radius + 1)}};
              },
              [=](Canvas& c, const WorldTransform& t, const Theme&) {
                draw_center_of_mass(c, t, at, radius);
              }});
}

Diagram& Diagram::text(const Eigen::Vector2d& at, std::string markup, Anchor anchor, double size) {
  return add({9,
              [=](const Canvas& c, const Theme& th) {
                TextExtents e = c.measure_text(markup, label_of(th, size));
                Point p = anchor_point(Rect{0, 0, e.width, e.height}, anchor, e.baseline);
                return std::vector<Extent>{{at, Rect{-p.x, -p.y, e.width, e.height}}};
              },
              [=](Canvas& c, const WorldTransform& t, const Theme& th) {
                c.draw_text(markup, t.to_canvas(at), anchor, label_of(th, size));
              }});
}

Diagram& Diagram::world_bounds(const Eigen::AlignedBox2d& box) {
  bounds_ = box;
  return *this;
}

Rect Diagram::sketch_area(const Canvas& canvas, const Rect& area) const {
  double top = theme.padding;
  if (!title.empty()) {
    top += canvas.measure_text(title, detail::title_text(theme)).height + 0.5 * theme.base_size;
  }
  return area.inset(top, theme.padding, theme.padding, theme.padding).inset(margin);
}

namespace {
// Canvas coordinate c_i = o + s·v_i, covering [c_i + lo_i, c_i + hi_i]. The largest s whose
// total extent max(s·v + hi) − min(s·v + lo) fits `width`, by bisection (the extent is convex and,
// once the values spread, increasing in s).
double fit_scale(const std::vector<double>& v, const std::vector<double>& lo,
                 const std::vector<double>& hi, double width) {
  auto extent = [&](double s) {
    double a = std::numeric_limits<double>::infinity(), b = -a;
    for (std::size_t i = 0; i < v.size(); ++i) {
      a = std::min(a, s * v[i] + lo[i]);
      b = std::max(b, s * v[i] + hi[i]);
    }
    return b - a;
  };
  double spread = *std::max_element(v.begin(), v.end()) - *std::min_element(v.begin(), v.end());
  if (spread <= 0) return std::numeric_limits<double>::infinity();
  double a = 0, b = width / spread;
  if (extent(b) <= width) return b;
  for (int k = 0; k < 60; ++k) {
    double m = (a + b) / 2;
    (extent(m) <= width ? a : b) = m;
  }
  return std::max(a, 1e-9);
}

// The offset that centres the covered interval in [c - half, c + half].
double centre_offset(const std::vector<double>& v, const std::vector<double>& lo,
                     const std::vector<double>& hi, double s, double c) {
  double a = std::numeric_limits<double>::infinity(), b = -a;
  for (std::size_t i = 0; i < v.size(); ++i) {
    a = std::min(a, s * v[i] + lo[i]);
    b = std::max(b, s * v[i] + hi[i]);
  }
  return c - (a + b) / 2;
}
}  // namespace

WorldTransform Diagram::transform_for(const Canvas& canvas, const Rect& area) const {
  Rect inner = sketch_area(canvas, area);
  if (bounds_) return WorldTransform::fit(*bounds_, inner, 0);
  std::vector<double> xs, x_lo, x_hi, ys, y_lo, y_hi;
  for (const Element& e : elements_) {
    for (const auto& [at, box] : e.extents(canvas, theme)) {
      xs.push_back(at.x());
      x_lo.push_back(box.x);
      x_hi.push_back(box.right());
      ys.push_back(-at.y());  // canvas y grows downwards
      y_lo.push_back(box.y);
      y_hi.push_back(box.bottom());
    }
  }
  if (xs.empty()) return WorldTransform::fit(Eigen::AlignedBox2d(), inner, 0);
  double s =
      std::min(fit_scale(xs, x_lo, x_hi, inner.width), fit_scale(ys, y_lo, y_hi, inner.height));
  if (!std::isfinite(s)) s = 100;  // everything at one point
  Point c = inner.center();
  return WorldTransform(
      s, {centre_offset(xs, x_lo, x_hi, s, c.x), centre_offset(ys, y_lo, y_hi, s, c.y)});
}

void Diagram::draw(Canvas& canvas, const Rect& area) const {
  WorldTransform t = transform_for(canvas, area);
  std::vector<const Element*> order;
  for (const Element& e : elements_) order.push_back(&e);
  std::stable_sort(order.begin(), order.end(),
                   [](const Element* a, const Element* b) { return a->layer < b->layer; });
  for (const Element* e : order) e->paint(canvas, t, theme);
  if (!title.empty()) {
    canvas.draw_text(title, {area.center().x, area.y + theme.padding}, Anchor::top,
                     detail::title_text(theme));
  }
}

}  // namespace dynlab::plot2d
