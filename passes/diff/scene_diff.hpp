// Compares what a renderer would see of two scenes (`scenec diff`): shapes and
// emitters are matched between the scenes by where they are and how big they are (so a
// rectangle one format lowered to a mesh still meets its rectangle), then every quantity's
// largest difference is reported against a tolerance.
#pragma once
#include <string>
#include <vector>

#include "passes/diff/observables.hpp"

namespace scenec {

struct DiffOptions {
  // Relative: lengths are divided by the scenes' size (the diagonal of their bounds),
  // radiance, power and area by their magnitude; angles are in radians.
  double tolerance = 1e-4;
};

struct DiffRow {
  std::string quantity, unit;
  double error = 0, tolerance = 0;
  size_t compared = 0;  // how many pairs were compared
  std::string where;    // the item with the largest error
  bool ok() const { return error <= tolerance; }
};

struct DiffReport {
  std::vector<DiffRow> rows;
  std::vector<std::string> only_a, only_b;  // items with no counterpart
  std::vector<std::string> notes;           // what was not measured, and why
  double scene_size = 1;
  bool ok() const;
};

// `name_a` / `name_b` label items (e.g. "a.pbrt:12:1"); `where_a` formats an A location.
DiffReport diff_scenes(const SceneObservables& a, const SceneObservables& b, const DiffOptions& o,
                       const std::function<std::string(const SourceLoc&)>& where_a,
                       const std::function<std::string(const SourceLoc&)>& where_b);

std::string diff_table(const DiffReport& r);  // Markdown
std::string diff_json(const DiffReport& r);

}  // namespace scenec
