#include "dynlab/document/math.hpp"

#include <algorithm>
#include <memory>
#include <set>
#include <vector>

#include "dynlab/document/document.hpp"
#include "dynlab/util/escape.hpp"

namespace dynlab::document {

double script_size(double size) {
  return std::max(MathFonts::min_size, size * MathFonts::script_scale);
}

namespace {

/// Parsed markup: a cluster of text (a base character and its combining marks), or a script
/// group.
struct Node {
  enum Kind { chars, sup, sub } kind = chars;
  std::string text;
  std::vector<Node> kids;
};

/// The code point of the UTF-8 sequence at s[i]; advances i past it.
char32_t next_code_point(const std::string& s, std::size_t& i) {
  const auto c = static_cast<unsigned char>(s[i]);
  const int n = c < 0x80 ? 1 : c < 0xE0 ? 2 : c < 0xF0 ? 3 : 4;
  char32_t cp = n == 1 ? c : n == 2 ? (c & 0x1F) : n == 3 ? (c & 0x0F) : (c & 0x07);
  for (int k = 1; k < n && i + static_cast<std::size_t>(k) < s.size(); ++k)
    cp = (cp << 6) | (static_cast<unsigned char>(s[i + static_cast<std::size_t>(k)]) & 0x3F);
  i += static_cast<std::size_t>(n);
  return cp;
}

bool combining(char32_t c) { return (c >= 0x300 && c <= 0x36F) || (c >= 0x20D0 && c <= 0x20FF); }

std::string decode_entity(const std::string& e) {
  if (e == "amp") return "&";
  if (e == "lt") return "<";
  if (e == "gt") return ">";
  if (e == "quot") return "\"";
  if (e == "apos") return "'";
  return "&" + e + ";";
}

/// Parses until the closing tag `close` (or the end); other tags (<b>, <i>, <tt>) are dropped.
std::vector<Node> parse(const std::string& s, std::size_t& i, const std::string& close) {
  std::vector<Node> out;
  auto add_text = [&out](const std::string& t, bool mark) {
    if (mark && !out.empty() && out.back().kind == Node::chars)
      out.back().text += t;
    else
      out.push_back({Node::chars, t, {}});
  };
  while (i < s.size()) {
    if (s[i] == '<') {
      const auto end = s.find('>', i);
      if (end == std::string::npos) break;
      const std::string tag = s.substr(i + 1, end - i - 1);
      i = end + 1;
      if (tag == "/" + close) return out;
      if (tag == "sup" || tag == "sub") {
        Node g{tag == "sup" ? Node::sup : Node::sub, "", {}};
        g.kids = parse(s, i, tag);
        out.push_back(std::move(g));
      }
      continue;
    }
    if (s[i] == '&') {
      const auto end = s.find(';', i);
      if (end != std::string::npos && end - i < 8) {
        add_text(decode_entity(s.substr(i + 1, end - i - 1)), false);
        i = end + 1;
        continue;
      }
    }
    const std::size_t start = i;
    const char32_t cp = next_code_point(s, i);
    if (cp == '-')
      add_text("−", false);  // the minus sign, not a hyphen
    else if (cp == 0x1E90 || cp == 0x1E91)  // Ẑ ẑ: the maths font has no precomposed glyph
      add_text(std::string(cp == 0x1E90 ? "Z" : "z") + "\xCC\x82", false);
    else
      add_text(s.substr(start, i - start), combining(cp));
  }
  return out;
}

char32_t base_of(const std::string& cluster) {
  std::size_t i = 0;
  return cluster.empty() ? 0 : next_code_point(cluster, i);
}

bool is_space(char32_t c) { return c == ' ' || c == 0xA0 || (c >= 0x2002 && c <= 0x200A); }
bool is_latin(char32_t c) { return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z'); }
bool is_letter(char32_t c) {
  return is_latin(c) || (c >= 0x391 && c <= 0x3A9) || (c >= 0x3B1 && c <= 0x3C9) || c == 0x3D1 ||
         c == 0x3D5 || c == 0x3F5;
}
bool is_open(char32_t c) { return c == '(' || c == '[' || c == '{'; }
bool is_operator(char32_t c) {
  static const std::u32string ops = U"=+−×·,;:→≤≥≠≈<>|/∈";
  return ops.find(c) != std::u32string::npos;
}
/// Ends a fraction's numerator or denominator.
bool ends_operand(char32_t c) {
  return is_space(c) || is_open(c) || c == ')' || c == ']' || c == '}' || is_operator(c);
}

/// Words set upright: names of functions and of points, words of text ("for", "none at rest",
/// "loaded"): every run of three letters or more; a symbol is one or two letters (m, Tc, Jm).
bool upright_word(const std::string& w, std::size_t letters) {
  static const std::set<std::string> names = {"tr", "at", "if", "in", "is", "of", "on", "or", "to"};
  return letters >= 3 || names.count(w) > 0;
}

struct Cluster {
  std::string text;
  bool italic = false;
};

/// True when the text is a suffix of units alone (" kg m²", " N·m", " rad/s²": a space, then
/// units, as after a number or a matrix): set upright, as units are. "N" alone is a symbol.
bool units_only(const std::string& s) {
  if (s.empty() || s[0] != ' ') return false;
  static const std::set<std::string> units = {"kg", "m", "s", "N", "rad", "J", "W"};
  static const std::u32string separators = U" ·/²³¹⁻°";
  std::string word;
  bool any = false;
  for (std::size_t i = 0; i <= s.size();) {
    const std::size_t start = i;
    const char32_t c = i < s.size() ? next_code_point(s, i) : (++i, U' ');
    if (is_latin(c)) {
      word += s.substr(start, i - start);
      continue;
    }
    if (!word.empty()) {
      if (!units.count(word)) return false;
      any = true;
      word.clear();
    }
    if (separators.find(c) == std::u32string::npos) return false;
    any = any || c == U'°';
  }
  return any;
}

struct Typesetter {
  Document& d;
  bool upright = false;  ///< every letter upright (units)

  MathBox text(const std::string& s, bool italic, double size) {
    const std::string font =
        (italic ? MathFonts::italic : MathFonts::upright) + " " + std::to_string(size);
    auto l = std::make_shared<LayoutPtr>(d.layout(escape_markup(s), font, 0));
    MathBox b;
    b.w = Document::width_of(l->get());
    b.asc = static_cast<double>(pango_layout_get_baseline(l->get())) / PANGO_SCALE;
    b.desc = Document::height_of(l->get()) - b.asc;
    const double asc = b.asc;
    Document* doc = &d;
    b.draw = [doc, l, asc](double x, double base) { doc->show(l->get(), x, base - asc); };
    return b;
  }

  static MathBox hbox(std::vector<MathBox> parts) {
    MathBox b;
    std::vector<double> xs;
    for (const MathBox& p : parts) {
      xs.push_back(b.w);
      b.w += p.w;
      b.asc = std::max(b.asc, p.asc);
      b.desc = std::max(b.desc, p.desc);
    }
    auto shared = std::make_shared<std::vector<MathBox>>(std::move(parts));
    b.draw = [shared, xs](double x, double base) {
      for (std::size_t k = 0; k < shared->size(); ++k) (*shared)[k].draw(x + xs[k], base);
    };
    return b;
  }

  /// Base with scripts after it (post) or before it (pre); either script may be missing.
  static MathBox scripted(MathBox base, const MathBox* sup, const MathBox* sub, bool pre,
                          bool italic, double size) {
    const double up = (sub ? 0.40 : 0.36) * size, down = (sup ? 0.26 : 0.2) * size;
    const double sw = std::max(sup ? sup->w : 0.0, sub ? sub->w : 0.0);
    const double kern = 0.04 * size, lean = pre ? 0 : (italic ? 0.06 * size : 0);
    MathBox b;
    b.w = base.w + sw + kern + lean;
    b.asc = std::max(base.asc, sup ? up + sup->asc : 0.0);
    b.desc = std::max(base.desc, sub ? down + sub->desc : 0.0);
    auto sp = sup ? std::make_shared<MathBox>(*sup) : nullptr;
    auto sb = sub ? std::make_shared<MathBox>(*sub) : nullptr;
    auto bs = std::make_shared<MathBox>(std::move(base));
    b.draw = [=](double x, double y) {
      if (pre) {  // right-aligned against the base
        if (sp) sp->draw(x + sw - sp->w, y - up);
        if (sb) sb->draw(x + sw - sb->w, y + down);
        bs->draw(x + sw + kern, y);
      } else {
        bs->draw(x, y);
        if (sp) sp->draw(x + bs->w + kern + lean, y - up);
        if (sb) sb->draw(x + bs->w + kern, y + down);
      }
    };
    return b;
  }

  /// `limit` centred under `base` (lim over Δt → 0).
  static MathBox under(MathBox base, MathBox limit, double size) {
    const double gap = 0.1 * size;
    MathBox b;
    b.w = std::max(base.w, limit.w);
    b.asc = base.asc;
    const double drop = base.desc * 0.5 + gap + limit.asc;  // the limit's baseline below the base's
    b.desc = std::max(base.desc, drop + limit.desc);
    auto bs = std::make_shared<MathBox>(std::move(base));
    auto lm = std::make_shared<MathBox>(std::move(limit));
    const double w = b.w;
    b.draw = [=](double x, double y) {
      bs->draw(x + (w - bs->w) / 2, y);
      lm->draw(x + (w - lm->w) / 2, y + drop);
    };
    return b;
  }

  /// Whether the script groups are one subscript after the word "lim" that ends `chars`.
  static bool limit_word(const std::vector<const Node*>& chars, const std::vector<const Node*>& groups) {
    if (groups.size() != 1 || groups.front()->kind != Node::sub || chars.size() < 3) return false;
    const std::size_t n = chars.size();
    if (chars[n - 3]->text != "l" || chars[n - 2]->text != "i" || chars[n - 1]->text != "m") return false;
    return n == 3 || !is_latin(base_of(chars[n - 4]->text));
  }

  MathBox fraction(MathBox num, MathBox den, double size) {
    const double axis = 0.25 * size, t = 0.045 * size, gap = 0.05 * size, side = 0.1 * size;
    const double inner = std::max(num.w, den.w);
    MathBox b;
    b.w = inner + 2 * side;
    b.asc = axis + t / 2 + gap + num.desc + num.asc;
    b.desc = std::max(0.0, den.asc + den.desc + gap + t / 2 - axis);
    auto n = std::make_shared<MathBox>(std::move(num));
    auto m = std::make_shared<MathBox>(std::move(den));
    cairo_t* cr = d.cr();
    b.draw = [=](double x, double y) {
      const double bar = y - axis;
      n->draw(x + side + (inner - n->w) / 2, bar - t / 2 - gap - n->desc);
      m->draw(x + side + (inner - m->w) / 2, bar + t / 2 + gap + m->asc);
      cairo_save(cr);
      cairo_rectangle(cr, x + side / 2, bar - t / 2, inner + side, t);
      cairo_fill(cr);
      cairo_restore(cr);
    };
    return b;
  }

  /// The clusters of a sequence of character nodes, italic or upright.
  std::vector<Cluster> styled(const std::vector<const Node*>& nodes) const {
    std::vector<Cluster> out;
    if (upright) {
      for (const Node* n : nodes) out.push_back({n->text, false});
      return out;
    }
    for (std::size_t k = 0; k < nodes.size();) {
      if (!is_latin(base_of(nodes[k]->text))) {
        out.push_back({nodes[k]->text, is_letter(base_of(nodes[k]->text))});
        ++k;
        continue;
      }
      std::size_t e = k;
      std::string word;
      while (e < nodes.size() && is_latin(base_of(nodes[e]->text))) word += nodes[e++]->text;
      const bool up = upright_word(word, e - k);  // letters, not bytes: q̇ is one
      for (; k < e; ++k) out.push_back({nodes[k]->text, !up});
    }
    return out;
  }

  /// A run of clusters, one layout per stretch of one style.
  MathBox run(const std::vector<Cluster>& cs, double size) {
    std::vector<MathBox> parts;
    for (std::size_t k = 0; k < cs.size();) {
      std::string s;
      const bool italic = cs[k].italic;
      while (k < cs.size() && (cs[k].italic == italic || is_space(base_of(cs[k].text))))
        s += cs[k++].text;
      parts.push_back(text(s, italic, size));
    }
    return hbox(std::move(parts));
  }

  MathBox row(const std::vector<Node>& nodes, double size, bool fractions) {
    // Character nodes between script groups, styled as words.
    std::vector<MathBox> out;
    std::vector<const Node*> chars;
    std::vector<const Node*> pre;  // script groups waiting for their base
    bool last_is_base = false;     // the box last pushed can carry post-scripts
    bool last_italic = false;
    auto flush = [&](bool keep_last_as_base) {
      std::vector<Cluster> cs = styled(chars);
      chars.clear();
      if (cs.empty()) return;
      Cluster last = cs.back();
      const char32_t c = base_of(last.text);
      const bool base = !is_space(c) && !is_open(c) && !is_operator(c);
      if (keep_last_as_base && base) cs.pop_back();
      if (!cs.empty()) out.push_back(run(cs, size));
      if (keep_last_as_base && base) out.push_back(run({last}, size));
      last_is_base = base;
      last_italic = last.italic;
    };
    auto scripts_of = [&](const std::vector<const Node*>& groups, MathBox base, bool is_pre,
                          bool italic) {
      const Node* sup = nullptr;
      const Node* sub = nullptr;
      for (const Node* g : groups) (g->kind == Node::sup ? sup : sub) = g;
      const double ss = script_size(size);
      MathBox bsup, bsub;
      if (sup) bsup = row(sup->kids, ss, false);
      if (sub) bsub = row(sub->kids, ss, false);
      return scripted(std::move(base), sup ? &bsup : nullptr, sub ? &bsub : nullptr, is_pre,
                      italic, size);
    };
    for (std::size_t k = 0; k < nodes.size(); ++k) {
      const Node& nd = nodes[k];
      if (nd.kind == Node::chars) {
        if (fractions && base_of(nd.text) == '/' && frac_at(nodes, k)) {
          // Numerator: the character nodes just before, back to a space or an operator.
          std::size_t a = k;
          while (a > 0 && k - a < chars.size() && nodes[a - 1].kind == Node::chars &&
                 !ends_operand(base_of(nodes[a - 1].text)))
            --a;
          std::size_t e = k + 1;
          while (e < nodes.size() && (nodes[e].kind != Node::chars || !ends_operand(base_of(nodes[e].text))))
            ++e;
          chars.resize(chars.size() - (k - a));
          flush(false);
          const std::vector<Node> num(nodes.begin() + static_cast<long>(a), nodes.begin() + static_cast<long>(k));
          const std::vector<Node> den(nodes.begin() + static_cast<long>(k + 1), nodes.begin() + static_cast<long>(e));
          out.push_back(fraction(row(num, size, false), row(den, size, false), size));
          last_is_base = true;
          last_italic = false;
          k = e - 1;
          continue;
        }
        if (!pre.empty()) {  // the base of waiting pre-scripts
          flush(false);
          std::vector<Cluster> base = styled({&nd});
          out.push_back(scripts_of(pre, run(base, size), true, base.front().italic));
          pre.clear();
          last_is_base = true;
          last_italic = base.front().italic;
          continue;
        }
        chars.push_back(&nd);
        continue;
      }
      // A script group: collect it with the groups right after it.
      std::vector<const Node*> groups{&nd};
      while (k + 1 < nodes.size() && nodes[k + 1].kind != Node::chars) groups.push_back(&nodes[++k]);
      const bool follows_base = !chars.empty() ? [&] {
        const char32_t c = base_of(chars.back()->text);
        return !is_space(c) && !is_open(c) && !is_operator(c);
      }() : (last_is_base && pre.empty() && !out.empty());
      if (follows_base && pre.empty() && limit_word(chars, groups)) {
        // lim with its limit under it (lim over Δt → 0), not as a subscript
        chars.resize(chars.size() - 3);
        flush(false);
        out.push_back(under(text("lim", false, size), row(groups.front()->kids, script_size(size), false), size));
        last_is_base = false;
        continue;
      }
      if (follows_base && pre.empty()) {
        if (!chars.empty()) flush(true);
        MathBox base = std::move(out.back());
        out.pop_back();
        out.push_back(scripts_of(groups, std::move(base), false, last_italic));
        last_is_base = true;
      } else {
        flush(false);
        last_is_base = false;
        pre.insert(pre.end(), groups.begin(), groups.end());
      }
    }
    flush(false);
    if (!pre.empty()) out.push_back(scripts_of(pre, MathBox{0, 0, 0, [](double, double) {}}, true, false));
    return hbox(std::move(out));
  }

  /// A slash with something on both sides and no space next to it.
  static bool frac_at(const std::vector<Node>& nodes, std::size_t k) {
    if (k == 0 || k + 1 >= nodes.size()) return false;
    const Node& a = nodes[k - 1];
    const Node& b = nodes[k + 1];
    // After a script (∂M<sub>kj</sub>/∂θ) the numerator is not a run of characters: the slash
    // stays inline rather than stand over an empty numerator.
    if (a.kind != Node::chars) return false;
    return !ends_operand(base_of(a.text)) &&
           !(b.kind == Node::chars && ends_operand(base_of(b.text)));
  }
};

}  // namespace

MathBox typeset_math(Document& d, const std::string& markup, double size) {
  std::size_t i = 0;
  const std::vector<Node> nodes = parse(markup, i, "");
  Typesetter t{d, units_only(markup)};
  return t.row(nodes, size, true);
}

}  // namespace dynlab::document
