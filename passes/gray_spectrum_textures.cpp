#include "passes/gray_spectrum_textures.hpp"

#include <algorithm>

namespace scenec {

void split_gray_spectrum_textures(Scene& s, GrayAs as) {
  const size_t n = s.textures.size();
  for (size_t i = 0; i < n; ++i) {
    const std::string& type = s.textures[i].type;
    if (s.textures[i].cls != Texture::Class::Spectrum || (type != "fbm" && type != "windy" && type != "wrinkled")) continue;
    Texture pattern = s.textures[i];
    pattern.cls = Texture::Class::Float;
    pattern.name = s.textures[i].name + "-pattern";
    while (s.find_texture(pattern.name) != kNone) pattern.name += "-";
    Texture& t = s.textures[i];
    t.params = ParamList();
    if (as == GrayAs::Scale) {
      t.type = "scale";
      t.params.add(ParamList::make_typed(ParamType::Rgb, "tex", {1, 1, 1}, t.loc));
      t.params.add(ParamList::make_texture("scale", pattern.name, t.loc));
    } else {
      t.type = "mix";
      t.params.add(ParamList::make_typed(ParamType::Rgb, "tex1", {0, 0, 0}, t.loc));
      t.params.add(ParamList::make_typed(ParamType::Rgb, "tex2", {1, 1, 1}, t.loc));
      t.params.add(ParamList::make_texture("amount", pattern.name, t.loc));
    }
    const uint32_t at = uint32_t(s.textures.size());
    s.textures.push_back(std::move(pattern));
    // Printed just before its user; a texture carried into a window from an earlier one
    // (not in this window's order) was printed there, and so was its pattern.
    auto it = std::find_if(s.order.begin(), s.order.end(),
                           [&](const EntityRef& e) { return e.kind == EntityRef::Kind::Texture && e.index == i; });
    if (it != s.order.end()) s.order.insert(it, EntityRef{EntityRef::Kind::Texture, at});
  }
}

}  // namespace scenec
