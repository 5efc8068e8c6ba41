// The PBRT grammar, shared by pbrt-v3 and pbrt-v4 (and the pbrt-v2 directives real
// files still contain). A PBRT file is a stream of tokens: directive keywords, quoted
// strings, numbers, bare booleans and brackets. Which arguments a directive takes is the
// frontend's business (frontend/pbrt): the stream continues across `Include`, so a
// parameter list may even start in the including file after the included one ended
// (pbrt-v4-scenes' smoke-plume does this), which a per-file directive grammar could not say.
#pragma once
#include <algorithm>
#include <iterator>
#include <string_view>

#include "grammar/tokens.hpp"

namespace scenec::grammar::pbrt {
namespace pg = tao::pegtl;

// pbrt-v4 accepts \b \f \n \r \t \\ \' \" in strings (parser.cpp's tokenizer).
struct escape_code : pg::one<'b', 'f', 'n', 'r', 't', '\\', '\'', '"'> {};
struct bad_escape : pg::failure {};
struct escape : pg::seq<pg::one<'\\'>, pg::sor<escape_code, bad_escape>> {};
struct string : quoted_string<escape> {};

// Every directive keyword of pbrt-v3 and pbrt-v4, and the pbrt-v2 ones we read (sorted).
inline constexpr std::string_view kKeywords[] = {
    "Accelerator", "ActiveTransform", "AreaLightSource", "Attribute", "AttributeBegin",
    "AttributeEnd", "Camera", "ColorSpace", "ConcatTransform", "CoordSysTransform",
    "CoordinateSystem", "Film", "Identity", "Import", "Include", "Integrator", "LightSource",
    "LookAt", "MakeNamedMaterial", "MakeNamedMedium", "Material", "MediumInterface",
    "NamedMaterial", "ObjectBegin", "ObjectEnd", "ObjectInstance", "Option", "PixelFilter",
    "Renderer", "ReverseOrientation", "Rotate", "Sampler", "Scale", "Shape", "SurfaceIntegrator",
    "Texture", "Transform", "TransformBegin", "TransformEnd", "TransformTimes", "Translate",
    "VolumeIntegrator", "WorldBegin", "WorldEnd",
};
// Called for every bare word: the keywords are bucketed by length, so a word is compared
// with the one to five keywords of its length only.
inline bool is_keyword(std::string_view w) {
  struct Buckets {
    std::string_view by_len[20][6] = {};
    constexpr Buckets() {
      size_t n[20] = {};
      for (std::string_view k : kKeywords) by_len[k.size()][n[k.size()]++] = k;
    }
  };
  static constexpr Buckets b;
  if (w.size() >= 20) return false;
  for (std::string_view k : b.by_len[w.size()]) {
    if (k.empty()) return false;
    if (k[0] == w[0] && k == w) return true;
  }
  return false;
}

// A keyword is a whole bare word found in the table (grammar/tokens.hpp).
struct keyword : keyword_in_table<is_keyword> {};

template <class... Kw>
struct keywords : pg::seq<pg::sor<Kw...>, pg::not_at<token_char>> {};

// Bare words that are values: pbrt-v4 booleans and ActiveTransform's argument.
struct bare_bool : keywords<TAO_PEGTL_STRING("true"), TAO_PEGTL_STRING("false")> {};
struct active_target
    : keywords<TAO_PEGTL_STRING("StartTime"), TAO_PEGTL_STRING("EndTime"), TAO_PEGTL_STRING("All")> {};

// Any other bare word: an unknown directive (the frontend says which, with a hint).
struct unknown_word : pg::seq<pg::plus<token_char>> {};
struct stray_char : pg::any {};

struct token
    : pg::sor<string, number, array_open, array_close, keyword, bare_bool, active_target, unknown_word, stray_char> {};
struct file : pg::seq<skip, pg::star<token, skip>, pg::eof> {};

struct errors : token_errors {
  template <class Rule>
  static constexpr const char* message = token_errors::message<Rule>;
};
template <> inline constexpr const char* errors::message<bad_escape> =
    "unknown escape sequence in string (pbrt accepts \\b \\f \\n \\r \\t \\\\ \\' \\\")";

template <class Rule>
using control = pg::must_if<errors>::control<Rule>;

}  // namespace scenec::grammar::pbrt
