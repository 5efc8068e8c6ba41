#include "passes/inline_spectrum_files.hpp"

#include <fmt/format.h>

#include <charconv>

#include "passes/plugin_walk.hpp"

namespace scenec {

bool parse_spectrum_file(const std::string& text, std::vector<float>& pairs, std::string& error) {
  pairs.clear();
  size_t i = 0;
  const size_t n = text.size();
  while (i < n) {
    const char c = text[i];
    if (c == '#') {
      while (i < n && text[i] != '\n') ++i;
      continue;
    }
    if (c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == ',') {
      ++i;
      continue;
    }
    size_t j = i;
    while (j < n && !std::isspace(static_cast<unsigned char>(text[j])) && text[j] != '#' && text[j] != ',') ++j;
    float v = 0;
    const char* b = text.data() + i + (text[i] == '+' ? 1 : 0);
    auto [end, ec] = std::from_chars(b, text.data() + j, v);
    if (ec != std::errc() || end != text.data() + j) {
      error = fmt::format("\"{}\" is not a number", text.substr(i, std::min<size_t>(j - i, 40)));
      return false;
    }
    pairs.push_back(v);
    i = j;
  }
  if (pairs.empty() || pairs.size() % 2 != 0) {
    error = fmt::format("{} numbers: not wavelength-value pairs", pairs.size());
    return false;
  }
  return true;
}

namespace {

// A spectrum string that names a file: pbrt-v4 first looks the name up among its named
// spectra, which have no extension and no folder.
bool names_a_file(const std::string& s) {
  return s.find('/') != std::string::npos || s.find('\\') != std::string::npos || s.find('.') != std::string::npos;
}

}  // namespace

void inline_spectrum_files(PassContext& ctx, const std::filesystem::path& input_dir, const ReadText& read) {
  for_each_plugin(ctx.scene, [&](PluginCategory, Plugin& p, const Material*) {
    for (Param& q : p.params.items()) {
      if (q.type != ParamType::Spectrum || q.strings.size() != 1 || !q.floats.empty() || !names_a_file(q.strings[0])) continue;
      const std::filesystem::path name(q.strings[0]);
      const std::string path = (name.is_absolute() ? name : input_dir / name).lexically_normal().string();
      std::string text, err;
      std::vector<float> pairs;
      if (!read(path, text, err) || !parse_spectrum_file(text, pairs, err)) {
        ctx.diags.warning(Group::Unsupported, q.loc, q.name,
                          fmt::format("spectrum file \"{}\" cannot be read ({}): its reference is kept, which only pbrt reads",
                                      q.strings[0], err));
        continue;
      }
      ctx.diags.note(Group::Assumption, q.loc, q.name,
                     fmt::format("spectrum file \"{}\" written as its {} sampled values", q.strings[0], pairs.size() / 2));
      q.floats = std::move(pairs);
      q.strings.clear();
    }
  });
}

}  // namespace scenec
