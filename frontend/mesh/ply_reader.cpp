#include "frontend/mesh/ply_reader.hpp"

#include <bit>
#include <charconv>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <fmt/format.h>

#include "ir/number_format.hpp"
#include "ir/source_manager.hpp"

namespace scenec {
namespace {

enum class Fmt { Ascii, Little, Big };
enum class Scalar { I8, U8, I16, U16, I32, U32, F32, F64 };

std::optional<Scalar> scalar_from(const std::string& t) {
  if (t == "char" || t == "int8") return Scalar::I8;
  if (t == "uchar" || t == "uint8") return Scalar::U8;
  if (t == "short" || t == "int16") return Scalar::I16;
  if (t == "ushort" || t == "uint16") return Scalar::U16;
  if (t == "int" || t == "int32") return Scalar::I32;
  if (t == "uint" || t == "uint32") return Scalar::U32;
  if (t == "float" || t == "float32") return Scalar::F32;
  if (t == "double" || t == "float64") return Scalar::F64;
  return std::nullopt;
}
size_t scalar_size(Scalar s) {
  switch (s) {
    case Scalar::I8: case Scalar::U8: return 1;
    case Scalar::I16: case Scalar::U16: return 2;
    case Scalar::I32: case Scalar::U32: case Scalar::F32: return 4;
    case Scalar::F64: return 8;
  }
  return 0;
}

struct Property {
  std::string name;
  Scalar type;
  bool list = false;
  Scalar count_type = Scalar::U8;
};
struct Element {
  std::string name;
  size_t count = 0;
  std::vector<Property> props;
};

// Reads one value of the body, in whichever encoding the file has.
class Body {
 public:
  Body(std::string_view b, Fmt f) : b_(b), f_(f) {}
  bool read(Scalar s, double& v) {
    if (f_ == Fmt::Ascii) {
      while (pos_ < b_.size() && std::isspace(uint8_t(b_[pos_]))) ++pos_;
      size_t e = pos_;
      while (e < b_.size() && !std::isspace(uint8_t(b_[e]))) ++e;
      if (e == pos_ || !parse_double(b_.substr(pos_, e - pos_), v)) return false;
      pos_ = e;
      return true;
    }
    size_t n = scalar_size(s);
    if (pos_ + n > b_.size()) return false;
    unsigned char raw[8];
    std::memcpy(raw, b_.data() + pos_, n);
    pos_ += n;
    if ((f_ == Fmt::Big) != (std::endian::native == std::endian::big))
      for (size_t i = 0; i < n / 2; ++i) std::swap(raw[i], raw[n - 1 - i]);
    switch (s) {
      case Scalar::I8: v = double(int8_t(raw[0])); break;
      case Scalar::U8: v = raw[0]; break;
      case Scalar::I16: { int16_t x; std::memcpy(&x, raw, 2); v = x; break; }
      case Scalar::U16: { uint16_t x; std::memcpy(&x, raw, 2); v = x; break; }
      case Scalar::I32: { int32_t x; std::memcpy(&x, raw, 4); v = x; break; }
      case Scalar::U32: { uint32_t x; std::memcpy(&x, raw, 4); v = x; break; }
      case Scalar::F32: { float x; std::memcpy(&x, raw, 4); v = x; break; }
      case Scalar::F64: { std::memcpy(&v, raw, 8); break; }
    }
    return true;
  }

