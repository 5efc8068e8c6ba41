// Render preparation of Mitsuba 0.x and 3 files: the film's size and format, the sampler's
// count and seed, and for 0.x files the edits Mitsuba 3 needs before it loads them (it
// renames camelCase properties itself but refuses the plugins and properties it dropped).
// Every edit keeps what the renderer computes: where none can, the scene is refused here
// with the reason, and the case is listed as one that cannot be rendered.
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <map>
#include <sstream>

#include <pugixml.hpp>

#include "tests/render/scene_prep.hpp"

namespace render {
namespace {

using Defaults = std::map<std::string, std::string>;

std::string resolved(const std::string& v, const Defaults& defs) {
  if (v.size() > 1 && v[0] == '$') {
    auto it = defs.find(v.substr(1));
    if (it != defs.end()) return it->second;
  }
  return v;
}

pugi::xml_node property(pugi::xml_node parent, std::initializer_list<const char*> names) {
  for (pugi::xml_node c : parent.children())
    for (const char* n : names)
      if (std::string(c.attribute("name").value()) == n) return c;
  return {};
}

// Sets a property, whatever spelling it had, to one element in `spelling`.
void set_property(pugi::xml_node parent, const char* tag, std::initializer_list<const char*> names,
                  const char* spelling, const std::string& value) {
  while (pugi::xml_node old = property(parent, names)) parent.remove_child(old);
  pugi::xml_node e = parent.prepend_child(tag);
  e.append_attribute("name") = spelling;
  e.append_attribute("value") = value.c_str();
}

// sRGB code value to linear (IEC 61966-2-1).
double srgb_decode(double v) { return v <= 0.04045 ? v / 12.92 : std::pow((v + 0.055) / 1.055, 2.4); }

std::vector<double> numbers(std::string v) {
  for (char& c : v) if (c == ',') c = ' ';
  std::istringstream in(v);
  std::vector<double> xs;
  double x;
  while (in >> x) xs.push_back(x);
  return xs;
}

// Whether a <transform> swaps handedness: the sign of its determinant, from its children.
bool swaps_handedness(pugi::xml_node t) {
  bool neg = false;
  for (pugi::xml_node c : t.children()) {
    const std::string tag = c.name();
    if (tag == "matrix") {
      const auto m = numbers(c.attribute("value").value());
      if (m.size() < 11) continue;
      const double det = m[0] * (m[5] * m[10] - m[6] * m[9]) - m[1] * (m[4] * m[10] - m[6] * m[8]) + m[2] * (m[4] * m[9] - m[5] * m[8]);
      neg ^= det < 0;
    } else if (tag == "scale") {
      double x = 1, y = 1, z = 1;
      if (c.attribute("value")) {
        const auto v = numbers(c.attribute("value").value());
        if (v.size() == 1) x = y = z = v[0];
        if (v.size() == 3) x = v[0], y = v[1], z = v[2];
      }
      if (c.attribute("x")) x = c.attribute("x").as_double();
      if (c.attribute("y")) y = c.attribute("y").as_double();
      if (c.attribute("z")) z = c.attribute("z").as_double();
      neg ^= x * y * z < 0;
    }  // translate, rotate and lookat keep handedness
  }
  return neg;
}

bool is_old(pugi::xml_node scene) {
  const std::string v = scene.attribute("version").value();
  return !v.empty() && v[0] == '0';
}

// The edits Mitsuba 3 needs to load a 0.x file. Returns false (with `why`) for what it
// cannot render as 0.6 would.
bool adapt_old(pugi::xml_node scene, const std::vector<std::string>& drop, std::vector<std::string>& log, std::string& why) {
  std::vector<pugi::xml_node> all;
  struct Walk : pugi::xml_tree_walker {
    std::vector<pugi::xml_node>* out;
    bool for_each(pugi::xml_node& n) override {
      if (n.type() == pugi::node_element) out->push_back(n);
      return true;
    }
  } walk;
  walk.out = &all;
  scene.traverse(walk);
  std::map<std::string, int> counts;
  // Nodes are removed after the walk: a removed node's handle (and its children's) dangles.
  std::vector<pugi::xml_node> doomed;
  auto doom = [&](pugi::xml_node parent, std::initializer_list<const char*> names) {
    for (pugi::xml_node c : parent.children())
      for (const char* nm : names)
        if (std::string(c.attribute("name").value()) == nm) doomed.push_back(c);
  };
  for (pugi::xml_node n : all) {
    const std::string tag = n.name(), type = n.attribute("type").value(), name = n.attribute("name").value();
    if (!type.empty())
      for (pugi::xml_node c : n.children())
        for (const std::string& d : drop)
          if (d == type + "/" + c.attribute("name").value()) {
            doomed.push_back(c);
            ++counts["\"" + std::string(c.attribute("name").value()) + "\" of " + type + " removed (Mitsuba 3 refused it as unread; 0.6 ignores what it does not read)"];
          }
    if (tag == "lookAt") {
      n.set_name("lookat");
      ++counts["<lookAt> -> <lookat>"];
    }
    if (tag == "animation") {
      // Mitsuba 3 has no animated transforms: the first keyframe, where the shutter opens.
      pugi::xml_node first = n.child("transform");
      if (first) {
        pugi::xml_node t = n.parent().insert_copy_before(first, n);
        t.attribute("name") ? void(t.attribute("name") = name.c_str()) : void(t.append_attribute("name") = name.c_str());
        t.remove_attribute("time");
      }
      doomed.push_back(n);
      ++counts["<animation> -> its first keyframe (Mitsuba 3 has no animated transforms)"];
      continue;
    }
    if (tag == "texture" && type == "vertexcolors") {
      // Mitsuba 3 reads a mesh's vertex colours through mesh_attribute.
      n.attribute("type") = "mesh_attribute";
      n.append_child("string").append_attribute("name") = "name";
      n.last_child().append_attribute("value") = "vertex_color";
      ++counts["vertexcolors -> mesh_attribute vertex_color"];
    }
    if (name == "strictNormals") {
      doomed.push_back(n);
      ++counts["strictNormals removed (Mitsuba 3 has none)"];
      continue;
    }
    if (tag == "srgb") {
      // An sRGB-encoded colour: the linear value Mitsuba 0.6 decodes it to.
      const std::string v = n.attribute("value").value();
      std::vector<double> xs;
      if (v.size() == 7 && v[0] == '#') {  // #rrggbb
        for (int k = 0; k < 3; ++k) xs.push_back(std::stoi(v.substr(size_t(1 + 2 * k), 2), nullptr, 16) / 255.0);
      } else {
        xs = numbers(v);
      }
      if (xs.size() == 1) xs = {xs[0], xs[0], xs[0]};
      if (xs.size() != 3) { why = "<srgb> with " + std::to_string(xs.size()) + " values"; return false; }
      std::ostringstream out;
      out.precision(9);
      out << srgb_decode(xs[0]) << ' ' << srgb_decode(xs[1]) << ' ' << srgb_decode(xs[2]);
      n.set_name("rgb");
      n.attribute("value") = out.str().c_str();
      ++counts["<srgb> -> linear <rgb>"];
    }
    if (tag == "film" && (type == "ldrfilm" || type == "hdrfilm")) {
      if (type == "ldrfilm") ++counts["ldrfilm -> hdrfilm (tonemapping dropped: the harness compares radiance)"];
      n.attribute("type") = "hdrfilm";
      if (pugi::xml_node hq = property(n, {"highQualityEdges"})) {
        hq.attribute("name") = "sample_border";
        ++counts["film highQualityEdges -> sample_border"];
      }
      doom(n, {"tonemapMethod", "gamma", "exposure", "key", "burn", "banner", "attachLog", "metadata", "label"});
      if (pugi::xml_node pf = property(n, {"pixelFormat"}))
        if (std::string(pf.attribute("value").value()).find("spectrum") != std::string::npos) pf.attribute("value") = "rgb";
    }
    if (tag == "sampler" && (type == "halton" || type == "hammersley" || type == "sobol")) {
      ++counts["sampler " + type + " -> independent (Mitsuba 3 has none)"];
      n.attribute("type") = "independent";
    }
    if (tag == "sampler") doom(n, {"scramble", "dimension"});
    if (tag == "integrator" && (type == "bdpt" || type == "pssmlt" || type == "mlt" || type == "erpt")) {
      // Unbiased estimators of the same image: path tracing with the same depth renders it.
      ++counts["integrator " + type + " -> path (same image, another estimator)"];
      n.attribute("type") = "path";
      for (pugi::xml_node c : n.children()) {
        const std::string pn = c.attribute("name").value();
        if (!c.attribute("name").empty() && pn != "maxDepth" && pn != "rrDepth" && pn != "max_depth" && pn != "rr_depth") doomed.push_back(c);
      }
    }
    if (tag == "integrator" && (type == "photonmapper" || type == "ppm" || type == "sppm" || type == "vpl" || type == "irrcache" || type == "adaptive")) {
      why = "integrator \"" + type + "\" (Mitsuba 3 has none, and its image differs from path tracing)";
      return false;
    }
    if (tag == "bsdf" && (type == "conductor" || type == "roughconductor")) {
      // Mitsuba 3's conductors sit in vacuum: 0.x's extEta divides eta and k.
      if (pugi::xml_node ext = property(n, {"extEta"})) {
        const std::string v = ext.attribute("value").value();
        const double e = v == "vacuum" ? 1.0 : v == "air" ? 1.000277 : std::atof(v.c_str());
        if (!(e > 0)) { why = "conductor extEta \"" + v + "\""; return false; }
        if (std::fabs(e - 1) > 1e-3) {
          for (const char* k : {"eta", "k"}) {
            pugi::xml_node q = property(n, {k});
            const std::string qt = q ? q.name() : "";
            if (qt != "rgb" && qt != "float" && qt != "spectrum") { why = "conductor extEta " + v + " with a named or textured eta/k"; return false; }
            std::string vals = q.attribute("value").value();
            for (char& c : vals) if (c == ',') c = ' ';
            std::istringstream in(vals);
            std::ostringstream o;
            o.precision(9);
            double x;
            bool first = true;
            while (in >> x) { o << (first ? "" : " ") << x / e; first = false; }
            if (vals.find(':') != std::string::npos) { why = "conductor extEta with a sampled spectrum"; return false; }
            q.attribute("value") = o.str().c_str();
          }
          ++counts["conductor extEta folded into eta and k"];
        } else {
          ++counts["conductor extEta " + v + " removed (Mitsuba 3's conductors are in vacuum)"];
        }
        doomed.push_back(ext);
      }
    }
    if (tag == "shape" && type == "sphere") {
      // Mitsuba 0.6's sphere faces out whatever its toWorld; Mitsuba 3's faces in under a
      // toWorld that swaps handedness (flip_normals undoes it).
      pugi::xml_node t = n.find_child_by_attribute("transform", "name", "toWorld");
      if (t && swaps_handedness(t)) {
        pugi::xml_node f = property(n, {"flipNormals"});
        const bool flip = f && std::string(f.attribute("value").value()) == "true";
        if (!f) {
          f = n.prepend_child("boolean");
          f.append_attribute("name") = "flipNormals";
          f.append_attribute("value") = "false";
        }
        f.attribute("value") = flip ? "false" : "true";
        ++counts["sphere under a mirroring toWorld: flipNormals toggled (Mitsuba 3 turns its normals in)"];
      }
    }
    if (tag == "bsdf" && type == "mixturebsdf") {
      // 0.6's weighted sum of BSDFs; Mitsuba 3's blendbsdf blends two: (1 - w) b0 + w b1.
      pugi::xml_node weights = property(n, {"weights"});
      std::vector<pugi::xml_node> parts;
      for (pugi::xml_node c : n.children("bsdf")) parts.push_back(c);
      for (pugi::xml_node c : n.children("ref")) parts.push_back(c);
      const auto w = weights ? numbers(weights.attribute("value").value()) : std::vector<double>{};
      if (parts.size() != 2 || w.size() != 2 || std::fabs(w[0] + w[1] - 1) > 1e-4) {
        why = "mixturebsdf of other than two BSDFs with weights summing to 1 (Mitsuba 3 blends two)";
        return false;
      }
      n.attribute("type") = "blendbsdf";
      weights.set_name("float");
      weights.attribute("name") = "weight";
      weights.attribute("value") = std::to_string(w[1]).c_str();
      doom(n, {"ensureEnergyConservation"});
      ++counts["mixturebsdf of two -> blendbsdf"];
    }
    if (tag == "medium" && type == "homogeneous" && (property(n, {"sigmaS"}) || property(n, {"sigmaA"}))) {
      // Mitsuba 3 takes sigma_t and albedo, and reads an RGB sigma_t as a reflectance (at most
      // 1): sigma_t = sigma_s + sigma_a, albedo = sigma_s / sigma_t, the peak in the scale.
      auto rgb = [&](const char* k) {
        pugi::xml_node q = property(n, {k});
        auto v = q ? numbers(q.attribute("value").value()) : std::vector<double>{0};
        if (v.size() == 1) v = {v[0], v[0], v[0]};
        return v;
      };
      const auto sa = rgb("sigmaA"), ss = rgb("sigmaS");
      if (sa.size() != 3 || ss.size() != 3) { why = "homogeneous medium with spectral sigmaA/sigmaS"; return false; }
      double t[3], al[3], peak = 0;
      for (int i = 0; i < 3; ++i) {
        t[i] = sa[size_t(i)] + ss[size_t(i)];
        al[i] = t[i] > 0 ? ss[size_t(i)] / t[i] : 0;
        peak = std::max(peak, t[i]);
      }
      double scale = 1;
      if (pugi::xml_node sc = property(n, {"scale"})) scale = std::atof(sc.attribute("value").value()), doomed.push_back(sc);
      if (peak > 1) { for (double& v : t) v /= peak; scale *= peak; }
      doom(n, {"sigmaA", "sigmaS"});
      auto add = [&](const char* tag2, const char* nm, std::string v) {
        pugi::xml_node e = n.prepend_child(tag2);
        e.append_attribute("name") = nm;
        e.append_attribute("value") = v.c_str();
      };
      std::ostringstream ts, as;
      ts.precision(9);
      as.precision(9);
      ts << t[0] << ' ' << t[1] << ' ' << t[2];
      as << al[0] << ' ' << al[1] << ' ' << al[2];
      add("rgb", "sigmaT", ts.str());
      add("rgb", "albedo", as.str());
      add("float", "scale", std::to_string(scale));
      ++counts["homogeneous sigmaS/sigmaA -> sigmaT/albedo (the peak in the scale)"];
    }
    if (tag == "string" && name == "filterType") {
      const std::string v = n.attribute("value").value();
      if (v == "ewa" || v == "trilinear") {
        n.attribute("value") = "bilinear";
        ++counts["bitmap filterType " + v + " -> bilinear"];
      }
    }
  }
  std::sort(doomed.begin(), doomed.end(), [](pugi::xml_node a, pugi::xml_node b) { return a.internal_object() < b.internal_object(); });
  doomed.erase(std::unique(doomed.begin(), doomed.end()), doomed.end());
  for (pugi::xml_node n : doomed) n.parent().remove_child(n);
  for (auto& [what, k] : counts) log.push_back(what + (k > 1 ? " (x" + std::to_string(k) + ")" : ""));
  return true;
}

}  // namespace

PrepResult prep_mitsuba(const std::string& text, SceneFormat format, const PrepOptions& o) {
  PrepResult r;
  pugi::xml_document doc;
  const pugi::xml_parse_result ok = doc.load_buffer(text.data(), text.size(), pugi::parse_default | pugi::parse_comments);
  if (!ok) {
    r.error = std::string("XML: ") + ok.description();
    return r;
  }
  pugi::xml_node scene = doc.child("scene");
  if (!scene) {
    r.error = "no <scene>";
    return r;
  }
  const bool old = is_old(scene);
  if (o.adapt_mitsuba06 && old && !adapt_old(scene, o.drop, r.edits, r.error)) return r;
  Defaults defs;
  for (pugi::xml_node d : scene.children("default")) defs[d.attribute("name").value()] = d.attribute("value").value();
  pugi::xml_node sensor = scene.child("sensor");
  if (!sensor) {
    r.error = "no <sensor> in the main file";
    return r;
  }
  if (o.resolution > 0) {
    pugi::xml_node film = sensor.child("film");
    if (!film) {
      film = sensor.append_child("film");
      film.append_attribute("type") = "hdrfilm";
      r.edits.push_back("film: none in the scene; hdrfilm added");
    }
    auto get = [&](std::initializer_list<const char*> names, int fallback) {
      pugi::xml_node p = property(film, names);
      return p ? std::atoi(resolved(p.attribute("value").value(), defs).c_str()) : fallback;
    };
    const int w = get({"width"}, 768), h = get({"height"}, 576);
    const double s = double(o.resolution) / double(std::max(w, h));
    const int nw = std::max(1, int(std::lround(w * s))), nh = std::max(1, int(std::lround(h * s)));
    set_property(film, "integer", {"width"}, "width", std::to_string(nw));
    set_property(film, "integer", {"height"}, "height", std::to_string(nh));
    if (property(film, {"cropWidth", "crop_width", "cropHeight", "crop_height"})) {
      r.error = "the film has a crop window (not scaled by the harness)";
      return r;
    }
    r.edits.push_back("film: " + std::to_string(w) + "x" + std::to_string(h) + " -> " + std::to_string(nw) + "x" + std::to_string(nh));
  }
  // The renders' copies (a seed, or the 0.x edits) write full floats to OpenEXR; the copy
  // scenec converts keeps the scene's film as it was.
  pugi::xml_node film_out = o.seed >= 0 || o.adapt_mitsuba06 ? sensor.child("film") : pugi::xml_node();
  if (pugi::xml_node film = film_out) {
    set_property(film, "string", {"fileFormat", "file_format"}, old ? "fileFormat" : "file_format", "openexr");
    // Full floats: half floats round bright pixels by up to 1/2048.
    set_property(film, "string", {"componentFormat", "component_format"}, old ? "componentFormat" : "component_format", "float32");
  }
  if (o.spp > 0 || o.seed >= 0) {
    pugi::xml_node sampler = sensor.child("sampler");
    if (!sampler) {
      sampler = sensor.append_child("sampler");
      sampler.append_attribute("type") = "independent";
      r.edits.push_back("sampler: none in the scene; independent added");
    }
    if (o.spp > 0) {
      set_property(sampler, "integer", {"sampleCount", "sample_count"}, old ? "sampleCount" : "sample_count", std::to_string(o.spp));
      r.edits.push_back("sampler: " + std::to_string(o.spp) + " samples");
    }
    if (o.seed >= 0) {
      set_property(sampler, "integer", {"seed"}, "seed", std::to_string(o.seed));
      r.edits.push_back("sampler: seed " + std::to_string(o.seed));
    }
  }
  (void)format;
  std::ostringstream out;
  doc.save(out, "  ");
  r.text = out.str();
  return r;
}

}  // namespace render
