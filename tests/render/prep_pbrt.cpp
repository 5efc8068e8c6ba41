// Render preparation of pbrt-v3, pbrt-v4 and LuxRender files (one syntax): the Film's
// resolution, the Sampler's sample count, LuxRender's halting and output, pbrt-v3's mirrored
// camera. Only the main file is edited; a Film or Sampler in an included file is an error.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <optional>
#include <string_view>

#include "tests/render/scene_prep.hpp"

namespace render {
namespace {

struct Token {
  enum Kind { Word, String, Open, Close } kind;
  size_t begin, end;  // byte range in the text, quotes included
  std::string_view text(std::string_view src) const { return src.substr(begin, end - begin); }
  std::string_view inner(std::string_view src) const {
    return kind == String ? src.substr(begin + 1, end - begin - 2) : text(src);
  }
};

std::vector<Token> tokenize(std::string_view s) {
  std::vector<Token> out;
  size_t i = 0;
  while (i < s.size()) {
    const char c = s[i];
    if (c == ' ' || c == '\t' || c == '\r' || c == '\n') {
      ++i;
    } else if (c == '#') {
      while (i < s.size() && s[i] != '\n') ++i;
    } else if (c == '"') {
      size_t j = i + 1;
      while (j < s.size() && s[j] != '"' && s[j] != '\n') j += s[j] == '\\' ? 2 : 1;
      j = std::min(j + 1, s.size());
      out.push_back({Token::String, i, j});
      i = j;
    } else if (c == '[' || c == ']') {
      out.push_back({c == '[' ? Token::Open : Token::Close, i, i + 1});
      ++i;
    } else {
      size_t j = i;
      while (j < s.size() && !std::strchr(" \t\r\n#\"[]", s[j])) ++j;
      out.push_back({Token::Word, i, j});
      i = j;
    }
  }
  return out;
}

bool is_directive(const Token& t, std::string_view src) {
  if (t.kind != Token::Word) return false;
  const char c = src[t.begin];
  return c >= 'A' && c <= 'Z';
}

// One parameter of a directive: `"type name" value` or `"type name" [ values ]`.
struct Param {
  std::string type, name;
  size_t begin, end;                    // the whole parameter's text
  std::vector<std::string_view> values; // quotes stripped
};

struct Directive {
  std::string_view name;
  size_t begin, end;     // from the directive's name to its last token
  std::string_view kind; // the quoted type after the name ("" when none)
  size_t kind_end;       // the end of the name, or of the type string
  std::vector<Param> params;
  std::vector<std::string_view> numbers;  // bare values (Transform [ ... ], LookAt ...)
  std::vector<Token> number_tokens;
};

std::vector<Directive> directives(std::string_view src, const std::vector<Token>& toks) {
  std::vector<Directive> out;
  size_t i = 0;
  while (i < toks.size()) {
    if (!is_directive(toks[i], src)) { ++i; continue; }
    Directive d;
    d.name = toks[i].text(src);
    d.begin = toks[i].begin;
    d.end = d.kind_end = toks[i].end;
    ++i;
    // A first string followed by another string or the next directive is the type.
    if (i < toks.size() && toks[i].kind == Token::String &&
        (i + 1 >= toks.size() || toks[i + 1].kind == Token::String || is_directive(toks[i + 1], src))) {
      d.kind = toks[i].inner(src);
      d.end = d.kind_end = toks[i].end;
      ++i;
    }
    while (i < toks.size() && !is_directive(toks[i], src)) {
      const Token& t = toks[i];
      if (t.kind == Token::String && i + 1 < toks.size() && !is_directive(toks[i + 1], src) &&
          toks[i + 1].kind != Token::Close && t.inner(src).find(' ') != std::string_view::npos) {
        Param p;
        const std::string_view decl = t.inner(src);
        const size_t sp = decl.find(' ');
        p.type = std::string(decl.substr(0, sp));
        p.name = std::string(decl.substr(decl.find_first_not_of(' ', sp)));
        p.begin = t.begin;
        ++i;
        if (toks[i].kind == Token::Open) {
          ++i;
          while (i < toks.size() && toks[i].kind != Token::Close && !is_directive(toks[i], src))
            p.values.push_back(toks[i++].inner(src));
          if (i < toks.size() && toks[i].kind == Token::Close) ++i;
        } else {
          p.values.push_back(toks[i++].inner(src));
        }
        p.end = toks[i - 1].end;
        d.end = p.end;
        d.params.push_back(std::move(p));
      } else {
        if (t.kind == Token::Word || t.kind == Token::String) {
          d.numbers.push_back(t.inner(src));
          d.number_tokens.push_back(t);
        }
        d.end = t.end;
        ++i;
      }
    }
    out.push_back(std::move(d));
  }
  return out;
}

struct Edit {
  size_t begin, end;
  std::string text;
};

std::string apply(std::string_view src, std::vector<Edit> edits) {
  std::stable_sort(edits.begin(), edits.end(), [](const Edit& a, const Edit& b) { return a.begin < b.begin; });
  std::string out;
  size_t at = 0;
  for (const Edit& e : edits) {
    out.append(src.substr(at, e.begin - at));
    out += e.text;
    at = e.end;
  }
  out.append(src.substr(at));
  return out;
}

const Param* find(const Directive& d, std::string_view name) {
  for (const Param& p : d.params)
    if (p.name == name) return &p;
  return nullptr;
}

// The directive rewritten: its name and type, the parameters not in `drop`, then `add`.
std::string rewrite(std::string_view src, const Directive& d, const std::vector<std::string>& drop,
                    const std::string& add, std::string_view new_kind = {}) {
  std::string out(d.name);
  if (!new_kind.empty()) out += " \"" + std::string(new_kind) + "\"";
  else if (!d.kind.empty()) out += " \"" + std::string(d.kind) + "\"";
  for (const Param& p : d.params)
    if (std::find(drop.begin(), drop.end(), p.name) == drop.end()) out += " " + std::string(src.substr(p.begin, p.end - p.begin));
  return out + add;
}

int int_value(const Param* p, int fallback) {
  if (!p || p->values.empty()) return fallback;
  return std::atoi(std::string(p->values[0]).c_str());
}

// The scene's resolution scaled so that its longer side is `res` (aspect kept, at least 1).
std::pair<int, int> scaled(int w, int h, int res) {
  const double s = double(res) / double(std::max(w, h));
  return {std::max(1, int(std::lround(w * s))), std::max(1, int(std::lround(h * s)))};
}

}  // namespace

PrepResult prep_pbrt_like(const std::string& text, SceneFormat format, const PrepOptions& o) {
  PrepResult r;
  const std::string_view src = text;
  const auto toks = tokenize(src);
  const auto ds = directives(src, toks);
  const bool lux = format == SceneFormat::Lux;
  std::vector<Edit> edits;
  std::optional<size_t> world_begin, camera_at;
  bool film_seen = false, sampler_seen = false, include_before_world = false;
  for (const Directive& d : ds) {
    if (d.name == "WorldBegin" && !world_begin) world_begin = d.begin;
    if (d.name == "Camera" && !camera_at) camera_at = d.begin;
    if (d.name == "Include" && !world_begin) include_before_world = true;
  }
  if (!world_begin) {
    r.error = "no WorldBegin in the main file";
    return r;
  }
  const int default_w = lux ? 800 : 1280, default_h = lux ? 600 : 720;
  std::string film_add;
  for (const Directive& d : ds) {
    if (d.begin > *world_begin) break;
    if (d.name == "Film") {
      film_seen = true;
      std::vector<std::string> drop;
      std::string add;
      if (o.resolution > 0) {
        const int w = int_value(find(d, "xresolution"), default_w), h = int_value(find(d, "yresolution"), default_h);
        const auto [nw, nh] = scaled(w, h, o.resolution);
        drop.insert(drop.end(), {"xresolution", "yresolution"});
        add += " \"integer xresolution\" [ " + std::to_string(nw) + " ] \"integer yresolution\" [ " + std::to_string(nh) + " ]";
        r.edits.push_back("Film: " + std::to_string(w) + "x" + std::to_string(h) + " -> " + std::to_string(nw) + "x" + std::to_string(nh));
      }
      if (lux) {
        // Linear radiance in an EXR at the harness's path, nothing else written.
        drop.insert(drop.end(), {"filename", "write_exr", "write_exr_applyimaging", "write_exr_halftype",
                                 "write_exr_channels", "write_png", "write_tga", "write_resume_flm",
                                 "write_exr_ZBuf", "write_png_ZBuf", "write_tga_ZBuf", "writeinterval"});
        if (!o.output.empty()) add += " \"string filename\" [ \"" + o.output + "\" ]";
        add += " \"bool write_exr\" [ \"true\" ] \"bool write_exr_applyimaging\" [ \"false\" ] \"bool write_exr_halftype\" [ \"false\" ]"
               " \"string write_exr_channels\" [ \"RGB\" ] \"bool write_png\" [ \"false\" ] \"bool write_tga\" [ \"false\" ]"
               " \"bool write_resume_flm\" [ \"false\" ] \"integer writeinterval\" [ 100000 ]";
        r.edits.push_back("Film: linear RGB EXR, no other output");
        if (o.srgb_primaries) {
          // pbrt and Mitsuba write sRGB (its primaries, a D65 white); LuxRender's default is
          // SMPTE-C with a white of (0.314275, 0.329411).
          drop.insert(drop.end(), {"colorspace_red", "colorspace_green", "colorspace_blue", "colorspace_white"});
          add += " \"float colorspace_red\" [ 0.64 0.33 ] \"float colorspace_green\" [ 0.3 0.6 ] \"float colorspace_blue\" [ 0.15 0.06 ]"
                 " \"float colorspace_white\" [ 0.3127 0.329 ]";
          r.edits.push_back("Film: sRGB primaries and white");
        }
        if (o.spp > 0) {
          drop.insert(drop.end(), {"haltspp", "halttime", "haltthreshold"});
          add += " \"integer haltspp\" [ " + std::to_string(o.spp) + " ]";
          r.edits.push_back("Film: haltspp " + std::to_string(o.spp));
        }
        if (o.halt_seconds > 0) {
          drop.insert(drop.end(), {"halttime"});
          add += " \"integer halttime\" [ " + std::to_string(o.halt_seconds) + " ]";
        }
      }
      edits.push_back({d.begin, d.end, rewrite(src, d, drop, add)});
    }
    if (d.name == "Sampler") {
      sampler_seen = true;
      std::vector<std::string> drop;
      std::string add;
      std::string_view kind = d.kind;
      if (lux && (kind == "metropolis" || kind == "erpt")) {
        // Metropolis and ERPT have no per-pixel sample count to match and a start-up bias
        // at small counts: the comparison renders with independent random samples.
        r.edits.push_back("Sampler: " + std::string(kind) + " -> random");
        drop = {};
        for (const Param& p : d.params) drop.push_back(p.name);
        kind = "random";
      }
      if (o.spp > 0) {
        if (kind == "stratified" && !lux) {
          const int n = std::max(1, int(std::lround(std::sqrt(double(o.spp)))));
          drop.insert(drop.end(), {"xsamples", "ysamples", "pixelsamples"});
          add += " \"integer xsamples\" [ " + std::to_string(n) + " ] \"integer ysamples\" [ " + std::to_string(n) + " ]";
          r.edits.push_back("Sampler: stratified " + std::to_string(n) + "x" + std::to_string(n));
        } else if (!lux) {
          drop.push_back("pixelsamples");
          add += " \"integer pixelsamples\" [ " + std::to_string(o.spp) + " ]";
          r.edits.push_back("Sampler: pixelsamples " + std::to_string(o.spp));
        }
      }
      edits.push_back({d.begin, d.end, rewrite(src, d, drop, add, kind)});
    }
  }
  if (!film_seen && (o.resolution > 0 || lux)) {
    if (include_before_world) {
      r.error = "no Film in the main file, and an Include before WorldBegin may hold one";
      return r;
    }
    const auto [nw, nh] = scaled(default_w, default_h, o.resolution > 0 ? o.resolution : std::max(default_w, default_h));
    std::string film = lux ? "Film \"fleximage\"" : format == SceneFormat::PbrtV4 ? "Film \"rgb\"" : "Film \"image\"";
    film += " \"integer xresolution\" [ " + std::to_string(nw) + " ] \"integer yresolution\" [ " + std::to_string(nh) + " ]";
    if (lux) {
      // Made by the same code as an edited Film: prepare it as a scene that had one.
      PrepResult inner = prep_pbrt_like(film + "\nWorldBegin\n", format, o);
      film = inner.text.substr(0, inner.text.find("\nWorldBegin"));
    }
    edits.push_back({*world_begin, *world_begin, film + "\n"});
    r.edits.push_back("Film: none in the scene; added " + std::to_string(nw) + "x" + std::to_string(nh));
  }
  if (!sampler_seen && o.spp > 0) {
    if (include_before_world) {
      r.error = "no Sampler in the main file, and an Include before WorldBegin may hold one";
      return r;
    }
    // The renderer's default sampler, with the count: pbrt-v3 halton, pbrt-v4 zsobol, Lux random.
    const char* kind = lux ? "random" : format == SceneFormat::PbrtV4 ? "zsobol" : "halton";
    if (!lux) edits.push_back({*world_begin, *world_begin, std::string("Sampler \"") + kind + "\" \"integer pixelsamples\" [ " + std::to_string(o.spp) + " ]\n"});
    r.edits.push_back(std::string("Sampler: none in the scene; ") + (lux ? "Lux's default kept" : "default added with the count"));
  }
  if (o.mirror) {
    // Mirror camera space in x: world-to-camera becomes S·W with S = diag(-1, 1, 1). A
    // Transform before the Camera replaces the matrix, so its first row is negated; otherwise
    // a Scale at the top of the file is the first factor of every product that follows.
    if (!camera_at) {
      r.error = "no Camera to mirror";
      return r;
    }
    const Directive* last_transform = nullptr;
    for (const Directive& d : ds) {
      if (d.begin > *camera_at) break;
      if (d.name == "Transform") last_transform = &d;
      if (d.name == "Identity") last_transform = &d;
      if (d.name == "CoordSysTransform") {
        r.error = "CoordSysTransform before Camera: cannot mirror";
        return r;
      }
    }
    if (last_transform && last_transform->name == "Transform") {
      if (last_transform->number_tokens.size() != 16) {
        r.error = "Transform before Camera without 16 values";
        return r;
      }
      for (int k : {0, 4, 8, 12}) {
        const Token& t = last_transform->number_tokens[size_t(k)];
        const double v = std::strtod(std::string(t.text(src)).c_str(), nullptr);
        char buf[64];
        std::snprintf(buf, sizeof buf, "%.17g", -v);
        edits.push_back({t.begin, t.end, buf});
      }
      r.edits.push_back("Camera: mirrored in x (first row of the Transform before it negated)");
    } else if (last_transform) {
      edits.push_back({last_transform->end, last_transform->end, "\nScale -1 1 1\n"});
      r.edits.push_back("Camera: mirrored in x (Scale after " + std::string(last_transform->name) + ")");
    } else {
      edits.push_back({0, 0, "Scale -1 1 1\n"});
      r.edits.push_back("Camera: mirrored in x (Scale -1 1 1 first)");
    }
  }
  r.text = apply(src, std::move(edits));
  return r;
}

}  // namespace render
