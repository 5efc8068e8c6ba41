#include "frontend/mitsuba/xml_tree.hpp"

#include <algorithm>
#include <array>
#include <charconv>
#include <cstring>
#include <cctype>
#include <filesystem>
#include <functional>
#include <set>

#include <fmt/format.h>
#include <pugixml.hpp>

namespace scenec::mitsuba {
namespace fs = std::filesystem;

namespace {

// Every tag of Mitsuba 0.6 and Mitsuba 3 scene files (their XML loaders' tag tables).
constexpr std::array kObjectTags{"integrator", "sensor", "camera", "film", "sampler", "rfilter", "emitter", "luminaire",
                                 "shape", "bsdf", "texture", "medium", "phase", "volume", "subsurface"};
constexpr std::array kValueTags{"integer", "float", "boolean", "string", "rgb", "srgb", "spectrum", "blackbody",
                                "point", "vector", "color", "transform", "animation"};
constexpr std::array kTransformTags{"translate", "rotate", "scale", "matrix", "lookat", "lookAt"};
constexpr std::array kStructureTags{"default", "include", "alias", "path", "ref", "null"};

template <size_t N>
bool in(const std::array<const char*, N>& set, std::string_view tag) {
  return std::any_of(set.begin(), set.end(), [&](const char* t) { return tag == t; });
}

std::optional<Version> parse_version(std::string_view s) {
  Version v;
  int* parts[3] = {&v.major, &v.minor, &v.patch};
  size_t i = 0;
  for (int k = 0; k < 3; ++k) {
    size_t start = i;
    while (i < s.size() && std::isdigit(uint8_t(s[i]))) ++i;
    if (i == start) return std::nullopt;
    // from_chars, not stoi: a number past int's range is no version (stoi would throw).
    if (std::from_chars(s.data() + start, s.data() + i, *parts[k]).ec != std::errc()) return std::nullopt;
    if (k < 2) {
      if (i >= s.size() || s[i] != '.') return k >= 1 ? std::optional(v) : std::nullopt;
      ++i;
    }
  }
  return i == s.size() ? std::optional(v) : std::nullopt;
}

class Loader {
 public:
  Loader(SourceManager& sm, DiagnosticEngine& diags, const XmlOptions& o) : sm_(sm), diags_(diags), o_(o) {
    for (auto& [k, v] : o.defines) params_[k] = v;
  }

  std::unique_ptr<XmlScene> run(uint32_t file) {
    auto scene = std::make_unique<XmlScene>();
    std::error_code ec;
    stack_.push_back(fs::weakly_canonical(sm_.entry(file).path, ec).string());
    try {
      if (!load(file, scene->root, /*top=*/true)) return nullptr;
    } catch (const FatalError&) {
      return nullptr;
    }
    scene->version = scene->root.version;
    collect_ids(scene->root, *scene);
    resolve_aliases(scene->root, *scene);
    check_refs(scene->root, *scene);
    if (diags_.error_count()) return nullptr;
    return scene;
  }

 private:
  // pugixml's offset is that of the element's name: point at its '<'.
  SourceLoc at(uint32_t file, const pugi::xml_node& n) const {
    ptrdiff_t off = n.offset_debug();
    return {file, uint64_t(off > 0 ? off - 1 : 0)};
  }

  // Parses `file` and appends its <scene>'s contents to `into` (or makes `into` the scene).
  bool load(uint32_t file, XmlNode& into, bool top) {
    std::string_view text = sm_.entry(file).buffer->text();
    auto doc = std::make_unique<pugi::xml_document>();
    pugi::xml_parse_result r = doc->load_buffer(text.data(), text.size(), pugi::parse_default | pugi::parse_comments);
    if (!r) {
      diags_.fatal(Group::Syntax, {file, uint64_t(r.offset)}, fmt::format("malformed XML: {}", r.description()));
    }
    pugi::xml_node root = doc->document_element();
    if (std::string_view(root.name()) != "scene") {
      diags_.error(Group::Syntax, at(file, root), root.name(),
                   fmt::format("the root element is <{}>, not <scene>", root.name()));
      return false;
    }
    Version version;
    pugi::xml_attribute va = root.attribute("version");
    if (!va) {
      diags_.error(Group::Invalid, at(file, root), "version", "<scene> has no version attribute (Mitsuba requires one)");
    } else if (auto v = parse_version(va.value())) {
      version = *v;
    } else {
      diags_.error(Group::Invalid, at(file, root), "version", fmt::format("scene version \"{}\" is not of the form 0.6.0", va.value()));
    }
    if (top) {
      into.tag = "scene";
      into.loc = at(file, root);
      into.version = version;
      for (auto a : root.attributes()) into.attributes.emplace_back(a.name(), a.value());
    }
    // <default>s of this file first: Mitsuba applies them to the whole file.
    for (pugi::xml_node c : root.children("default")) {
      std::string name = c.attribute("name").value();
      if (name.empty() || !c.attribute("value")) {
        diags_.error(Group::Invalid, at(file, c), "default", "<default> needs a name and a value");
        continue;
      }
      params_.emplace(name, c.attribute("value").value());  // -D and earlier definitions win
    }
    docs_.push_back(std::move(doc));
    for (pugi::xml_node c : root.children()) element(file, c, into, version, /*depth=*/1);
    return true;
  }

