// The LuxRender 1.x grammar (.lxs scenes and the .lxm/.lxo/.lxv files they include). The
// token forms are PBRT's (grammar/tokens.hpp: blanks, comments, numbers, brackets); the
// directive keywords and the string escapes are LuxRender's own (its lexer, lux.l), kept
// apart from pbrt's so that neither format accepts the other's directives.
#pragma once
#include <algorithm>
#include <iterator>
#include <string_view>

#include "grammar/tokens.hpp"

namespace scenec::grammar::lux {
namespace pg = tao::pegtl;

// LuxRender's lexer reads \n \t \r \b \f \\ \' \" and octal escapes (\0 to \377).
struct octal_digit : pg::range<'0', '7'> {};
struct octal_escape : pg::seq<octal_digit, pg::opt<octal_digit>, pg::opt<octal_digit>> {};
struct escape_code : pg::one<'n', 't', 'r', 'b', 'f', '\\', '\'', '"'> {};
struct bad_escape : pg::failure {};
struct escape : pg::seq<pg::one<'\\'>, pg::sor<escape_code, octal_escape, bad_escape>> {};
struct string : quoted_string<escape> {};

// Every directive keyword of LuxRender 1.x's lexer (sorted).
inline constexpr std::string_view kKeywords[] = {
    "Accelerator", "AreaLightSource", "AttributeBegin", "AttributeEnd", "Camera", "ConcatTransform",
    "CoordSysTransform", "CoordinateSystem", "Exterior", "Film", "Identity", "Include", "Interior",
    "LightGroup", "LightSource", "LookAt", "MakeNamedMaterial", "MakeNamedVolume", "Material",
    "MotionBegin", "MotionEnd", "MotionInstance", "NamedMaterial", "ObjectBegin", "ObjectEnd",
    "ObjectInstance", "PixelFilter", "PortalInstance", "PortalShape", "Renderer", "ReverseOrientation",
    "Rotate", "Sampler", "Scale", "SearchPath", "Shape", "SurfaceIntegrator", "Texture", "Transform",
    "TransformBegin", "TransformEnd", "Translate", "Volume", "VolumeIntegrator", "WorldBegin", "WorldEnd",
};
static_assert(std::is_sorted(std::begin(kKeywords), std::end(kKeywords)));
inline bool is_keyword(std::string_view w) {
  size_t lo = 0, hi = std::size(kKeywords);
  while (lo < hi) {  // binary search: the table is sorted
    size_t mid = (lo + hi) / 2;
    if (kKeywords[mid] < w) lo = mid + 1;
    else hi = mid;
  }
  return lo < std::size(kKeywords) && kKeywords[lo] == w;
}

// A keyword is a whole bare word found in the table.
struct keyword : keyword_in_table<is_keyword> {};

// Bare booleans (LuxRender's lexer takes true/false unquoted as well as quoted).
struct bare_bool : pg::seq<pg::sor<TAO_PEGTL_STRING("true"), TAO_PEGTL_STRING("false")>, pg::not_at<token_char>> {};
// Any other bare word: an unknown directive (the frontend says which).
struct unknown_word : pg::seq<pg::plus<token_char>> {};
struct stray_char : pg::any {};

struct token : pg::sor<string, number, array_open, array_close, keyword, bare_bool, unknown_word, stray_char> {};
struct file : pg::seq<skip, pg::star<token, skip>, pg::eof> {};

struct errors : token_errors {
  template <class Rule>
  static constexpr const char* message = token_errors::message<Rule>;
};
template <> inline constexpr const char* errors::message<bad_escape> =
    "unknown escape sequence in string (LuxRender accepts \\n \\t \\r \\b \\f \\\\ \\' \\\" and octal \\0 to \\377)";

template <class Rule>
using control = pg::must_if<errors>::control<Rule>;

}  // namespace scenec::grammar::lux
