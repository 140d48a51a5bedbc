#include "dynlab/html/page.hpp"

#include <string>

#include "dynlab/util/base64.hpp"

namespace dynlab::html {

namespace {

std::string class_attribute(std::string_view css_class) {
  return css_class.empty() ? std::string() : " class=\"" + escape_markup(css_class) + "\"";
}

std::string element(std::string_view tag, std::string_view markup, std::string_view css_class) {
  return "<" + std::string(tag) + class_attribute(css_class) + ">" + std::string(markup) + "</" +
         std::string(tag) + ">\n";
}

std::string heading_tag(int level) {
  return "h" + std::to_string(level < 1 ? 1 : level > 6 ? 6 : level);
}

}  // namespace

const std::string& stylesheet() {
  static const std::string css =
      "*{box-sizing:border-box}\n"
      "body{font-family:\"DejaVu Sans\",Helvetica,Arial,sans-serif;max-width:960px;margin:2em auto;"
      "padding:0 1em;color:#1a1a1a;line-height:1.45;overflow-wrap:break-word}\n"
      "h1{font-size:1.5em;margin-bottom:.2em}h2{font-size:1.2em;margin-top:1.6em;color:#00507f;"
      "border-bottom:1px solid #dde;padding-bottom:.2em}h3{font-size:1.05em}\n"
      "img{max-width:100%;height:auto}\n"
      ".table{overflow-x:auto;margin:.6em 0}table{border-collapse:collapse}\n"
      "th,td{padding:.3em .7em;border-bottom:1px solid #e4e4e4;text-align:left;vertical-align:top}"
      "th{background:#f2f5f8}td.n{text-align:right;font-variant-numeric:tabular-nums}\n"
      "pre{background:#f6f6f6;padding:.6em;white-space:pre-wrap;overflow-x:auto}\n"
      ".figures{display:flex;flex-wrap:wrap;gap:1em}.figures img{min-width:0}\n"
      "blockquote{margin:.5em 0;padding:.4em .8em;background:#f6f8fa;border-left:3px solid #0072b2}\n"
      ".case{border:1px solid #ddd;border-radius:6px;padding:.6em 1em;margin:.8em 0}"
      ".passed{border-left:6px solid #009E73}.failed{border-left:6px solid #D55E00}.manual{border-left:6px solid #56B4E9}\n"
      ".score{font-size:1.3em;font-weight:bold}.meta{color:#666;font-size:.9em}.warn{color:#b25400}\n"
      // The key of a labelled picture (report.html's robot): Okabe–Ito blue and reddish purple.
      ".key{list-style:none;padding-left:0;margin:.3em 0}.swatch{display:inline-block;width:1.4em;"
      "height:.55em;margin-right:.45em;border-radius:2px;vertical-align:.1em}"
      ".swatch.expected{background:#0072B2}.swatch.yours{background:#CC79A7}\n"
      // At phone widths a table fits the screen instead of scrolling sideways: smaller type, tight
      // cells, headers in the body weight (bold DejaVu is wide), whole words kept, except in a
      // list cell (td.list: names joined by commas), which may break anywhere.
      "@media (max-width:480px){body{margin:1em auto;padding:0 .6em}table{font-size:.8em}"
      "th,td{padding:.2em .25em}th{font-weight:normal}td.list{overflow-wrap:anywhere}"
      ".case{padding:.5em .6em}}\n";
  return css;
}

std::string image(const std::vector<unsigned char>& png, std::string_view alt, int width, int height) {
  std::string size;
  if (width > 0) size += " width=\"" + std::to_string(width) + "\"";
  if (height > 0) size += " height=\"" + std::to_string(height) + "\"";
  return "<img alt=\"" + escape_markup(alt) + "\"" + size + " src=\"data:image/png;base64," +
         base64(png) + "\">";
}

Cell Cell::text(std::string_view text, std::string_view css_class) {
  return {escape_markup(text), std::string(css_class)};
}

Cell Cell::raw(std::string markup, std::string_view css_class) {
  return {std::move(markup), std::string(css_class)};
}

Table::Table(const std::vector<std::string>& header) {
  rows_ = "<tr>";
  for (const std::string& h : header) rows_ += "<th>" + escape_markup(h) + "</th>";
  rows_ += "</tr>\n";
}

Table& Table::row(const std::vector<Cell>& cells) {
  rows_ += "<tr>";
  for (const Cell& c : cells) {
    rows_ += "<td" + class_attribute(c.css_class);
    if (c.colspan > 1) rows_ += " colspan=\"" + std::to_string(c.colspan) + "\"";
    rows_ += ">" + c.markup + "</td>";
  }
  rows_ += "</tr>\n";
  return *this;
}

std::string Table::str() const { return "<div class=\"table\"><table>\n" + rows_ + "</table></div>\n"; }

Page::Page(std::string_view title, std::string_view lang) {
  head_ = "<!DOCTYPE html>\n<html lang=\"" + escape_markup(lang) +
          "\"><head><meta charset=\"utf-8\">\n"
          "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n<title>" +
          escape_markup(title) + "</title>\n<style>\n" + stylesheet() + "</style></head><body>\n";
}

Page& Page::heading(int level, std::string_view text, std::string_view css_class) {
  return heading_markup(level, escape_markup(text), css_class);
}

Page& Page::heading_markup(int level, std::string_view markup, std::string_view css_class) {
  body_ += element(heading_tag(level), markup, css_class);
  return *this;
}

Page& Page::paragraph(std::string_view text, std::string_view css_class) {
  return paragraph_markup(escape_markup(text), css_class);
}

Page& Page::paragraph_markup(std::string_view markup, std::string_view css_class) {
  body_ += element("p", markup, css_class);
  return *this;
}

Page& Page::list(const std::vector<std::string>& items, bool numbered) {
  std::vector<std::string> escaped;
  for (const std::string& i : items) escaped.push_back(escape_markup(i));
  return list_markup(escaped, numbered);
}

Page& Page::list_markup(const std::vector<std::string>& items, bool numbered) {
  std::string li;
  for (const std::string& i : items) li += "<li>" + i + "</li>";
  body_ += element(numbered ? "ol" : "ul", li, {});
  return *this;
}

Page& Page::preformatted(std::string_view text) {
  body_ += element("pre", escape_markup(text), {});
  return *this;
}

Page& Page::table(const Table& table) {
  body_ += table.str();
  return *this;
}

Page& Page::image(const std::vector<unsigned char>& png, std::string_view alt, int width, int height) {
  body_ += html::image(png, alt, width, height) + "\n";
  return *this;
}

Page& Page::markup(std::string_view markup) {
  body_ += markup;
  return *this;
}

std::string Page::str() const { return head_ + body_ + "</body></html>\n"; }

}  // namespace dynlab::html
