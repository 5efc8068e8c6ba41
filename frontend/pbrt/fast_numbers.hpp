// The fast path for what big scenes are made of: long arrays of numbers inside the
// brackets of a numeric parameter (and the numbers of transform directives). Instead of one grammar match and one action per number,
// this rule converts a whole run of plain numbers with std::from_chars in one pass,
// straight into the parameter's array. It accepts a subset of what grammar::number
// accepts and stops (leaving the rest to the grammar, which then reports any error with
// its location) at anything else: a comment, a '+', a malformed or out-of-range number.
#pragma once
#include <charconv>
#include <cmath>
#include <limits>
#include <type_traits>
#include <cstdint>
#include <vector>

#include <tao/pegtl.hpp>

namespace scenec::pbrt {

inline bool is_blank(char c) { return c == ' ' || c == '\n' || c == '\t' || c == '\r'; }
inline bool ends_number(const char* p, const char* end) {
  return p == end || is_blank(*p) || *p == ']';
}

template <class Sink>
struct fast_number_run {
  using rule_t = fast_number_run;
  using subs_t = tao::pegtl::empty_list;

  template <tao::pegtl::apply_mode, tao::pegtl::rewind_mode, template <typename...> class Action,
            template <typename...> class Control, class ParseInput, class Ctx>
  static bool match(ParseInput& in, Ctx& ctx) {
    const char* p = in.current();
    const char* const end = in.end();
    const char* const start = p;
    const char* good = p;  // the end of the last number taken (blanks after it stay for `skip`)
    size_t room = 0;
    if (auto* f = ctx.p.float_sink()) run(p, end, good, *f);
    else if (auto* i = ctx.p.int_sink()) run(p, end, good, *i);
    else if (auto* d = ctx.p.positional_sink(room)) {
      run(p, end, good, *d, room);
      if (good != start) {
        in.bump_in_this_line(size_t(good - start));
        ctx.p.positional_numbers_added();
        return true;
      }
    }
    if (good == start) return false;
    in.bump_in_this_line(size_t(good - start));  // lazy tracking: positions are computed on demand
    return true;
  }

 private:
  template <class T>
  static void run(const char* p, const char* end, const char*& good, std::vector<T>& out, size_t room = SIZE_MAX) {
    for (; room > 0; --room) {
      while (p < end && is_blank(*p)) ++p;
      if (p == end) return;
      char c = *p;
      // from_chars would also take "inf"/"nan"; the grammar does not: only digits, '-', '.'.
      if (!((c >= '0' && c <= '9') || c == '-' || c == '.')) return;
      T v;
      auto [q, ec] = std::from_chars(p, end, v);
      if (ec != std::errc() || !ends_number(q, end)) return;
      // Transforms beyond single precision: the slow path reports them.
      if constexpr (std::is_same_v<T, double>)
        if (std::fabs(v) > double(std::numeric_limits<float>::max())) return;
      out.push_back(v);
      p = q;
      good = q;
    }
  }
};

}  // namespace scenec::pbrt
