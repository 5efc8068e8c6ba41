#include "frontend/image/image_bounds.hpp"

#include "frontend/image/image_reader.hpp"

#include <fmt/format.h>

namespace scenec {

// A compressed image cannot hold more values than its bytes could possibly encode: deflate
// (PNG, EXR's ZIP) tops out near 1032:1, a flat JPEG at a few hundred pixels per byte, RLE
// (TGA, HDR) at 128 pixels per run. Beyond 4096 values per byte of file the header lies,
// and decoding would allocate gigabytes for a few bytes (fuzzing found a 25-byte one).
// Fuzzing builds (FUZZING_BUILD_MODE_UNSAFE_FOR_PRODUCTION, the macro libFuzzer projects
// share) allow 64 values per byte: zero-filling up to 4096 per byte of a 4 KB input was
// most of each image run's time (perf: 60%), and no decoding path needs images that large.
#ifdef FUZZING_BUILD_MODE_UNSAFE_FOR_PRODUCTION
constexpr double kValuesPerByte = 64.0, kValuesFree = double(1 << 16);
#else
constexpr double kValuesPerByte = 4096.0, kValuesFree = double(1 << 20);
#endif
double plausible_values(size_t file_bytes) { return kValuesPerByte * double(file_bytes) + kValuesFree; }
bool plausible_size(long long w, long long h, int c, size_t file_bytes, std::string& err) {
  const double values = double(w) * double(h) * double(c);
  if (values > plausible_values(file_bytes))
    return (err = fmt::format("claims {}x{} pixels, more than its {} bytes can hold", w, h, file_bytes), false);
  return true;
}

bool size_ok(long long w, long long h, int c, std::string& err) {
  if (w <= 0 || h <= 0 || c <= 0 || c > 4) return (err = fmt::format("has an invalid size {}x{}x{}", w, h, c), false);
  if (w > kMaxImagePixels / h)  // w * h could overflow (fuzzing found a PFM of 1e16 x 1e12)
    return (err = fmt::format("is {}x{} pixels, more than scenec decodes ({})", w, h, kMaxImagePixels), false);
  return true;
}

}  // namespace scenec
