#include "passes/v3_mix_amount.hpp"

#include <algorithm>
#include <string>

namespace scenec {

void spectrum_mix_amount(Scene& s, uint32_t material) {
  Param* a = s.materials[material].params.find("amount");
  if (!a || a->type != ParamType::Texture || a->strings.empty()) return;
  const uint32_t ft = s.find_texture(a->strings[0]);
  if (ft == kNone || s.textures[ft].cls != Texture::Class::Float) return;
  // One wrapper per float texture; a name taken by another texture gets a number.
  auto is_wrapper = [&](uint32_t i) {
    const Param* q = s.textures[i].params.find("amount");
    return s.textures[i].type == "mix" && q && !q->strings.empty() && q->strings[0] == a->strings[0];
  };
  std::string name = a->strings[0] + "-spectrum";
  uint32_t wrapper = s.find_texture(name);
  for (int n = 2; wrapper != kNone && !is_wrapper(wrapper); ++n) wrapper = s.find_texture(name = a->strings[0] + "-spectrum-" + std::to_string(n));
  if (wrapper == kNone) {
    Texture t;
    t.type = "mix";
    t.cls = Texture::Class::Spectrum;
    t.name = name;
    t.loc = a->loc;
    t.carried = s.materials[material].carried;
    t.params.add(ParamList::make_texture("amount", a->strings[0], a->loc));
    t.params.add(ParamList::make_typed(ParamType::Rgb, "tex1", {0, 0, 0}, a->loc));
    t.params.add(ParamList::make_typed(ParamType::Rgb, "tex2", {1, 1, 1}, a->loc));
    s.textures.push_back(std::move(t));
    wrapper = uint32_t(s.textures.size() - 1);
    if (!s.textures[wrapper].carried) {
      auto it = std::find_if(s.order.begin(), s.order.end(), [&](const EntityRef& e) {
        return e.kind == EntityRef::Kind::Material && e.index == material;
      });
      s.order.insert(it, {EntityRef::Kind::Texture, wrapper});
    }
  }
  a->strings[0] = s.textures[wrapper].name;
}

}  // namespace scenec
