// Generates the benchmark scenes (deterministic, no randomness beyond a fixed LCG):
//   meshes  ~SIZE MB of pbrt-v3 inline triangle meshes, numbers printed as real exporters do
//           (%g, %.9g, Windows three-digit exponents), half the meshes on one line each;
//   blocks  N small blocks: AttributeBegin, Translate/Rotate/Scale, Material, Shape sphere;
//   objs    a Mitsuba 3 scene of ~SIZE MB of OBJ meshes, written next to it (OUT-N.obj):
//           the meshes a conversion from Mitsuba reads itself (only the largest
//           may be held at once).
//   names   pbrt-v4: N named materials, media and objects, each used by name (NamedMaterial,
//           MediumInterface, ObjectInstance): name lookups (bench/names.sh);
//   refs    Mitsuba 0.6: N mixturebsdfs, each referring to the one before by id.
// Usage: gen_scenes meshes OUT.pbrt [SIZE_MB=300] | gen_scenes blocks OUT.pbrt [N=100000]
//        | gen_scenes objs OUT.xml [SIZE_MB=100] | gen_scenes names OUT.pbrt [N] | gen_scenes refs OUT.xml [N]
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

namespace {

uint64_t state = 0x2545F4914F6CDD1DULL;
double uniform() {  // xorshift64*, fixed seed: the same file every run
  state ^= state >> 12;
  state ^= state << 25;
  state ^= state >> 27;
  return double((state * 0x2545F4914F6CDD1DULL) >> 11) * (1.0 / 9007199254740992.0);
}

// "%g", but with Windows printf's three-digit exponents ("1.5e-007"), as old exporters write.
int windows_g(char* buf, double v) {
  int n = std::snprintf(buf, 48, "%g", v);
  char* e = std::strchr(buf, 'e');
  if (e && std::strlen(e) == 4) {  // e-07 -> e-007
    std::memmove(e + 3, e + 2, 3);
    e[2] = '0';
    ++n;
  }
  return n;
}

void header(std::FILE* f) {
  std::fputs("LookAt 0 5 -20  0 0 0  0 1 0\nCamera \"perspective\" \"float fov\" [ 45 ]\n"
             "Film \"image\" \"integer xresolution\" [ 640 ] \"integer yresolution\" [ 480 ]\n"
             "Sampler \"halton\" \"integer pixelsamples\" [ 16 ]\nWorldBegin\n"
             "LightSource \"distant\" \"point from\" [ 0 10 0 ] \"point to\" [ 0 0 0 ]\n", f);
}

void meshes(std::FILE* f, double size_mb) {
  header(f);
  const uint64_t target = uint64_t(size_mb * 1e6);
  char buf[64];
  int mesh = 0;
  while (uint64_t(std::ftell(f)) < target) {
    const int grid = 60;  // (grid+1)^2 vertices, 2*grid^2 triangles
    const bool one_line = mesh % 2 == 0;
    const char* sep = one_line ? " " : "\n  ";
    double ox = uniform() * 100 - 50, oz = uniform() * 100 - 50;
    std::fprintf(f, "AttributeBegin\nMaterial \"matte\" \"rgb Kd\" [ %.3g %.3g %.3g ]\nShape \"trianglemesh\"%s",
                 uniform(), uniform(), uniform(), sep);
    std::fputs("\"integer indices\" [", f);
    for (int j = 0; j < grid; ++j)
      for (int i = 0; i < grid; ++i) {
        int a = j * (grid + 1) + i, b = a + 1, c = a + grid + 1, d = c + 1;
        std::fprintf(f, " %d %d %d %d %d %d", a, b, d, a, d, c);
        if (!one_line && i % 8 == 7) std::fputs("\n  ", f);
      }
    std::fprintf(f, " ]%s\"point P\" [", sep);
    for (int j = 0; j <= grid; ++j)
      for (int i = 0; i <= grid; ++i) {
        double x = ox + i * 0.1, z = oz + j * 0.1, y = 1e-7 * uniform() + 0.5 * std::sin(x) * std::cos(z);
        // Alternate the two styles real exporters use.
        if ((i + j) % 2) std::fprintf(f, " %.9g %.9g %.9g", x, y, z);
        else { std::fputc(' ', f); windows_g(buf, x); std::fputs(buf, f); std::fputc(' ', f); windows_g(buf, y);
               std::fputs(buf, f); std::fputc(' ', f); windows_g(buf, z); std::fputs(buf, f); }
        if (!one_line && i % 4 == 3) std::fputs("\n  ", f);
      }
    std::fprintf(f, " ]%s\"float uv\" [", sep);
    for (int j = 0; j <= grid; ++j)
      for (int i = 0; i <= grid; ++i) std::fprintf(f, " %g %g", double(i) / grid, double(j) / grid);
    std::fputs(" ]\nAttributeEnd\n", f);
    ++mesh;
  }
  std::fputs("WorldEnd\n", f);
}

void blocks(std::FILE* f, long n) {
  header(f);
  for (long k = 0; k < n; ++k) {
    std::fprintf(f,
                 "AttributeBegin\n  Translate %g %g %g\n  Rotate %g 0 1 0\n  Scale %g %g %g\n"
                 "  Material \"plastic\" \"rgb Kd\" [ %.3g %.3g %.3g ] \"float roughness\" [ %.3g ]\n"
                 "  Shape \"sphere\" \"float radius\" [ %g ]\nAttributeEnd\n",
                 uniform() * 200 - 100, uniform() * 10, uniform() * 200 - 100, uniform() * 360, 1 + uniform(),
                 1 + uniform(), 1 + uniform(), uniform(), uniform(), uniform(), uniform() * 0.3, 0.1 + uniform());
  }
  std::fputs("WorldEnd\n", f);
}

void objs(std::FILE* f, const std::string& out, double size_mb) {
  std::fputs("<scene version=\"3.0.0\">\n  <sensor type=\"perspective\"><float name=\"fov\" value=\"45\"/></sensor>\n", f);
  const std::string stem = out.substr(0, out.rfind('.'));
  const std::string base = stem.substr(stem.rfind('/') + 1);
  uint64_t written = 0;
  for (int mesh = 0; written < uint64_t(size_mb * 1e6); ++mesh) {
    const std::string name = stem + "-" + std::to_string(mesh) + ".obj";
    std::FILE* o = std::fopen(name.c_str(), "wb");
    if (!o) { std::perror(name.c_str()); std::exit(3); }
    const int grid = 150;
    const double ox = uniform() * 100 - 50, oz = uniform() * 100 - 50;
    for (int j = 0; j <= grid; ++j)
      for (int i = 0; i <= grid; ++i) {
        const double x = ox + i * 0.05, z = oz + j * 0.05;
        std::fprintf(o, "v %.7g %.7g %.7g\nvt %g %g\n", x, 0.5 * std::sin(x) * std::cos(z), z, double(i) / grid, double(j) / grid);
      }
    for (int j = 0; j < grid; ++j)
      for (int i = 0; i < grid; ++i) {
        const int a = j * (grid + 1) + i + 1, b = a + 1, c = a + grid + 1, d = c + 1;
        std::fprintf(o, "f %d/%d %d/%d %d/%d %d/%d\n", a, a, b, b, d, d, c, c);  // quads: the reader splits them
      }
    written += uint64_t(std::ftell(o));
    std::fclose(o);
    std::fprintf(f, "  <shape type=\"obj\"><string name=\"filename\" value=\"%s-%d.obj\"/></shape>\n", base.c_str(), mesh);
  }
  std::fputs("</scene>\n", f);
}

void names(std::FILE* f, long n) {
  std::fputs("WorldBegin\n", f);
  for (long i = 0; i < n; ++i) {
    std::fprintf(f, "MakeNamedMaterial \"m%ld\" \"string type\" \"diffuse\"\n", i);
    std::fprintf(f, "MakeNamedMedium \"v%ld\" \"string type\" \"homogeneous\"\n", i);
    std::fprintf(f, "ObjectBegin \"o%ld\"\nShape \"sphere\"\nObjectEnd\n", i);
  }
  for (long i = 0; i < n; ++i)
    std::fprintf(f, "AttributeBegin\nNamedMaterial \"m%ld\"\nMediumInterface \"v%ld\" \"\"\nTranslate %ld 0 0\n"
                    "ObjectInstance \"o%ld\"\nShape \"sphere\"\nAttributeEnd\n", i, i, i, i);
}

void refs(std::FILE* f, long n) {
  std::fputs("<scene version=\"0.6.0\">\n<bsdf type=\"diffuse\" id=\"b0\"/>\n", f);
  for (long i = 1; i < n; ++i)
    std::fprintf(f, "<bsdf type=\"mixturebsdf\" id=\"b%ld\"><string name=\"weights\" value=\"0.5, 0.5\"/>"
                    "<ref id=\"b%ld\"/><ref id=\"b0\"/></bsdf>\n", i, i - 1);
  std::fprintf(f, "<shape type=\"sphere\"><ref id=\"b%ld\"/></shape>\n</scene>\n", n - 1);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 3) {
    std::fprintf(stderr, "usage: gen_scenes meshes OUT [SIZE_MB] | gen_scenes blocks OUT [N] | gen_scenes objs OUT.xml [SIZE_MB]"
                         " | gen_scenes names OUT [N] | gen_scenes refs OUT.xml [N]\n");
    return 2;
  }
  std::FILE* f = std::fopen(argv[2], "wb");
  if (!f) { std::perror(argv[2]); return 3; }
  std::string kind = argv[1];
  if (kind == "meshes") meshes(f, argc > 3 ? std::atof(argv[3]) : 300);
  else if (kind == "blocks") blocks(f, argc > 3 ? std::atol(argv[3]) : 100000);
  else if (kind == "objs") objs(f, argv[2], argc > 3 ? std::atof(argv[3]) : 100);
  else if (kind == "names") names(f, argc > 3 ? std::atol(argv[3]) : 100000);
  else if (kind == "refs") refs(f, argc > 3 ? std::atol(argv[3]) : 100000);
  else { std::fprintf(stderr, "unknown kind %s\n", argv[1]); return 2; }
  std::fclose(f);
  return 0;
}