 private:
  std::string_view b_;
  Fmt f_;
  size_t pos_ = 0;
};

// The header: format, elements and their properties; `body` is where the data start.
bool parse_header(std::string_view bytes, Fmt& fmt, std::vector<Element>& elements, size_t& body, std::string& error) {
  size_t end = bytes.find("end_header");
  if (bytes.substr(0, 3) != "ply" || end == std::string_view::npos) {
    error = "not a PLY file (no \"ply\" magic or no end_header)";
    return false;
  }
  body = bytes.find('\n', end);
  if (body == std::string_view::npos) { error = "truncated header"; return false; }
  ++body;
  std::istringstream hdr{std::string(bytes.substr(0, end))};
  std::string line;
  fmt = Fmt::Ascii;
  while (std::getline(hdr, line)) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    std::istringstream ls(line);
    std::string word;
    ls >> word;
    if (word == "format") {
      std::string f;
      ls >> f;
      if (f == "ascii") fmt = Fmt::Ascii;
      else if (f == "binary_little_endian") fmt = Fmt::Little;
      else if (f == "binary_big_endian") fmt = Fmt::Big;
      else { error = fmt::format("unknown PLY format \"{}\"", f); return false; }
    } else if (word == "element") {
      Element e;
      ls >> e.name >> e.count;
      if (!ls) { error = fmt::format("bad element line \"{}\"", line); return false; }
      elements.push_back(e);
    } else if (word == "property") {
      if (elements.empty()) { error = "property before any element"; return false; }
      Property p;
      std::string t;
      ls >> t;
      if (t == "list") {
        std::string ct, it;
        ls >> ct >> it >> p.name;
        auto c = scalar_from(ct), i = scalar_from(it);
        if (!c || !i) { error = fmt::format("bad list property \"{}\"", line); return false; }
        p.list = true;
        p.count_type = *c;
        p.type = *i;
      } else {
        auto sc = scalar_from(t);
        ls >> p.name;
        if (!sc) { error = fmt::format("unknown property type \"{}\"", t); return false; }
        p.type = *sc;
      }
      elements.back().props.push_back(p);
    }
  }
  return true;
}

// A file's header, from its first bytes (enough for any header): for the checks that read
// no body. `size` is the file's.
bool file_header(const std::string& path, uint64_t& size, Fmt& fmt, std::vector<Element>& elements, size_t& body,
                 std::string& error) {
  std::error_code ec;
  size = std::filesystem::file_size(path, ec);
  if (ec) return (error = ec.message(), false);
  std::ifstream in(path, std::ios::binary);
  std::string head(size_t(std::min<uint64_t>(size, 64 << 10)), '\0');
  in.read(head.data(), std::streamsize(head.size()));
  if (!in && !in.eof()) return (error = "cannot read", false);
  return parse_header(head, fmt, elements, body, error);
}

}  // namespace

