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

}  // namespace

bool read_ply_text(std::string_view bytes, PlyMesh& out, std::string& error) {
  size_t end = bytes.find("end_header");
  if (bytes.substr(0, 3) != "ply" || end == std::string_view::npos) {
    error = "not a PLY file (no \"ply\" magic or no end_header)";
    return false;
  }
  size_t body = bytes.find('\n', end);
  if (body == std::string_view::npos) { error = "truncated header"; return false; }
  std::istringstream hdr{std::string(bytes.substr(0, end))};
  std::string line;
  Fmt fmt = Fmt::Ascii;
  std::vector<Element> elements;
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
        auto s = scalar_from(t);
        ls >> p.name;
        if (!s) { error = fmt::format("unknown property type \"{}\"", t); return false; }
        p.type = *s;
      }
      elements.back().props.push_back(p);
    }
  }
  Body in(bytes.substr(body + 1), fmt);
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
  std::error_code ec;
  const uint64_t size = std::filesystem::file_size(path, ec);
  if (ec) { error = ec.message(); return false; }
  {
    std::ifstream in(path, std::ios::binary);
    std::string head(size_t(std::min<uint64_t>(size, 64 << 10)), '\0');
    in.read(head.data(), std::streamsize(head.size()));
    const size_t end = head.find("end_header");
    const size_t body = end == std::string::npos ? end : head.find('\n', end);
    bool binary = false, sizable = body != std::string::npos;
    uint64_t expect = sizable ? body + 1 : 0;
    std::istringstream hdr(head.substr(0, sizable ? end : 0));
    std::string line, element;
    uint64_t count = 0, stride = 0;
    auto close_element = [&] { expect += count * stride; };
    while (sizable && std::getline(hdr, line)) {
      std::istringstream ls(line);
      std::string w;
      ls >> w;
      if (w == "format") {
        std::string f;
        ls >> f;
        binary = f != "ascii";
      } else if (w == "element") {
        close_element();
        ls >> element >> count;
        stride = 0;
      } else if (w == "property") {
        std::string t;
        ls >> t;
        if (t == "list") {
          std::string ct, it, name;
          ls >> ct >> it >> name;
          auto c = scalar_from(ct), i = scalar_from(it);
          // Triangles only: each face's list is a count and 3 indices.
          if (!c || !i || element != "face") { sizable = false; break; }
          stride += scalar_size(*c) + 3 * scalar_size(*i);
        } else if (auto s = scalar_from(t)) {
          stride += scalar_size(*s);
        } else {
          sizable = false;
        }
      }
    }
    close_element();
    if (binary && sizable && expect == size) { polygons = false; return true; }
  }
  PlyMesh m;
  if (!read_ply(path, m, error)) return false;
  polygons = m.polygons;
  return true;
}

bool ply_has_normals(const std::string& path, bool& normals, std::string& error) {
  std::ifstream in(path, std::ios::binary);
  if (!in) { error = "cannot open"; return false; }
  std::string line, element;
  normals = false;
  for (int lines = 0; std::getline(in, line) && lines < 10000; ++lines) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line == "end_header") return true;
    std::istringstream ls(line);
    std::string w, t, name;
    ls >> w;
    if (w == "element") ls >> element;
    if (w == "property" && element == "vertex") {
      ls >> t >> name;
      if (name == "nx") normals = true;
    }
  }
  error = "no end_header";
  return false;
}

bool read_ply(const std::string& path, PlyMesh& out, std::string& error) {
  LoadResult r = load_file(path);
  if (!r.buffer) { error = r.error; return false; }
  return read_ply_text(r.buffer->text(), out, error);
}

}  // namespace scenec
