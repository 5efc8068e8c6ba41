#include "frontend/format_detect.hpp"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>

#include "ir/source_manager.hpp"

namespace scenec {
namespace {

bool ends_with(std::string_view s, std::string_view suffix) {
  if (s.size() < suffix.size()) return false;
  for (size_t i = 0; i < suffix.size(); ++i)
    if (std::tolower(uint8_t(s[s.size() - suffix.size() + i])) != suffix[i]) return false;
  return true;
}

}  // namespace

std::optional<Format> format_from_name(std::string_view n) {
  if (n == "pbrt") return Format::Pbrt;
  if (n == "pbrt-v3") return Format::PbrtV3;
  if (n == "pbrt-v4") return Format::PbrtV4;
  if (n == "mitsuba") return Format::Mitsuba;
  if (n == "mitsuba-0.6") return Format::Mitsuba06;
  if (n == "mitsuba-3") return Format::Mitsuba3;
  if (n == "lux") return Format::Lux;
  return std::nullopt;
}

std::string_view format_name(Format f) {
  switch (f) {
    case Format::Pbrt: return "pbrt";
    case Format::PbrtV3: return "pbrt-v3";
    case Format::PbrtV4: return "pbrt-v4";
    case Format::Mitsuba: return "mitsuba";
    case Format::Mitsuba06: return "mitsuba-0.6";
    case Format::Mitsuba3: return "mitsuba-3";
    case Format::Lux: return "lux";
  }
  return "?";
}

std::string unreadable_input(const std::string& path) {
  std::error_code ec;  // (an unreadable folder on the way is an error code, not an exception)
  if (!std::filesystem::exists(path, ec)) return ec ? ec.message() : "no such file";
  if (std::filesystem::is_directory(path, ec)) return "is a directory";
  return "";
}

std::optional<Format> detect_format(const std::string& path) {
  if (ends_with(path, ".pbrt") || ends_with(path, ".pbrt.gz") || ends_with(path, ".pbrtv4")) return Format::Pbrt;
  if (ends_with(path, ".xml")) return Format::Mitsuba;
  if (ends_with(path, ".lxs") || ends_with(path, ".lxo") || ends_with(path, ".lxm")) return Format::Lux;
  // No telling extension (Bitterli's `lux_teapot`): look at the first word.
  std::string head(4096, '\0');
  std::error_code ec;
  if (std::filesystem::exists(path, ec) && !std::filesystem::is_regular_file(path, ec)) {
    // A piped input (`<(...)`): through load_file, which reads it once and keeps it for the parse.
    LoadResult r = load_file(path, uint64_t(8) << 30, FileKind::Named);
    if (!r.buffer) return std::nullopt;
    head = std::string(r.buffer->text().substr(0, 4096));
  } else {
    std::ifstream in(path, std::ios::binary);
    in.read(head.data(), std::streamsize(head.size()));
    head.resize(size_t(in.gcount()));
  }
  if (head.size() >= 2 && uint8_t(head[0]) == 0x1f && uint8_t(head[1]) == 0x8b) return Format::Pbrt;
  size_t i = 0;
  while (i < head.size()) {
    while (i < head.size() && std::isspace(uint8_t(head[i]))) ++i;
    if (i < head.size() && head[i] == '#') {
      while (i < head.size() && head[i] != '\n') ++i;
      continue;
    }
    break;
  }
  std::string_view rest = std::string_view(head).substr(i);
  if (rest.rfind("<?xml", 0) == 0 || rest.rfind("<scene", 0) == 0) return Format::Mitsuba;
  for (std::string_view kw : {"LookAt", "Camera", "Film", "Sampler", "Integrator", "WorldBegin", "Transform", "Scale",
                              "Translate", "Rotate", "PixelFilter", "Shape", "AttributeBegin", "Include", "Material",
                              "Texture", "LightSource", "MakeNamedMaterial", "ConcatTransform", "ColorSpace", "Option"})
    if (rest.rfind(kw, 0) == 0) return Format::Pbrt;
  for (std::string_view kw : {"Renderer", "SurfaceIntegrator", "VolumeIntegrator"})
    if (rest.rfind(kw, 0) == 0) return Format::Pbrt;  // pbrt-v2 and LuxRender share these; pbrt for now
  return std::nullopt;
}

}  // namespace scenec
