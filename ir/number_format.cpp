#include "ir/number_format.hpp"

#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <limits>

namespace scenec {
namespace {

// from_chars does not accept a leading '+'; pbrt and real exporters write one.
std::string_view strip_plus(std::string_view t) {
  if (!t.empty() && t[0] == '+') t.remove_prefix(1);
  return t;
}

template <class T>
bool parse_fp(std::string_view text, T& out) {
  text = strip_plus(text);
  if (text.empty()) return false;
  auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), out, std::chars_format::general);
  // Underflow to a denormal or zero is fine (the value is still the nearest one):
  // from_chars reports result_out_of_range for both overflow and underflow.
  if (ec == std::errc::result_out_of_range) {
    double d = std::strtod(std::string(text).c_str(), nullptr);
    if (std::isinf(d) || std::fabs(d) > double(std::numeric_limits<T>::max())) return false;
    out = T(d);
    return ptr == text.data() + text.size();
  }
  // "nan", "inf" and "infinity" are numbers to from_chars, not to a renderer.
  return ec == std::errc() && ptr == text.data() + text.size() && std::isfinite(out);
}

}  // namespace

bool parse_float(std::string_view text, float& out) { return parse_fp(text, out); }
bool parse_double(std::string_view text, double& out) { return parse_fp(text, out); }

bool parse_int(std::string_view text, int32_t& out) {
  text = strip_plus(text);
  if (text.empty()) return false;
  auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), out);
  return ec == std::errc() && ptr == text.data() + text.size();
}

std::optional<std::vector<double>> parse_number_list(std::string_view text, std::string_view separators, std::string* bad) {
  auto sep = [&](char c) { return std::isspace(static_cast<unsigned char>(c)) || separators.find(c) != std::string_view::npos; };
  std::vector<double> out;
  size_t i = 0;
  while (i < text.size()) {
    while (i < text.size() && sep(text[i])) ++i;
    if (i == text.size()) break;
    size_t j = i;
    while (j < text.size() && !sep(text[j])) ++j;
    double v;
    if (!parse_double(text.substr(i, j - i), v)) {
      if (bad) *bad = std::string(text.substr(i, j - i));
      return std::nullopt;
    }
    out.push_back(v);
    i = j;
  }
  return out;
}

char* write_float(char* p, float v, int digits) {
  if (v == 0) v = 0;  // print -0 as 0: renderers treat them alike and diffs stay quiet
  if (digits > 0) return std::to_chars(p, p + 32, v, std::chars_format::general, digits).ptr;
  return std::to_chars(p, p + 32, v).ptr;
}

char* write_double(char* p, double v, int digits) {
  if (v == 0) v = 0;
  if (digits > 0) return std::to_chars(p, p + 32, v, std::chars_format::general, digits).ptr;
  return std::to_chars(p, p + 32, v).ptr;
}

void append_float(std::string& out, float v, int digits) {
  char buf[32];
  out.append(buf, write_float(buf, v, digits));
}

void append_double(std::string& out, double v, int digits) {
  char buf[32];
  out.append(buf, write_double(buf, v, digits));
}

}  // namespace scenec