bool read_ply_text(std::string_view bytes, PlyMesh& out, std::string& error) {
  Fmt fmt = Fmt::Ascii;
  std::vector<Element> elements;
  size_t body = 0;
  if (!parse_header(bytes, fmt, elements, body, error)) return false;
  Body in(bytes.substr(body), fmt);
  for (const Element& e : elements) {
    bool vertex = e.name == "vertex", face = e.name == "face";
    // Guard the reservation: a header can claim any count; the body must hold it.
    if (e.count > bytes.size()) { error = fmt::format("element {} claims {} items in a {}-byte file", e.name, e.count, bytes.size()); return false; }
    for (size_t k = 0; k < e.count; ++k) {
      double xyz[3] = {0, 0, 0}, n[3] = {0, 0, 0}, uv[2] = {0, 0};
      bool has_n = false, has_uv = false;
      for (const Property& p : e.props) {
        if (p.list) {
          double cnt;
          if (!in.read(p.count_type, cnt)) { error = fmt::format("truncated at {} {}", e.name, k); return false; }
          // Values read as double: a count or index out of int's range (a float property, a
          // 2.27e9 count) would be undefined behaviour to convert (fuzzing, UBSan).
          if (!(cnt >= 0 && cnt <= double(bytes.size()))) { error = fmt::format("{} {}: a list of {} values in a {}-byte file", e.name, k, cnt, bytes.size()); return false; }
          std::vector<int32_t> poly;
          for (size_t i = 0; i < size_t(cnt); ++i) {
            double v;
            if (!in.read(p.type, v)) { error = fmt::format("truncated at {} {}", e.name, k); return false; }
            if (!(v >= double(INT32_MIN) && v <= double(INT32_MAX))) { error = fmt::format("{} {}: list value {} is out of range", e.name, k, v); return false; }
            poly.push_back(int32_t(v));
          }
          if (face && (p.name == "vertex_indices" || p.name == "vertex_index") && poly.size() > 3) out.polygons = true;
          if (face && (p.name == "vertex_indices" || p.name == "vertex_index"))
            for (size_t i = 2; i < poly.size(); ++i)  // fan polygons into triangles
              out.indices.insert(out.indices.end(), {poly[0], poly[i - 1], poly[i]});
          continue;
        }
        double v;
        if (!in.read(p.type, v)) { error = fmt::format("truncated at {} {}", e.name, k); return false; }
        if (!vertex) continue;
        const std::string& nm = p.name;
        if (nm == "x") xyz[0] = v; else if (nm == "y") xyz[1] = v; else if (nm == "z") xyz[2] = v;
        else if (nm == "nx") n[0] = v, has_n = true; else if (nm == "ny") n[1] = v; else if (nm == "nz") n[2] = v;
        else if (nm == "u" || nm == "s" || nm == "texture_u" || nm == "texture_s") uv[0] = v, has_uv = true;
        else if (nm == "v" || nm == "t" || nm == "texture_v" || nm == "texture_t") uv[1] = v;
      }
      if (vertex) {
        out.P.insert(out.P.end(), {float(xyz[0]), float(xyz[1]), float(xyz[2])});
        if (has_n) out.N.insert(out.N.end(), {float(n[0]), float(n[1]), float(n[2])});
        if (has_uv) out.uv.insert(out.uv.end(), {float(uv[0]), float(uv[1])});
      }
    }
  }
  size_t nv = out.P.size() / 3;
  for (int32_t i : out.indices)
    if (i < 0 || size_t(i) >= nv) { error = fmt::format("face index {} out of range (the mesh has {} vertices)", i, nv); return false; }
  return true;
}

bool ply_has_polygons(const std::string& path, bool& polygons, std::string& error) {
  uint64_t size = 0;
  Fmt fmt = Fmt::Ascii;
  std::vector<Element> elements;
  size_t body = 0;
  std::string ignored;
  // A header the quick check cannot use: the body is read, which reports the file's fault.
  if (file_header(path, size, fmt, elements, body, ignored) && fmt != Fmt::Ascii) {
    // Triangles only: each face's list is a count and 3 indices, every other property fixed.
    uint64_t expect = body;
    bool sizable = true;
    for (const Element& e : elements) {
      uint64_t stride = 0;
      for (const Property& p : e.props) {
        if (p.list && e.name != "face") sizable = false;
        stride += p.list ? scalar_size(p.count_type) + 3 * scalar_size(p.type) : scalar_size(p.type);
      }
      expect += e.count * stride;
    }
    if (sizable && expect == size) return (polygons = false, true);
  }
  PlyMesh m;
  if (!read_ply(path, m, error)) return false;
  polygons = m.polygons;
  return true;
}

bool ply_has_normals(const std::string& path, bool& normals, std::string& error) {
  uint64_t size = 0;
  Fmt fmt = Fmt::Ascii;
  std::vector<Element> elements;
  size_t body = 0;
  if (!file_header(path, size, fmt, elements, body, error)) return false;
  normals = false;
  for (const Element& e : elements)
    if (e.name == "vertex")
      for (const Property& p : e.props) normals = normals || p.name == "nx";
  return true;
}

bool read_ply(const std::string& path, PlyMesh& out, std::string& error) {
  LoadResult r = load_file(path);
  if (!r.buffer) { error = r.error; return false; }
  return read_ply_text(r.buffer->text(), out, error);
}

}  // namespace scenec
