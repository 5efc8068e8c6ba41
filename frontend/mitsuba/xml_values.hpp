// Values of Mitsuba scene XML: numbers and number lists (commas
// or spaces), booleans, colors, spectra, and <transform> children composed in Mitsuba's
// order. Pure functions over the XML tree; errors are reported at the node.
#pragma once
#include <optional>
#include <string>
#include <vector>

#include "frontend/mitsuba/xml_tree.hpp"
#include "ir/transform.hpp"

namespace scenec::mitsuba {

// "1, 2 3" -> {1, 2, 3}; nullopt (with `bad` set to the offending text) on a non-number.
std::optional<std::vector<double>> parse_numbers(std::string_view text, std::string* bad = nullptr);
std::optional<bool> parse_boolean(std::string_view text);  // "true"/"false", any case

// Mitsuba's look_at (mitsuba3 Transform4f::look_at, Mitsuba 0.6 Transform::lookAt): the
// camera-to-world matrix with columns left, up, dir, origin — camera +x is image *left*.
std::optional<Mat4> mitsuba_look_at(const Vec3& origin, const Vec3& target, const Vec3& up);

// The matrix of a <transform> element: each child (translate, rotate, scale, matrix,
// lookat/lookAt) left-multiplies what came before, so document order is the order applied.
// Reports malformed children in `diags` and skips them.
Mat4 compose_transform(const XmlNode& transform, DiagnosticEngine& diags);

}  // namespace scenec::mitsuba
