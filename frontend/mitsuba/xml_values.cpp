#include "frontend/mitsuba/xml_values.hpp"

#include <cctype>
#include <cmath>
#include <limits>
#include <numbers>

#include <fmt/format.h>

#include "ir/number_format.hpp"

namespace scenec::mitsuba {
namespace {

// A numeric attribute of the node, or `def` when absent; reports a malformed one.
double number_attr(const XmlNode& n, const char* name, double def, DiagnosticEngine& diags, bool& ok) {
  const std::string* v = n.attribute(name);
  if (!v) return def;
  double d;
  std::string_view s(*v);
  while (!s.empty() && std::isspace(uint8_t(s.front()))) s.remove_prefix(1);
  while (!s.empty() && std::isspace(uint8_t(s.back()))) s.remove_suffix(1);
  if (!parse_double(s, d) || std::fabs(d) > double(std::numeric_limits<float>::max())) {
    diags.error(Group::Invalid, n.loc, name,
                fmt::format("<{}> attribute {}=\"{}\" is not a finite single-precision number", n.tag, name, *v));
    ok = false;
    return def;
  }
  return d;
}

// A 3-vector given as attributes x, y, z or as one `value`/named attribute "x, y, z".
std::optional<Vec3> vector_attr(const XmlNode& n, const char* list_name, double def, DiagnosticEngine& diags) {
  bool ok = true;
  if (const std::string* v = n.attribute(list_name)) {
    std::string bad;
    auto nums = parse_numbers(*v, &bad);
    if (!nums || (nums->size() != 3 && nums->size() != 1)) {
      diags.error(Group::Invalid, n.loc, list_name,
                  fmt::format("<{}> {}=\"{}\" is not one or three numbers", n.tag, list_name, *v));
      return std::nullopt;
    }
    if (nums->size() == 1) return Vec3((*nums)[0], (*nums)[0], (*nums)[0]);
    return Vec3((*nums)[0], (*nums)[1], (*nums)[2]);
  }
  Vec3 r(number_attr(n, "x", def, diags, ok), number_attr(n, "y", def, diags, ok), number_attr(n, "z", def, diags, ok));
  if (!ok) return std::nullopt;
  return r;
}

Mat4 rotation(const Vec3& axis, double degrees) {
  Mat4 m = Mat4::Identity();
  m.block<3, 3>(0, 0) = Eigen::AngleAxisd(degrees * std::numbers::pi / 180, axis.normalized()).toRotationMatrix();
  // Exact at multiples of 90 degrees (as for pbrt's Rotate): round-off below 1e-15 is noise.
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c)
      if (std::abs(m(r, c)) < 1e-15) m(r, c) = 0;
  return m;
}

}  // namespace

std::optional<std::vector<double>> parse_numbers(std::string_view text, std::string* bad) {
  auto v = parse_number_list(text, ",", bad);
  // Mitsuba reads single precision: a value beyond it would become infinite.
  if (v)
    for (double d : *v)
      if (std::fabs(d) > double(std::numeric_limits<float>::max())) {
        if (bad) *bad = fmt::format("{}", d);
        return std::nullopt;
      }
  return v;
}

std::optional<bool> parse_boolean(std::string_view text) {
  std::string s;
  for (char c : text) s += char(std::tolower(uint8_t(c)));
  if (s == "true") return true;
  if (s == "false") return false;
  return std::nullopt;
}

std::optional<Mat4> mitsuba_look_at(const Vec3& origin, const Vec3& target, const Vec3& up) {
  Vec3 d = target - origin;
  if (d.norm() == 0) return std::nullopt;
  Vec3 dir = d.normalized();
  Vec3 left = up.cross(dir);
  if (left.norm() == 0) return std::nullopt;
  left.normalize();
  return frame_matrix(left, dir.cross(left), dir, origin);
}

Mat4 compose_transform(const XmlNode& t, DiagnosticEngine& diags) {
  Mat4 m = Mat4::Identity();
  for (const XmlNode& c : t.children) {
    Mat4 step = Mat4::Identity();
    if (c.tag == "translate") {
      auto v = vector_attr(c, "value", 0, diags);
      if (!v) continue;
      step.block<3, 1>(0, 3) = *v;
    } else if (c.tag == "scale") {
      auto v = vector_attr(c, "value", 1, diags);
      if (!v) continue;
      step.diagonal().head<3>() = *v;
    } else if (c.tag == "rotate") {
      bool ok = true;
      double angle = number_attr(c, "angle", 0, diags, ok);
      auto axis = vector_attr(c, "value", 0, diags);
      if (!ok || !axis) continue;
      if (axis->norm() == 0) {
        diags.error(Group::Invalid, c.loc, "rotate", "<rotate> without an axis (x, y, z or value)");
        continue;
      }
      step = rotation(*axis, angle);
    } else if (c.tag == "matrix") {
      const std::string* v = c.attribute("value");
      auto nums = v ? parse_numbers(*v) : std::nullopt;
      if (!nums || (nums->size() != 16 && nums->size() != 9)) {
        diags.error(Group::Invalid, c.loc, "matrix", "<matrix value=...> needs 16 (or 9) numbers, row by row");
        continue;
      }
      int n = nums->size() == 16 ? 4 : 3;  // row-major (DESIGN.md §3)
      for (int r = 0; r < n; ++r)
        for (int k = 0; k < n; ++k) step(r, k) = (*nums)[size_t(r * n + k)];
    } else if (c.tag == "lookat" || c.tag == "lookAt") {
      auto vec = [&](const char* name, std::optional<Vec3> def) -> std::optional<Vec3> {
        const std::string* v = c.attribute(name);
        if (!v) {
          if (!def) diags.error(Group::Invalid, c.loc, name, fmt::format("<{}> needs {}=\"x, y, z\"", c.tag, name));
          return def;
        }
        auto nums = parse_numbers(*v);
        if (!nums || nums->size() != 3) {
          diags.error(Group::Invalid, c.loc, name, fmt::format("<{}> {}=\"{}\" is not three numbers", c.tag, name, *v));
          return std::nullopt;
        }
        return Vec3((*nums)[0], (*nums)[1], (*nums)[2]);
      };
      auto o = vec("origin", std::nullopt), tg = vec("target", std::nullopt), up = vec("up", Vec3(0, 1, 0));
      if (!o || !tg || !up) continue;
      auto l = mitsuba_look_at(*o, *tg, *up);
      if (!l) {
        diags.error(Group::Invalid, c.loc, "lookat", fmt::format("<{}>: up is parallel to the view direction, or origin == target", c.tag));
        continue;
      }
      step = *l;
    } else {
      diags.error(Group::Invalid, c.loc, c.tag, fmt::format("<{}> is not a transform operation", c.tag));
      continue;
    }
    m = step * m;  // each child left-multiplies
  }
  return m;
}

}  // namespace scenec::mitsuba
