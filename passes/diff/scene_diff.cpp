#include "passes/diff/scene_diff.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>
#include <unordered_map>

#include <fmt/format.h>


namespace scenec {

namespace {

double angle(const Vec3& a, const Vec3& b) {
  if (a.isZero() && b.isZero()) return 0;
  if (a.isZero() || b.isZero()) return std::numbers::pi;
  return std::atan2(a.cross(b).norm(), a.dot(b));
}

double relative(double a, double b) {
  const double m = std::max(std::abs(a), std::abs(b));
  return m == 0 ? 0 : std::abs(a - b) / m;
}

// The largest error of one quantity, and where.
struct Tracker {
  DiffRow row;
  void add(double e, const std::string& where) {
    if (std::isnan(e)) e = INFINITY;  // NaN counts as the worst
    if (row.compared == 0 || e > row.error) row.error = e, row.where = where;
    ++row.compared;
  }
};

// Greedy matching of shapes by centroid and area, through a grid over centroids.
std::vector<long> match_shapes(const std::vector<ShapeObservables>& a, const std::vector<ShapeObservables>& b, double size,
                               double reach) {
  // Matched within about 2 % of the scenes' size, or a few float steps at the largest
  // coordinate (a small scene far from the origin): farther is another shape.
  const double cell = std::max({size * 2e-2, reach * 1e-6, 1e-300});
  auto key = [&](const Vec3& c) {
    return std::array<long long, 3>{(long long)std::floor(c.x() / cell), (long long)std::floor(c.y() / cell),
                                    (long long)std::floor(c.z() / cell)};
  };
  struct Hash {
    size_t operator()(const std::array<long long, 3>& k) const { return size_t(k[0] * 73856093LL ^ k[1] * 19349663LL ^ k[2] * 83492791LL); }
  };
  std::unordered_map<std::array<long long, 3>, std::vector<size_t>, Hash> grid;
  for (size_t j = 0; j < b.size(); ++j) grid[key(b[j].centroid)].push_back(j);
  std::vector<bool> used(b.size(), false);
  std::vector<long> m(a.size(), -1);
  for (size_t i = 0; i < a.size(); ++i) {
    const auto k = key(a[i].centroid);
    double best = INFINITY;
    long pick = -1;
    for (long long dx = -1; dx <= 1; ++dx)
      for (long long dy = -1; dy <= 1; ++dy)
        for (long long dz = -1; dz <= 1; ++dz) {
          auto it = grid.find({k[0] + dx, k[1] + dy, k[2] + dz});
          if (it == grid.end()) continue;
          for (size_t j : it->second) {
            if (used[j]) continue;
                    const double d = (a[i].centroid - b[j].centroid).norm() / size + relative(a[i].area, b[j].area);
            if (relative(a[i].area, b[j].area) < 0.05 && d < best) best = d, pick = long(j);
          }
        }
    if (pick >= 0) used[size_t(pick)] = true, m[i] = pick;
  }
  return m;
}

std::string shape_name(const ShapeObservables& s, const std::function<std::string(const SourceLoc&)>& where) {
  return fmt::format("{} {}", s.type, where(s.loc));
}

}  // namespace

bool DiffReport::ok() const {
  for (const DiffRow& r : rows)
    if (!r.ok()) return false;
  return only_a.empty() && only_b.empty();
}

DiffReport diff_scenes(const SceneObservables& a, const SceneObservables& b, const DiffOptions& o,
                       const std::function<std::string(const SourceLoc&)>& where_a,
                       const std::function<std::string(const SourceLoc&)>& where_b) {
  DiffReport r;
  const double tol = o.tolerance;
  // The scenes' size: the diagonal of every shape's bounds (and the camera), for lengths.
  Vec3 lo = Vec3::Constant(INFINITY), hi = Vec3::Constant(-INFINITY);
  for (const auto* s : {&a, &b}) {
    for (const ShapeObservables& sh : s->shapes) lo = lo.cwiseMin(sh.lo), hi = hi.cwiseMax(sh.hi);
    if (s->camera) lo = lo.cwiseMin(s->camera->position), hi = hi.cwiseMax(s->camera->position);
  }
  // Without shapes (their meshes missing, say) lengths are taken per the camera's distance
  // from the origin, at least 1.
  double reach = 1;
  for (const auto* s : {&a, &b})
    if (s->camera) reach = std::max(reach, s->camera->position.norm());
  const bool any_shape = !a.shapes.empty() || !b.shapes.empty();
  r.scene_size = any_shape && lo.x() <= hi.x() ? std::max((hi - lo).norm(), 1e-30) : reach;
  const double size = r.scene_size;
  std::map<std::string, Tracker> t;
  auto track = [&](const std::string& q, const std::string& unit, double tolerance) -> Tracker& {
    Tracker& k = t[q];
    k.row.quantity = q, k.row.unit = unit, k.row.tolerance = tolerance;
    return k;
  };

  // The camera.
  if (a.camera && b.camera) {
    const CameraObservables &ca = *a.camera, &cb = *b.camera;
    if (ca.type != cb.type) r.notes.push_back(fmt::format("camera: \"{}\" vs \"{}\"", ca.type, cb.type));
    // An orthographic camera's position is no observable (an off-center window is the same
    // view from a camera moved in its plane): its ray origins are compared instead.
    if (ca.type != "orthographic" || cb.type != "orthographic")
      track("camera position", "scene size", tol).add((ca.position - cb.position).norm() / size, "camera");
    if (ca.position_end || cb.position_end)
      track("camera position at shutter close", "scene size", tol)
          .add((ca.position_end.value_or(ca.position) - cb.position_end.value_or(cb.position)).norm() / size, "camera");
    track("film size", "pixels", 0).add(std::abs(ca.width - cb.width) + std::abs(ca.height - cb.height), "film");
    Tracker& rays = ca.type == "orthographic" ? track("camera ray origins", "scene size", tol) : track("camera ray angle", "radians", tol);
    if (ca.rays.size() == cb.rays.size())
      for (size_t i = 0; i < ca.rays.size(); ++i)
        rays.add(ca.type == "orthographic" ? (ca.rays[i] - cb.rays[i]).norm() / size : angle(ca.rays[i], cb.rays[i]),
                 fmt::format("pixel grid point ({}, {})", i % 9, i / 9));
  } else if (a.camera || b.camera) {
    (a.camera ? r.only_a : r.only_b).push_back("camera");
  }

  // Shapes, and their materials and emission.
  double far = 0;  // the largest coordinate: float precision there bounds what can agree
  for (const auto* s : {&a, &b})
    for (const ShapeObservables& sh : s->shapes) far = std::max({far, sh.lo.cwiseAbs().maxCoeff(), sh.hi.cwiseAbs().maxCoeff()});
  const std::vector<long> m = match_shapes(a.shapes, b.shapes, size, far);
  std::vector<bool> b_matched(b.shapes.size(), false);
  size_t material_class_mismatches = 0;
  for (size_t i = 0; i < a.shapes.size(); ++i) {
    const ShapeObservables& sa = a.shapes[i];
    if (m[i] < 0) {
      r.only_a.push_back(shape_name(sa, where_a));
      continue;
    }
    const ShapeObservables& sb = b.shapes[size_t(m[i])];
    b_matched[size_t(m[i])] = true;
    const std::string name = shape_name(sa, where_a) + " ~ " + shape_name(sb, where_b);
    // Tessellated surfaces (a sphere against a mesh) are compared by their tessellations.
    track("shape bounds", "scene size", tol).add(std::max((sa.lo - sb.lo).cwiseAbs().maxCoeff(), (sa.hi - sb.hi).cwiseAbs().maxCoeff()) / size, name);
    track("shape area", "relative", tol).add(relative(sa.area, sb.area), name);
    track("shape centroid", "scene size", tol).add((sa.centroid - sb.centroid).norm() / size, name);
    if (sa.centroid_end || sb.centroid_end)
      track("shape centroid at shutter close", "scene size", tol)
          .add((sa.centroid_end.value_or(sa.centroid) - sb.centroid_end.value_or(sb.centroid)).norm() / size, name);
    if (!sa.vertices.empty() && sa.vertices.size() == sb.vertices.size()) {
      // Vertex by vertex; where the order differs (a quad written from another corner), the
      // farthest any vertex is from its nearest counterpart, both ways, for small meshes.
      const auto& va = sa.vertices;
      const auto& vb = sb.vertices;
      double e = 0;
      for (size_t k = 0; k < va.size(); ++k) e = std::max(e, (va[k] - vb[k]).norm());
      if (e > tol * size && va.size() <= 4096) {
        auto nearest = [](const std::vector<Vec3>& from, const std::vector<Vec3>& to) {
          double worst = 0;
          for (const Vec3& p : from) {
            double best = INFINITY;
            for (const Vec3& q : to) best = std::min(best, (p - q).squaredNorm());
            worst = std::max(worst, best);
          }
          return std::sqrt(worst);
        };
        e = std::max(nearest(va, vb), nearest(vb, va));
      }
      track("mesh vertices", "scene size", tol).add(e / size, name);
    }
    if (sa.emits || sb.emits) {
      if (sa.emits != sb.emits) {
        (sa.emits ? r.only_a : r.only_b).push_back("emission of " + name);
      } else {
        track("emitting side", "radians", tol).add(angle(sa.emit_normal, sb.emit_normal), name);
        track("area light radiance", "relative", tol).add(relative(sa.radiance, sb.radiance), name);
        track("area light power", "relative", tol).add(relative(sa.power, sb.power), name);
      }
    }
    if (sa.material.type != sb.material.type) {
      ++material_class_mismatches;
      if (material_class_mismatches <= 20)
        r.notes.push_back(fmt::format("material of {}: \"{}\" vs \"{}\"", name, sa.material.type, sb.material.type));
      continue;
    }
    Tracker& mp = track("material parameters", "relative", tol);
    for (const auto& [pname, va] : sa.material.values)
      for (const auto& [qname, vb] : sb.material.values)
        if (pname == qname && va.size() == vb.size()) {
          double e = 0;
          for (size_t k = 0; k < va.size(); ++k) e = std::max(e, std::abs(va[k] - vb[k]) / std::max(1.0, std::abs(va[k])));
          mp.add(e, name + " " + pname);
        }
  }
  track("material class", "mismatches", 0).row.error = double(material_class_mismatches);
  t["material class"].row.compared = a.shapes.size();
  for (size_t j = 0; j < b.shapes.size(); ++j)
    if (!b_matched[j]) r.only_b.push_back(shape_name(b.shapes[j], where_b));

  // Emitters other than area lights: matched by kind, then by nearest placement.
  std::vector<bool> lb_used(b.lights.size(), false);
  for (const LightObservables& la : a.lights) {
    long pick = -1;
    double best = INFINITY;
    for (size_t j = 0; j < b.lights.size(); ++j) {
      const LightObservables& lb = b.lights[j];
      if (lb_used[j] || lb.kind != la.kind) continue;
      const double d = (la.position - lb.position).norm() / size + angle(la.direction, lb.direction) + angle(la.axes[2], lb.axes[2]);
      if (d < best) best = d, pick = long(j);
    }
    const std::string name = fmt::format("{} light {}", la.kind, where_a(la.loc));
    if (pick < 0) {
      r.only_a.push_back(name);
      continue;
    }
    lb_used[size_t(pick)] = true;
    const LightObservables& lb = b.lights[size_t(pick)];
    if (la.kind == "point" || la.kind == "spot" || la.kind == "goniometric" || la.kind == "projection")
      track("light position", "scene size", tol).add((la.position - lb.position).norm() / size, name);
    if (la.kind == "spot" || la.kind == "distant" || la.kind == "goniometric" || la.kind == "projection")
      track("light direction", "radians", tol).add(angle(la.direction, lb.direction), name);
    track("light strength", "relative", tol).add(relative(la.strength, lb.strength), name);
    if (la.kind == "infinite-map") {
      double e = 0;
      for (int k = 0; k < 3; ++k) e = std::max(e, angle(la.axes[size_t(k)], lb.axes[size_t(k)]));
      track("environment map orientation", "radians", tol).add(e, name);
    }
  }
  for (size_t j = 0; j < b.lights.size(); ++j)
    if (!lb_used[j]) r.only_b.push_back(fmt::format("{} light {}", b.lights[j].kind, where_b(b.lights[j].loc)));

  for (const std::string& s : a.skipped) r.notes.push_back("A: not measured: " + s);
  for (const std::string& s : b.skipped) r.notes.push_back("B: not measured: " + s);
  for (auto& [name, k] : t) r.rows.push_back(k.row);
  // The same note many times (every shape of a missing mesh folder) is one line with a count.
  std::vector<std::string> notes;
  std::map<std::string, size_t> seen;
  for (const std::string& n : r.notes)
    if (seen[n]++ == 0) notes.push_back(n);
  for (std::string& n : notes)
    if (seen[n] > 1) n += fmt::format(" ({} times)", seen[n]);
  r.notes = std::move(notes);
  return r;
}

std::string diff_table(const DiffReport& r) {
  std::string out = "| quantity | largest difference | unit | tolerance | compared | where | |\n|---|---|---|---|---|---|---|\n";
  for (const DiffRow& row : r.rows)
    out += fmt::format("| {} | {:.3g} | {} | {:.3g} | {} | {} | {} |\n", row.quantity, row.error, row.unit, row.tolerance, row.compared,
                       row.error > 0 ? row.where : "", row.ok() ? "ok" : "**over**");
  auto list = [&](const char* title, const std::vector<std::string>& v) {
    if (v.empty()) return;
    out += fmt::format("\n{} ({}):\n", title, v.size());
    for (size_t i = 0; i < v.size() && i < 50; ++i) out += "- " + v[i] + "\n";
    if (v.size() > 50) out += fmt::format("- ... and {} more\n", v.size() - 50);
  };
  list("Only in A", r.only_a);
  list("Only in B", r.only_b);
  list("Notes", r.notes);
  out += fmt::format("\nScene size {:.6g}; {}.\n", r.scene_size, r.ok() ? "the scenes agree within the tolerances" : "the scenes differ");
  return out;
}

std::string diff_json(const DiffReport& r) {
  auto str = [](const std::string& s) {
    std::string o = "\"";
    for (char c : s) {
      if (c == '"' || c == '\\') o += '\\', o += c;
      else if (static_cast<unsigned char>(c) < 0x20) o += fmt::format("\\u{:04x}", int(c));
      else o += c;
    }
    return o + "\"";
  };
  auto num = [](double v) { return std::isfinite(v) ? fmt::format("{}", v) : std::string("null"); };
  std::string out = fmt::format("{{\n  \"agree\": {},\n  \"scene_size\": {},\n  \"quantities\": [\n", r.ok() ? "true" : "false", num(r.scene_size));
  for (size_t i = 0; i < r.rows.size(); ++i) {
    const DiffRow& row = r.rows[i];
    out += fmt::format("    {{\"quantity\": {}, \"error\": {}, \"unit\": {}, \"tolerance\": {}, \"compared\": {}, \"where\": {}, \"ok\": {}}}{}\n",
                       str(row.quantity), num(row.error), str(row.unit), num(row.tolerance), row.compared, str(row.where),
                       row.ok() ? "true" : "false", i + 1 < r.rows.size() ? "," : "");
  }
  auto list = [&](const std::vector<std::string>& v) {
    std::string s = "[";
    for (size_t i = 0; i < v.size(); ++i) s += (i ? ", " : "") + str(v[i]);
    return s + "]";
  };
  out += fmt::format("  ],\n  \"only_in_a\": {},\n  \"only_in_b\": {},\n  \"notes\": {}\n}}\n", list(r.only_a), list(r.only_b), list(r.notes));
  return out;
}

}  // namespace scenec