  std::string substitute(uint32_t file, const pugi::xml_node& n, std::string_view value) {
    std::string out;
    for (size_t i = 0; i < value.size(); ++i) {
      if (value[i] != '$') {
        out += value[i];
        continue;
      }
      size_t j = i + 1;
      bool braced = j < value.size() && value[j] == '{';
      if (braced) ++j;
      size_t start = j;
      while (j < value.size() && (std::isalnum(uint8_t(value[j])) || value[j] == '_')) ++j;
      std::string name(value.substr(start, j - start));
      if (braced && (j >= value.size() || value[j] != '}')) name.clear();
      if (name.empty()) {
        out += value[i];
        continue;
      }
      auto it = params_.find(name);
      if (it == params_.end()) {
        diags_.error(Group::Invalid, at(file, n), name,
                     fmt::format("parameter ${} is not defined (give a <default> or -D{}=value)", name, name));
      } else {
        out += it->second;
      }
      i = braced ? j : j - 1;
    }
    return out;
  }

  void element(uint32_t file, const pugi::xml_node& n, XmlNode& parent, Version version, int depth) {
    if (n.type() != pugi::node_element) return;
    std::string_view tag = n.name();
    if (tag == "default") return;  // applied already
    if (depth > 1000) diags_.fatal(Group::Invalid, at(file, n), "XML nesting deeper than 1000 elements");
    if (tag == "include") {
      include(file, n, parent, depth);
      return;
    }
    if (!in(kObjectTags, tag) && !in(kValueTags, tag) && !in(kTransformTags, tag) && !in(kStructureTags, tag)) {
      diags_.error(Group::Invalid, at(file, n), std::string(tag), fmt::format("unknown tag <{}>", tag));
      return;
    }
    XmlNode node;
    node.tag = std::string(tag);
    node.loc = at(file, n);
    node.version = version;
    for (auto a : n.attributes()) {
      // No value of a real scene comes near this (a long spectrum list is kilobytes); past it
      // the file is broken or hostile, and its name would be echoed by every message.
      constexpr size_t kMaxAttribute = size_t(1) << 24;
      if (std::strlen(a.value()) > kMaxAttribute) {
        diags_.error(Group::Invalid, at(file, n), a.name(),
                     fmt::format("attribute {} of <{}> is {} bytes long, more than the {} scenec reads", a.name(), tag,
                                 std::strlen(a.value()), kMaxAttribute));
        return;
      }
      node.attributes.emplace_back(a.name(), substitute(file, n, a.value()));
    }
    for (pugi::xml_node c : n.children()) element(file, c, node, version, depth + 1);
    parent.children.push_back(std::move(node));
  }

  void include(uint32_t file, const pugi::xml_node& n, XmlNode& parent, int depth) {
    std::string name = substitute(file, n, n.attribute("filename").value());
    SourceLoc l = at(file, n);
    if (name.empty()) {
      diags_.error(Group::Invalid, l, "include", "<include> needs a filename");
      return;
    }
    if (int(stack_.size()) >= o_.max_include_depth)
      diags_.fatal(Group::Io, l, fmt::format("<include> nesting deeper than {} files", o_.max_include_depth));
    // Relative to the including file's folder, then to the main file's (Mitsuba's resolver).
    fs::path p(name);
    std::error_code ec;
    if (p.is_relative()) {
      fs::path here = reference_folder(sm_.entry(file).path) / p;
      fs::path main = reference_folder(sm_.entry(0).path) / p;
      p = fs::exists(here, ec) || !fs::exists(main, ec) ? here : main;
    }
    if (!o_.reads.allows(p)) {
      diags_.error(Group::Io, l, name, o_.reads.refusal(name, p));
      return;
    }
    std::string canon = fs::weakly_canonical(p, ec).string();
    if (std::find(stack_.begin(), stack_.end(), canon) != stack_.end())
      diags_.fatal(Group::Io, l, fmt::format("<include> cycle: \"{}\" includes itself", name));
    LoadResult r = load_file(p.string());
    if (!r.buffer) {
      diags_.error(Group::Io, l, name, fmt::format("cannot read included file \"{}\": {}", name, r.error));
      return;
    }
    uint32_t id = sm_.add(p.string(), name, r.buffer, l);
    stack_.push_back(canon);
    load(id, parent, /*top=*/false);
    stack_.pop_back();
  }

