#include "dynlab/document/pre_scripts.hpp"

#include <algorithm>
#include <cstring>
#include <string>
#include <vector>

namespace dynlab::document {

namespace {

/// A raised or lowered stretch of the text (bytes [start, end)), from the layout's rise
/// attributes.
struct Script {
  int start = 0, end = 0;
};

/// The outermost rise ranges of the layout's attributes, in text order.
std::vector<Script> script_runs(PangoLayout* layout) {
  std::vector<Script> all;
  PangoAttrList* attrs = pango_layout_get_attributes(layout);
  if (!attrs) return all;
  GSList* list = pango_attr_list_get_attributes(attrs);
  for (GSList* n = list; n; n = n->next) {
    const auto* a = static_cast<PangoAttribute*>(n->data);
    if (a->klass->type == PANGO_ATTR_RISE && reinterpret_cast<const PangoAttrInt*>(a)->value != 0)
      all.push_back({static_cast<int>(a->start_index), static_cast<int>(a->end_index)});
  }
  g_slist_free_full(list, reinterpret_cast<GDestroyNotify>(pango_attribute_destroy));
  std::vector<Script> outer;
  for (const Script& s : all) {
    const bool inside = std::any_of(all.begin(), all.end(), [&](const Script& o) {
      return o.start <= s.start && s.end <= o.end && (o.end - o.start) > (s.end - s.start);
    });
    if (!inside) outer.push_back(s);
  }
  std::sort(outer.begin(), outer.end(), [](const Script& a, const Script& b) { return a.start < b.start; });
  outer.erase(std::unique(outer.begin(), outer.end(),
                          [](const Script& a, const Script& b) { return a.start == b.start && a.end == b.end; }),
              outer.end());
  return outer;
}

/// Whether the character ending at byte `at` lets a symbol begin after it: the start of the
/// text, a space, an opening bracket or an operator.
bool opens_symbol(const char* text, int at) {
  if (at == 0) return true;
  int i = at - 1;
  while (i > 0 && (static_cast<unsigned char>(text[i]) & 0xC0) == 0x80) --i;
  const std::string c(text + i, static_cast<std::size_t>(at - i));
  static const char* const openers[] = {" ", "\n", "\t", "(", "[", "{", "=", "+", "−", "-", "×", "·",
                                        ",", ";", ":", "/", "\xC2\xA0"};
  return std::any_of(std::begin(openers), std::end(openers), [&](const char* o) { return c == o; });
}

/// A glyph of the layout: its glyph string and index, by the byte of its cluster.
struct GlyphAt {
  PangoGlyphString* glyphs;
  int index;
  int byte;
  PangoLayoutLine* line;
};

std::vector<GlyphAt> glyphs_in(PangoLayout* layout, int start, int end) {
  std::vector<GlyphAt> out;
  for (GSList* l = pango_layout_get_lines(layout); l; l = l->next) {
    auto* line = static_cast<PangoLayoutLine*>(l->data);
    for (GSList* r = line->runs; r; r = r->next) {
      auto* run = static_cast<PangoLayoutRun*>(r->data);
      for (int g = 0; g < run->glyphs->num_glyphs; ++g) {
        const int byte = run->item->offset + run->glyphs->log_clusters[g];
        if (byte >= start && byte < end) out.push_back({run->glyphs, g, byte, line});
      }
    }
  }
  return out;
}

int width_of(const std::vector<GlyphAt>& gs) {
  int w = 0;
  for (const GlyphAt& g : gs) w += g.glyphs->glyphs[g.index].geometry.width;
  return w;
}

constexpr const char* serial_key = "dynlab-stacked-serial";

}  // namespace

int stack_pre_scripts(PangoLayout* layout) {
  pango_layout_get_lines(layout);  // laid out now: the serial below is of this layout
  const guint serial = pango_layout_get_serial(layout);
  if (GPOINTER_TO_UINT(g_object_get_data(G_OBJECT(layout), serial_key)) == serial) return 0;
  g_object_set_data(G_OBJECT(layout), serial_key, GUINT_TO_POINTER(serial));
  const char* text = pango_layout_get_text(layout);
  const int length = static_cast<int>(std::strlen(text));
  const std::vector<Script> runs = script_runs(layout);
  int stacked = 0;
  for (std::size_t k = 0; k + 1 < runs.size(); ++k) {
    const Script first = runs[k], second = runs[k + 1];
    if (second.start != first.end || second.end >= length || !opens_symbol(text, first.start)) continue;
    if (text[second.end] == ' ' || text[second.end] == '\n') continue;  // no base after the pair
    const std::vector<GlyphAt> a = glyphs_in(layout, first.start, first.end);
    const std::vector<GlyphAt> b = glyphs_in(layout, second.start, second.end);
    if (a.empty() || b.empty() || a.front().line != b.back().line) continue;  // broken across lines
    // Both right-aligned in the wider one's width W: the first moves right by W − its width;
    // the second moves back under it, and the pen then stands at the pair's start + W.
    const int wa = width_of(a), wb = width_of(b), w = std::max(wa, wb);
    for (const GlyphAt& g : a) g.glyphs->glyphs[g.index].geometry.x_offset += w - wa;
    int prefix = 0;
    for (std::size_t i = 0; i < b.size(); ++i) {
      PangoGlyphGeometry& geo = b[i].glyphs->glyphs[b[i].index].geometry;
      const int own = geo.width;
      geo.x_offset += w - wb + prefix - wa;
      geo.width = i + 1 == b.size() ? w - wa : 0;
      prefix += own;
    }
    ++stacked;
    ++k;  // the second script is used
  }
  return stacked;
}

}  // namespace dynlab::document
