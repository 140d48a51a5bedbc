// A bracketed matrix of maths cells; a column of numbers is aligned on its decimal point (the
// integer parts right-aligned, the fractions left-aligned), with the minus sign U+2212.
#include <optional>
#include <utility>

#include "dynlab/document/document.hpp"
#include "dynlab/document/math.hpp"

namespace dynlab::document {

namespace {

/// "−0.25" as ("−0", ".25"); "3" as ("3", ""); nothing for a cell that is not a number.
std::optional<std::pair<std::string, std::string>> split_decimal(const std::string& cell) {
  std::size_t i = 0;
  if (cell.compare(0, 1, "-") == 0) i = 1;
  else if (cell.compare(0, 3, "−") == 0) i = 3;
  const std::size_t digits = i;
  while (i < cell.size() && cell[i] >= '0' && cell[i] <= '9') ++i;
  if (i == digits) return std::nullopt;
  const std::size_t point = i;
  if (i < cell.size() && cell[i] == '.') {
    ++i;
    while (i < cell.size() && cell[i] >= '0' && cell[i] <= '9') ++i;
  }
  if (i != cell.size()) return std::nullopt;
  return std::make_pair(cell.substr(0, point), cell.substr(point));
}

}  // namespace

void Document::draw_matrix(const std::vector<std::vector<std::string>>& rows, double x, double ymid,
                           double* w_out, double* h_out, bool draw) {
  const std::size_t nr = rows.size();
  std::size_t nc = 0;
  for (const auto& r : rows) nc = std::max(nc, r.size());
  struct Cell {
    MathBox whole, left, right;
    bool number = false;
  };
  std::vector<std::vector<Cell>> cells(nr, std::vector<Cell>(nc));
  std::vector<double> wl(nc, 0.0), wr(nc, 0.0), ww(nc, 0.0);
  double asc = 0, desc = 0;
  for (std::size_t i = 0; i < nr; ++i)
    for (std::size_t j = 0; j < nc; ++j) {
      const std::string text = j < rows[i].size() ? rows[i][j] : "";
      Cell& c = cells[i][j];
      if (const auto parts = split_decimal(text)) {
        c.number = true;
        c.left = typeset_math(*this, parts->first);
        c.right = typeset_math(*this, parts->second);
        wl[j] = std::max(wl[j], c.left.w);
        wr[j] = std::max(wr[j], c.right.w);
        asc = std::max({asc, c.left.asc, c.right.asc});
        desc = std::max({desc, c.left.desc, c.right.desc});
      } else {
        c.whole = typeset_math(*this, text);
        ww[j] = std::max(ww[j], c.whole.w);
        asc = std::max(asc, c.whole.asc);
        desc = std::max(desc, c.whole.desc);
      }
    }
  std::vector<double> cw(nc);
  for (std::size_t j = 0; j < nc; ++j) cw[j] = std::max(ww[j], wl[j] + wr[j]);
  const double rh = asc + desc + 1;
  const double gap = 14, pad = 6;
  double w = 2 * pad;
  for (double c : cw) w += c;
  w += gap * static_cast<double>(nc > 0 ? nc - 1 : 0);
  const double h = rh * static_cast<double>(nr) + 4;
  *w_out = w;
  *h_out = h;
  if (!draw) return;
  const double top = ymid - h / 2;
  double cx = x + pad;
  for (std::size_t j = 0; j < nc; ++j) {
    // the decimal point of the column's numbers, the column's content centred
    const double point = cx + (cw[j] - wl[j] - wr[j]) / 2 + wl[j];
    for (std::size_t i = 0; i < nr; ++i) {
      const Cell& c = cells[i][j];
      const double base = top + 2 + rh * static_cast<double>(i) + asc;
      if (c.number) {
        c.left.draw(point - c.left.w, base);
        c.right.draw(point, base);
      } else {
        c.whole.draw(cx + (cw[j] - c.whole.w) / 2, base);
      }
    }
    cx += cw[j] + gap;
  }
  cairo_save(cr_);
  cairo_set_line_width(cr_, 0.9);
  const double serif = 4;
  cairo_move_to(cr_, x + serif, top);
  cairo_line_to(cr_, x, top);
  cairo_line_to(cr_, x, top + h);
  cairo_line_to(cr_, x + serif, top + h);
  cairo_move_to(cr_, x + w - serif, top);
  cairo_line_to(cr_, x + w, top);
  cairo_line_to(cr_, x + w, top + h);
  cairo_line_to(cr_, x + w - serif, top + h);
  cairo_stroke(cr_);
  cairo_restore(cr_);
}

}  // namespace dynlab::document
