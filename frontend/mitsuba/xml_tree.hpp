// The first stage of the Mitsuba frontend: the scene XML read with pugixml and
// expanded into one tree, as Mitsuba's own loader sees it before it builds plugins:
// <include> spliced in (relative to the including file; cycles and depth checked),
// <default> and -D parameters applied to `$name` in attribute values, ids collected
// (duplicates are errors) and <ref>s checked, unknown tags rejected, and the version of
// each file (0.x: camelCase, 2/3: snake_case) recorded. Every node keeps its location.
// Lowering this tree into the IR is the next stage (not written yet).
#pragma once
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "ir/diagnostics.hpp"
#include "ir/read_policy.hpp"
#include "ir/source_manager.hpp"

namespace scenec::mitsuba {

struct Version {
  int major = 0, minor = 0, patch = 0;
  bool is_v3_family() const { return major >= 2; }  // 2.x and 3.x share snake_case names
};

struct XmlNode {
  std::string tag;  // as written ("lookAt" and "lookat" both occur)
  std::vector<std::pair<std::string, std::string>> attributes;  // after $substitution
  std::vector<XmlNode> children;
  SourceLoc loc;
  Version version;  // of the file the node comes from

  const std::string* attribute(std::string_view name) const;
};

struct XmlScene {
  XmlNode root;  // the <scene> element, includes spliced in
  Version version;
  std::map<std::string, const XmlNode*> ids;  // id -> node (pointers into `root`)
};

struct XmlOptions {
  std::map<std::string, std::string> defines;  // -D name=value, which beat <default>
  int max_include_depth = 32;
  ReadPolicy reads;  // where <include> may read (the driver: the input's folder tree)
};

// nullptr when an error made the scene unusable (reported in `diags`).
std::unique_ptr<XmlScene> load_xml_scene(const std::string& path, SourceManager& sm, DiagnosticEngine& diags,
                                         const XmlOptions& opts = {});
std::unique_ptr<XmlScene> load_xml_scene_text(std::string text, const std::string& name, SourceManager& sm,
                                              DiagnosticEngine& diags, const XmlOptions& opts = {});

}  // namespace scenec::mitsuba