  void collect_ids(const XmlNode& n, XmlScene& s) {
    for (auto& c : n.children) {
      if (c.tag == "alias") {
        aliases_.push_back(&c);
      } else if (c.tag != "ref")
        if (const std::string* id = c.attribute("id"); id && !id->empty()) {  // id="" names nothing
          auto [it, fresh] = s.ids.emplace(*id, &c);
          if (!fresh)
            diags_.report({Severity::Error, Group::Invalid, c.loc, *id, fmt::format("id \"{}\" is defined twice", *id),
                           {{it->second->loc, "first defined here"}}});
        }
      collect_ids(c, s);
    }
  }

  // <alias id="a" as="b"/>: "b" names what "a" names. References through an alias are
  // rewritten to the id itself, so that later stages see one name per object.
  void resolve_aliases(XmlNode& root, XmlScene& s) {
    std::map<std::string, std::string> to;
    for (const XmlNode* a : aliases_) {
      const std::string* id = a->attribute("id");
      const std::string* as = a->attribute("as");
      if (!id || !as) {
        diags_.error(Group::Invalid, a->loc, "alias", "<alias> needs id and as");
        continue;
      }
      auto it = s.ids.find(*id);
      if (it == s.ids.end()) {
        diags_.error(Group::Invalid, a->loc, *id, fmt::format("<alias id=\"{}\"> names nothing", *id));
        continue;
      }
      if (!s.ids.emplace(*as, it->second).second) {
        diags_.error(Group::Invalid, a->loc, *as, fmt::format("alias \"{}\" is already an id", *as));
        continue;
      }
      to[*as] = *id;
    }
    if (to.empty()) return;
    std::function<void(XmlNode&)> walk = [&](XmlNode& n) {
      for (auto& c : n.children) {
        if (c.tag == "ref")
          for (auto& [k, v] : c.attributes)
            if (k == "id" && to.count(v)) v = to[v];
        walk(c);
      }
    };
    walk(root);
  }

  void check_refs(const XmlNode& n, const XmlScene& s) {
    for (auto& c : n.children) {
      if (c.tag == "ref") {
        const std::string* id = c.attribute("id");
        if (!id) diags_.error(Group::Invalid, c.loc, "ref", "<ref> needs an id");
        else if (!s.ids.count(*id)) diags_.error(Group::Invalid, c.loc, *id, fmt::format("<ref id=\"{}\"> names nothing", *id));
      }
      check_refs(c, s);
    }
  }

  SourceManager& sm_;
  DiagnosticEngine& diags_;
  const XmlOptions& o_;
  std::map<std::string, std::string> params_;
  std::vector<std::string> stack_;
  std::vector<const XmlNode*> aliases_;
  std::vector<std::unique_ptr<pugi::xml_document>> docs_;
};

}  // namespace

const std::string* XmlNode::attribute(std::string_view name) const {
  for (auto& [k, v] : attributes)
    if (k == name) return &v;
  return nullptr;
}

std::unique_ptr<XmlScene> load_xml_scene(const std::string& path, SourceManager& sm, DiagnosticEngine& diags,
                                         const XmlOptions& opts) {
  LoadResult r = load_file(path, uint64_t(8) << 30, FileKind::Named);
  if (!r.buffer) {
    diags.error(Group::Io, {}, path, fmt::format("cannot read \"{}\": {}", path, r.error));
    return nullptr;
  }
  uint32_t id = sm.add(path, path, r.buffer);
  Loader l(sm, diags, opts);
  return l.run(id);
}

std::unique_ptr<XmlScene> load_xml_scene_text(std::string text, const std::string& name, SourceManager& sm,
                                              DiagnosticEngine& diags, const XmlOptions& opts) {
  uint32_t id = sm.add(name, name, make_string_buffer(std::move(text)));
  Loader l(sm, diags, opts);
  return l.run(id);
}

}  // namespace scenec::mitsuba
