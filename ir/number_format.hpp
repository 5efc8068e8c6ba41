// Numbers in and out, correctly rounded both ways (DESIGN.md §2): parsing with
// std::from_chars, printing the shortest text that reads back to the same value.
#pragma once
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace scenec {

// Accepts what real scene files contain: `1e-007`, `.5`, `5.`, `-0`, `+2`.
// Returns false when `text` is not entirely a number or overflows the type.
bool parse_float(std::string_view text, float& out);
bool parse_double(std::string_view text, double& out);
bool parse_int(std::string_view text, int32_t& out);

// A list of numbers separated by white space or any of `separators` (Mitsuba's "1, 2, 3"
// and mixturebsdf's "0.3; 0.7"); nullopt when a token is not a number (`bad` says which).
std::optional<std::vector<double>> parse_number_list(std::string_view text, std::string_view separators = ",",
                                                     std::string* bad = nullptr);

// Shortest round-trip text ("0.1", "1e-07", "3"). Writes at most 32 chars at `p`; returns the end.
// `digits` > 0 (--digits N, the speed/size end of the precision trade): at most that many
// significant digits, as printf's %.Ng; what reads back is then the value rounded to them.
char* write_float(char* p, float v, int digits = 0);
char* write_double(char* p, double v, int digits = 0);
void append_float(std::string& out, float v, int digits = 0);
void append_double(std::string& out, double v, int digits = 0);
// A double that a renderer reads as float: printed at float precision.
inline void append_as_float(std::string& out, double v, int digits = 0) { append_float(out, float(v), digits); }

}  // namespace scenec
