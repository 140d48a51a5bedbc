// The layout checks of a LayoutLog: boxes inside the canvas, no overlaps, no data covered.
#include "dynlab/plot2d/layout_log.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

namespace dynlab::plot2d {

namespace {

const char* role_name(BoxRole role) {
  switch (role) {
    case BoxRole::label: return "label";
    case BoxRole::cell_value: return "cell value";
    case BoxRole::legend: return "legend";
    case BoxRole::legend_entry: return "legend entry";
  }
  return "box";
}

std::string describe(const LoggedBox& b) {
  return fmt::format("{} '{}' at ({:.1f}, {:.1f}, {:.1f} x {:.1f})", role_name(b.role), b.text,
                     b.box.x, b.box.y, b.box.width, b.box.height);
}

/// The overlap of two rectangles along x and along y (negative: apart).
std::pair<double, double> overlap(const Rect& a, const Rect& b) {
  return {std::min(a.right(), b.right()) - std::max(a.x, b.x),
          std::min(a.bottom(), b.bottom()) - std::max(a.y, b.y)};
}

bool pair_checked(const LoggedBox& a, const LoggedBox& b) {
  // A legend's entries lie inside its frame; cell values lie on their own cells.
  auto is = [&](BoxRole x, BoxRole y) { return a.role == x && b.role == y; };
  if (is(BoxRole::legend, BoxRole::legend_entry) || is(BoxRole::legend_entry, BoxRole::legend))
    return false;
  return true;
}

/// Whether the segment p–q, cut to `clip`, passes through `box` (Liang–Barsky on both).
bool segment_hits(Point p, Point q, const Rect& clip, const Rect& box) {
  double t0 = 0, t1 = 1;
  const double dx = q.x - p.x, dy = q.y - p.y;
  auto cut = [&](const Rect& r) {
    const double pp[4] = {-dx, dx, -dy, dy};
    const double qq[4] = {p.x - r.x, r.right() - p.x, p.y - r.y, r.bottom() - p.y};
    for (int i = 0; i < 4; ++i) {
      if (pp[i] == 0) {
        if (qq[i] < 0) return false;
        continue;
      }
      const double t = qq[i] / pp[i];
      if (pp[i] < 0)
        t0 = std::max(t0, t);
      else
        t1 = std::min(t1, t);
      if (t0 > t1) return false;
    }
    return true;
  };
  return cut(clip) && cut(box);
}

bool finite(Point p) { return std::isfinite(p.x) && std::isfinite(p.y); }

}  // namespace

std::vector<std::string> layout_problems(const LayoutLog& log, const Rect& canvas,
                                         double tolerance) {
  std::vector<std::string> problems;
  const Rect page = canvas.inset(-tolerance);
  for (const LoggedBox& b : log.boxes)
    if (b.box.x < page.x || b.box.y < page.y || b.box.right() > page.right() ||
        b.box.bottom() > page.bottom())
      problems.push_back(describe(b) + " leaves the canvas");
  for (std::size_t i = 0; i < log.boxes.size(); ++i)
    for (std::size_t j = i + 1; j < log.boxes.size(); ++j) {
      const LoggedBox &a = log.boxes[i], &b = log.boxes[j];
      if (!pair_checked(a, b)) continue;
      const auto [ox, oy] = overlap(a.box, b.box);
      if (ox > tolerance && oy > tolerance)
        problems.push_back(describe(a) + " overlaps " + describe(b));
    }
  for (const LoggedBox& b : log.boxes) {
    if (b.role == BoxRole::cell_value || b.role == BoxRole::legend_entry) continue;
    const Rect inner = b.box.inset(tolerance);
    for (const LoggedData& d : log.data) {
      const Rect hit = inner.inset(-d.radius);
      bool covered = false;
      if (d.points.size() == 1 && finite(d.points[0]))
        covered = d.clip.contains(d.points[0]) && hit.contains(d.points[0]);
      for (std::size_t k = 0; !covered && k + 1 < d.points.size(); ++k)
        if (finite(d.points[k]) && finite(d.points[k + 1]))
          covered = segment_hits(d.points[k], d.points[k + 1], d.clip, hit);
      if (covered) {
        problems.push_back(describe(b) + " covers plotted data");
        break;
      }
    }
  }
  return problems;
}

}  // namespace dynlab::plot2d
