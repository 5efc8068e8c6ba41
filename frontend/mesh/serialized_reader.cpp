#include "frontend/mesh/serialized_reader.hpp"

#include <zlib.h>

#include <algorithm>
#include <cstring>
#include <vector>

#include <fmt/format.h>

#include "ir/source_manager.hpp"

namespace scenec {
namespace {

template <class T>
T load_le(const char* p) {
  T v;
  std::memcpy(&v, p, sizeof(T));  // the format is little-endian, as this machine
  return v;
}

// Pulls exactly the bytes asked for out of a zlib stream.
class Inflater {
 public:
  Inflater(std::string_view in) {
    z_.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(in.data()));
    z_.avail_in = uInt(in.size());
    ok_ = inflateInit(&z_) == Z_OK;
  }
  ~Inflater() { inflateEnd(&z_); }
  bool read(void* dst, size_t n) {
    if (!ok_) return false;
    z_.next_out = static_cast<Bytef*>(dst);
    while (n > 0) {
      uInt chunk = uInt(std::min<size_t>(n, 1u << 30));
      z_.avail_out = chunk;
      int r = inflate(&z_, Z_SYNC_FLUSH);
      size_t got = chunk - z_.avail_out;
      n -= got;
      if (n > 0 && (r == Z_STREAM_END || (r != Z_OK && r != Z_BUF_ERROR) || got == 0)) return false;
    }
    return true;
  }

 private:
  z_stream z_{};
  bool ok_ = false;
};

// Reads n values of type T into dst, growing it as the data arrives: the counts come from
// the file, and 34 bytes claimed two billion vertices (fuzzing: 18 GB allocated, then
// std::bad_alloc). zlib expands at most about 1000:1, so memory stays bounded by the file.
template <class T>
bool read_values(Inflater& z, std::vector<T>& dst, size_t n) {
  constexpr size_t kStep = size_t(1) << 20;
  dst.clear();
  for (size_t done = 0; done < n;) {
    const size_t k = std::min(kStep, n - done);
    dst.resize(done + k);
    if (!z.read(dst.data() + done, k * sizeof(T))) return false;
    done += k;
  }
  return true;
}

}  // namespace

bool read_serialized_bytes(std::string_view b, int shape_index, PlyMesh& out, std::string& error) {
  auto fail = [&](std::string m) {
    error = std::move(m);
    return false;
  };
  if (b.size() < 4 || load_le<uint16_t>(b.data()) != 0x041C) return fail("not a Mitsuba .serialized file (no 0x041C header)");
  uint16_t version = load_le<uint16_t>(b.data() + 2);
  if (version != 3 && version != 4) return fail(fmt::format("unknown .serialized version {}", version));
  size_t offset = 0;
  if (shape_index > 0) {
    if (b.size() < 8) return fail("truncated file");
    uint32_t count = load_le<uint32_t>(b.data() + b.size() - 4);
    if (uint32_t(shape_index) >= count)
      return fail(fmt::format("shape_index {} is out of range (the file holds {} meshes)", shape_index, count));
    size_t entry = version == 4 ? 8 : 4;
    size_t at = b.size() - 4 - entry * (count - uint32_t(shape_index));
    if (at > b.size()) return fail("corrupt end-of-file dictionary");
    offset = version == 4 ? size_t(load_le<uint64_t>(b.data() + at)) : load_le<uint32_t>(b.data() + at);
    if (offset + 4 > b.size()) return fail("corrupt end-of-file dictionary");
  }
  Inflater z(b.substr(offset + 4));
  uint32_t flags;
  if (!z.read(&flags, 4)) return fail("corrupt compressed data");
  if (version == 4)
    for (char c = 1; c != 0;)
      if (!z.read(&c, 1)) return fail("corrupt compressed data");
  uint64_t nv, nf;
  if (!z.read(&nv, 8) || !z.read(&nf, 8)) return fail("corrupt compressed data");
  // The counts come from the file: refuse what cannot fit rather than allocate it.
  const uint64_t limit = uint64_t(1) << 31;
  if (nv >= limit || nf >= limit / 3) return fail(fmt::format("{} vertices / {} triangles is beyond the supported size", nv, nf));
  const bool dbl = flags & 0x2000;
  auto floats = [&](std::vector<float>& dst, size_t n) {
    if (!dbl) return read_values(z, dst, n);
    std::vector<double> tmp;
    if (!read_values(z, tmp, n)) return false;
    dst.resize(n);
    for (size_t i = 0; i < n; ++i) dst[i] = float(tmp[i]);
    return true;
  };
  if (!floats(out.P, nv * 3)) return fail("truncated vertex positions");
  if ((flags & 0x0001) && !floats(out.N, nv * 3)) return fail("truncated vertex normals");
  if ((flags & 0x0002) && !floats(out.uv, nv * 2)) return fail("truncated texture coordinates");
  std::vector<float> colors;
  if ((flags & 0x0008) && !floats(colors, nv * 3)) return fail("truncated vertex colors");
  if (flags & 0x0010) out.N.clear();  // face normals
  if (!read_values(z, out.indices, nf * 3)) return fail("truncated triangles");
  for (int32_t i : out.indices)
    if (i < 0 || uint64_t(i) >= nv) return fail(fmt::format("triangle index {} out of range ({} vertices)", i, nv));
  return true;
}

bool read_serialized(const std::string& path, int shape_index, PlyMesh& out, std::string& error) {
  LoadResult r = load_file(path);
  if (!r.buffer) {
    error = r.error;
    return false;
  }
  return read_serialized_bytes(r.buffer->text(), shape_index, out, error);
}

}  // namespace scenec
