// Which format a file is in: from its name, else from its first bytes.
#pragma once
#include <optional>
#include <string>
#include <string_view>

namespace scenec {

enum class Format : uint8_t { PbrtV3, PbrtV4, Pbrt /* version to be detected */, Mitsuba06, Mitsuba3, Mitsuba, Lux };

std::optional<Format> format_from_name(std::string_view name);  // "pbrt-v4", "mitsuba-3", "lux", ...
std::string_view format_name(Format f);
// From the extension, then the content; nullopt when neither tells.
std::optional<Format> detect_format(const std::string& path);
// Why an input whose format could not be told cannot be read at all ("no such file", "is a
// directory", the system's reason), or "" when it can: what to say instead of "cannot tell
// the format".
std::string unreadable_input(const std::string& path);

}  // namespace scenec
