// Tokens shared by the PBRT and LuxRender grammars: white space, `#` comments, numbers,
// brackets. The string rule is parameterized by its escape set, because pbrt-v4 and
// LuxRender accept different escapes. Only syntax lives here: no actions, no state.
#pragma once
#include <string_view>

#include <tao/pegtl.hpp>

namespace scenec::grammar {
namespace pg = tao::pegtl;

// White space as both renderers' tokenizers see it (CR so that CRLF files read as LF files).
struct blank : pg::one<' ', '\t', '\r', '\n', '\f', '\v'> {};
struct comment : pg::seq<pg::one<'#'>, pg::until<pg::eolf>> {};
struct skip : pg::star<pg::sor<pg::plus<blank>, comment>> {};

// A character that may continue a bare token: anything but a delimiter.
struct token_char : pg::not_one<' ', '\t', '\r', '\n', '\f', '\v', '[', ']', '"', '#'> {};
inline bool is_token_char(char c) {
  return !(c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '\f' || c == '\v' || c == '[' || c == ']' ||
           c == '"' || c == '#');
}

// Numbers in every form exporters write: 1, -0, +2, .5, 5., 1e-007, 4.371139183945161e-08.
struct sign : pg::one<'+', '-'> {};
struct digits : pg::plus<pg::digit> {};
struct fraction : pg::seq<pg::one<'.'>, pg::star<pg::digit>> {};
struct mantissa : pg::sor<pg::seq<digits, pg::opt<fraction>>, pg::seq<pg::one<'.'>, digits>> {};
struct malformed_exponent : pg::failure {};
struct exponent : pg::seq<pg::one<'e', 'E'>, pg::opt<sign>, pg::sor<digits, malformed_exponent>> {};
struct malformed_number : pg::failure {};
// A number must end at a delimiter: `1.2.3` or `12abc` is an error, not two tokens.
struct number : pg::seq<pg::opt<sign>, mantissa, pg::opt<exponent>,
                        pg::sor<pg::not_at<token_char>, malformed_number>> {};

struct array_open : pg::one<'['> {};
struct array_close : pg::one<']'> {};

// "..." with a parameterized escape rule; a newline before the closing quote is an error.
struct string_plain : pg::plus<pg::not_one<'"', '\\', '\n', '\r'>> {};
struct unterminated_string : pg::failure {};
struct string_close : pg::one<'"'> {};
template <class Escape>
struct quoted_string_body : pg::star<pg::sor<string_plain, Escape>> {};
template <class Escape>
struct quoted_string
    : pg::seq<pg::one<'"'>, quoted_string_body<Escape>, pg::sor<string_close, unterminated_string>> {};

// A directive keyword: a whole bare word (`AttributeBeginX` is not AttributeBegin) that
// `is_keyword` finds in a format's table; one scan, then the table lookup.
template <bool (*IsKeyword)(std::string_view)>
struct keyword_in_table {
  using rule_t = keyword_in_table;
  using subs_t = pg::empty_list;
  template <pg::apply_mode, pg::rewind_mode, template <typename...> class Action,
            template <typename...> class Control, class ParseInput, class... States>
  static bool match(ParseInput& in, States&&...) {
    const char* p = in.current();
    const char* q = p;
    const char* end = in.end();
    while (q < end && is_token_char(*q)) ++q;
    if (q == p || !IsKeyword(std::string_view(p, size_t(q - p)))) return false;
    in.bump_in_this_line(size_t(q - p));
    return true;
  }
};

// Error messages for the failure rules above (PEGTL's must_if control).
struct token_errors {
  template <class Rule>
  static constexpr const char* message = nullptr;
};
template <> inline constexpr const char* token_errors::message<malformed_exponent> =
    "malformed number: exponent without digits";
template <> inline constexpr const char* token_errors::message<malformed_number> =
    "malformed number";
template <> inline constexpr const char* token_errors::message<unterminated_string> =
    "unterminated string: a newline or the end of the file comes before the closing quote";

}  // namespace scenec::grammar
