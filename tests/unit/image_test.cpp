// Image files: every format we write reads back to the same values, 8-bit
// files keep their code values (sRGB stays sRGB), float files stay linear, the format is
// taken from the bytes, and broken files are errors, never crashes.
#include <doctest/doctest.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>

#include <fmt/format.h>
#include <jpeglib.h>
#include <stb/stb_image.h>
#include <unistd.h>

#include "backend/image/image_writer.hpp"
#include "frontend/image/image_reader.hpp"

using namespace scenec;
namespace fs = std::filesystem;

namespace {

Image pattern(int w, int h, int c, Image::Encoding e, Image::Precision p) {
  Image im;
  im.width = w;
  im.height = h;
  im.channels = c;
  im.encoding = e;
  im.precision = p;
  im.pixels.resize(size_t(w * h * c));
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      for (int k = 0; k < c; ++k) {
        // Distinct per pixel and channel; 8-bit images get exact code values.
        const int code = (x * 37 + y * 11 + k * 71) % 256;
        im.at(x, y, k) = e == Image::Encoding::Srgb ? float(code) / 255.f : 0.001f + float(code) * 0.37f * float(y + 1);
      }
  return im;
}

double max_difference(const Image& a, const Image& b) {
  double m = 0;
  for (size_t i = 0; i < a.pixels.size(); ++i) m = std::max(m, double(std::abs(a.pixels[i] - b.pixels[i])));
  return m;
}

}  // namespace

TEST_CASE("8-bit formats keep their code values, channels and orientation") {
  for (ImageFormat f : {ImageFormat::Png, ImageFormat::Tga, ImageFormat::Bmp})
    for (int c : {1, 3, 4}) {
      if (f == ImageFormat::Bmp && c != 3) continue;  // stb writes BMP as RGB(A) only
      CAPTURE(image_format_name(f));
      CAPTURE(c);
      const Image in = pattern(7, 5, c, Image::Encoding::Srgb, Image::Precision::U8);
      std::string bytes, err;
      REQUIRE_MESSAGE(encode_image(in, f, bytes, err), err);
      Image out;
      ImageFormat seen;
      REQUIRE_MESSAGE(decode_image(bytes, "mem", out, err, &seen), err);
      CHECK(seen == f);
      CHECK(out.width == 7);
      CHECK(out.height == 5);
      CHECK(out.channels == c);
      CHECK(out.encoding == Image::Encoding::Srgb);
      CHECK(out.precision == Image::Precision::U8);
      CHECK(max_difference(in, out) == 0);
    }
}

TEST_CASE("a truncated or corrupt JPEG is an error, not an image with made-up pixels") {
  // libjpeg-turbo goes on past such data (grey, or zeros) with a warning; we refuse it. Stray
  // bytes before a marker only warn as well, and lose no pixel: those still read.
  const Image in = pattern(64, 48, 3, Image::Encoding::Srgb, Image::Precision::U8);
  std::string bytes, err;
  REQUIRE(encode_image(in, ImageFormat::Jpeg, bytes, err));
  Image whole, out;
  REQUIRE_MESSAGE(decode_image(bytes, "whole.jpg", whole, err), err);
  for (size_t cut : {size_t(2), size_t(100), bytes.size() / 2}) {
    CAPTURE(cut);
    CHECK_FALSE(decode_image(std::string_view(bytes).substr(0, bytes.size() - cut), "cut.jpg", out, err));
    CHECK_MESSAGE(err.find("cut.jpg is not a readable JPEG file (") == 0, err);
  }
  std::string stray = bytes;
  stray.insert(stray.size() - 2, "junk");  // before the end-of-image marker
  REQUIRE_MESSAGE(decode_image(stray, "stray.jpg", out, err), err);
  CHECK(out.pixels == whole.pixels);
  // A Huffman table libjpeg finds bogus (Debian's stb shifted its bit buffer past 31 on this
  // file: UBSan, found by fuzzing).
  std::ifstream f(SCENEC_SOURCE_DIR "/tests/fuzz/regressions/image/jpeg-corrupt-huffman-shift-32.jpg", std::ios::binary);
  const std::string corrupt((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
  REQUIRE(corrupt.size() > 1000);
  CHECK_FALSE(decode_image(corrupt, "corrupt.jpg", out, err));
  CHECK_MESSAGE(err.find("Huffman") != std::string::npos, err);
}

TEST_CASE("a CMYK JPEG reads as RGB, as stb_image read it") {
  // Written with libjpeg as CMYK; libjpeg-turbo decodes it to CMYK only, and we make RGB.
  const int w = 24, h = 16;
  std::vector<unsigned char> cmyk(size_t(w) * h * 4);
  for (size_t i = 0; i < cmyk.size(); ++i) cmyk[i] = (unsigned char)((i * 37 + (i / 4) * 11) % 256);
  jpeg_compress_struct cinfo;
  jpeg_error_mgr jerr;
  cinfo.err = jpeg_std_error(&jerr);
  jpeg_create_compress(&cinfo);
  unsigned char* mem = nullptr;
  unsigned long size = 0;
  jpeg_mem_dest(&cinfo, &mem, &size);
  cinfo.image_width = w;
  cinfo.image_height = h;
  cinfo.input_components = 4;
  cinfo.in_color_space = JCS_CMYK;
  jpeg_set_defaults(&cinfo);
  jpeg_set_quality(&cinfo, 95, TRUE);
  jpeg_start_compress(&cinfo, TRUE);
  for (int y = 0; y < h; ++y) {
    JSAMPROW row = cmyk.data() + size_t(y) * w * 4;
    jpeg_write_scanlines(&cinfo, &row, 1);
  }
  jpeg_finish_compress(&cinfo);
  jpeg_destroy_compress(&cinfo);
  const std::string bytes(reinterpret_cast<const char*>(mem), size);
  free(mem);
  Image out;
  std::string err;
  REQUIRE_MESSAGE(decode_image(bytes, "cmyk.jpg", out, err), err);
  REQUIRE(out.channels == 3);
  int sw = 0, sh = 0, sc = 0;
  unsigned char* px = stbi_load_from_memory(reinterpret_cast<const stbi_uc*>(bytes.data()), int(bytes.size()), &sw, &sh, &sc, 3);
  REQUIRE(px);
  REQUIRE(sw == w);
  double worst = 0;
  for (size_t i = 0; i < size_t(w) * h * 3; ++i) worst = std::max(worst, std::abs(double(px[i]) - out.pixels[i] * 255.0));
  stbi_image_free(px);
  CHECK(worst <= 4);  // the two decoders' IDCTs differ by a few code values
}

TEST_CASE("JPEG is lossy but keeps size, encoding and the picture") {
  const Image in = pattern(16, 16, 3, Image::Encoding::Srgb, Image::Precision::U8);
  std::string bytes, err;
  REQUIRE(encode_image(in, ImageFormat::Jpeg, bytes, err));
  Image out;
  ImageFormat seen;
  REQUIRE(decode_image(bytes, "mem", out, err, &seen));
  CHECK(seen == ImageFormat::Jpeg);
  CHECK(out.width == 16);
  CHECK(out.encoding == Image::Encoding::Srgb);
  double mean = 0;
  for (size_t i = 0; i < in.pixels.size(); ++i) mean += std::abs(in.pixels[i] - out.pixels[i]);
  CHECK(mean / double(in.pixels.size()) < 0.15);  // this pattern is all edges: JPEG's worst case
}

TEST_CASE("float formats keep linear values") {
  SUBCASE("OpenEXR float and half, RGB(A) and Y") {
    for (auto p : {Image::Precision::Float, Image::Precision::Half})
      for (int c : {1, 3, 4}) {
        const Image in = pattern(9, 4, c, Image::Encoding::Linear, p);
        std::string bytes, err;
        REQUIRE_MESSAGE(encode_image(in, ImageFormat::Exr, bytes, err), err);
        Image out;
        REQUIRE_MESSAGE(decode_image(bytes, "mem", out, err), err);
        CHECK(out.channels == c);
        CHECK(out.precision == p);
        CHECK(out.encoding == Image::Encoding::Linear);
        if (p == Image::Precision::Float)
          CHECK(max_difference(in, out) == 0);
        else
          for (size_t i = 0; i < in.pixels.size(); ++i) CHECK(out.pixels[i] == doctest::Approx(in.pixels[i]).epsilon(1e-3));
      }
  }
  SUBCASE("PFM: exact, rows stored bottom up") {
    for (int c : {1, 3}) {
      const Image in = pattern(6, 3, c, Image::Encoding::Linear, Image::Precision::Float);
      std::string bytes, err;
      REQUIRE(encode_image(in, ImageFormat::Pfm, bytes, err));
      // The first stored float is the bottom-left pixel.
      float first;
      std::memcpy(&first, bytes.data() + bytes.size() - size_t(6 * 3 * c) * 4, 4);
      CHECK(first == in.at(0, 2, 0));
      Image out;
      REQUIRE(decode_image(bytes, "mem", out, err));
      CHECK(max_difference(in, out) == 0);
    }
  }
  SUBCASE("Radiance HDR: RGBE keeps about 1% relative") {
    const Image in = pattern(8, 8, 3, Image::Encoding::Linear, Image::Precision::Float);
    std::string bytes, err;
    REQUIRE(encode_image(in, ImageFormat::Hdr, bytes, err));
    Image out;
    ImageFormat seen;
    REQUIRE(decode_image(bytes, "mem", out, err, &seen));
    CHECK(seen == ImageFormat::Hdr);
    CHECK(out.encoding == Image::Encoding::Linear);
    for (size_t i = 0; i < in.pixels.size(); ++i) {
      // RGBE shares one exponent per pixel: small channels next to a big one lose bits.
      float big = 0;
      for (int k = 0; k < 3; ++k) big = std::max(big, in.pixels[i / 3 * 3 + size_t(k)]);
      CHECK(std::abs(out.pixels[i] - in.pixels[i]) <= 0.01f * big);
    }
  }
}

TEST_CASE("the writer refuses to re-encode silently") {
  std::string bytes, err;
  CHECK_FALSE(encode_image(pattern(2, 2, 3, Image::Encoding::Linear, Image::Precision::Float), ImageFormat::Png, bytes, err));
  CHECK(err.find("linear") != std::string::npos);
  CHECK_FALSE(encode_image(pattern(2, 2, 3, Image::Encoding::Srgb, Image::Precision::U8), ImageFormat::Exr, bytes, err));
  CHECK_FALSE(encode_image(pattern(2, 2, 4, Image::Encoding::Linear, Image::Precision::Float), ImageFormat::Pfm, bytes, err));
}

TEST_CASE("linearizing decodes sRGB colour and leaves alpha") {
  Image im = pattern(2, 1, 4, Image::Encoding::Srgb, Image::Precision::U8);
  im.at(0, 0, 0) = 1.f;
  im.at(0, 0, 1) = 0.5f;
  im.at(0, 0, 3) = 0.5f;
  const Image lin = linearized(im);
  CHECK(lin.encoding == Image::Encoding::Linear);
  CHECK(lin.at(0, 0, 0) == doctest::Approx(1.0));
  CHECK(lin.at(0, 0, 1) == doctest::Approx(0.21404).epsilon(1e-4));  // IEC 61966-2-1 at 0.5
  CHECK(lin.at(0, 0, 3) == 0.5f);
  CHECK(linear_to_srgb(srgb_to_linear(0.3f)) == doctest::Approx(0.3f));
}

TEST_CASE("broken image files are errors with the file's name") {
  Image out;
  std::string err;
  CHECK_FALSE(decode_image("", "empty.tga", out, err));
  CHECK(err.find("empty.tga") == 0);
  CHECK_FALSE(decode_image("\x89PNG\r\n\x1a\n garbage", "bad.png", out, err));
  CHECK_FALSE(decode_image(std::string("v/1\x01", 4) + "junk", "bad.exr", out, err));
  CHECK(err.find("OpenEXR") != std::string::npos);
  CHECK_FALSE(decode_image("PF\n4 4\n-1\n" + std::string(10, '\0'), "short.pfm", out, err));
  CHECK(err.find("shorter") != std::string::npos);
  CHECK_FALSE(decode_image("PF\n100000000 100000000\n-1\n", "huge.pfm", out, err));
  CHECK(err.find("more than") != std::string::npos);
  CHECK_FALSE(decode_image("PF\n-3 4\n-1\n", "neg.pfm", out, err));
}

TEST_CASE("an OpenEXR attribute that claims more bytes than the file holds is refused before OpenEXR allocates it") {
  const Image in = pattern(4, 4, 3, Image::Encoding::Linear, Image::Precision::Half);
  std::string bytes, err;
  REQUIRE(encode_image(in, ImageFormat::Exr, bytes, err));
  // OpenEXR 3.1 sized a string attribute's value by its size field (fuzzing: 1.9 GB for a
  // 932-byte file). An extra attribute first in the header claims 2e9 bytes.
  std::string claim = std::string("x\0string\0", 9) + std::string(4, '\0');
  const int32_t size = 2000000000;
  std::memcpy(claim.data() + 9, &size, 4);
  const std::string bad = bytes.substr(0, 8) + claim + bytes.substr(8);
  Image out;
  CHECK_FALSE(decode_image(bad, "claims.exr", out, err));
  CHECK(err == "claims.exr is not a readable OpenEXR file (attribute \"x\" claims 2000000000 bytes in a " + std::to_string(bad.size()) + "-byte file)");
  const fs::path f = fs::temp_directory_path() / fmt::format("scenec-claims-{}.exr", ::getpid());
  std::ofstream(f, std::ios::binary) << bad;
  ImageInfo info;
  CHECK_FALSE(read_image_info(f.string(), info, err));
  CHECK(err.find("claims 2000000000 bytes") != std::string::npos);
  fs::remove(f);
  CHECK(decode_image(bytes, "fine.exr", out, err));
}

TEST_CASE("a truncated run-length-encoded HDR is an error, not a hang (stb reads zeros past the end)") {
  const Image in = pattern(16, 8, 3, Image::Encoding::Linear, Image::Precision::Float);
  std::string bytes, err;
  REQUIRE(encode_image(in, ImageFormat::Hdr, bytes, err));  // stb_image_write: RLE at 16 wide
  Image out;
  REQUIRE_MESSAGE(decode_image(bytes, "whole.hdr", out, err), err);
  for (size_t cut : {size_t(1), size_t(7), bytes.size() / 2}) {
    CHECK_FALSE(decode_image(std::string_view(bytes).substr(0, bytes.size() - cut), "cut.hdr", out, err));
    CHECK_MESSAGE(err.find("cut.hdr ") == 0, err);  // ours, or stb's own refusal
  }
  // Its header still reads (an asset plan reads headers only): only decoding walks the runs.
  const fs::path cut = fs::temp_directory_path() / fmt::format("scenec-cut-{}.hdr", ::getpid());
  std::ofstream(cut, std::ios::binary) << bytes.substr(0, bytes.size() / 2);
  ImageInfo info;
  CHECK_MESSAGE(read_image_info(cut.string(), info, err), err);
  CHECK(info.width == 16);
  fs::remove(cut);
}

TEST_CASE("an HDR header ended by a line that starts with NUL is walked as stb reads it") {
  // stb takes each header line as a C string: "\0junk" is the empty line that ends the
  // header. We took it for one more header line, never found the resolution, and let a
  // truncated image through to stb, which then looped for ever (fuzzing found it).
  const Image in = pattern(16, 8, 3, Image::Encoding::Linear, Image::Precision::Float);
  std::string bytes, err;
  REQUIRE(encode_image(in, ImageFormat::Hdr, bytes, err));
  const size_t end_of_header = bytes.find("\n\n-Y ");
  REQUIRE(end_of_header != std::string::npos);
  bytes.replace(end_of_header, 2, std::string("\n\0junk\n", 7));
  Image out;
  REQUIRE_MESSAGE(decode_image(bytes, "nul.hdr", out, err), err);  // whole, it decodes
  CHECK(out.width == 16);
  for (size_t cut : {size_t(1), size_t(7), size_t(40)}) {
    CAPTURE(cut);
    CHECK_FALSE(decode_image(std::string_view(bytes).substr(0, bytes.size() - cut), "nul-cut.hdr", out, err));
    CHECK_MESSAGE(err.find("nul-cut.hdr ") == 0, err);
  }
}

TEST_CASE("a PNG whose first IDAT chunk is empty reads as the same image") {
  // stb copied the empty chunk to a null pointer (UBSan under the sanitized build; fuzzing).
  const Image in = pattern(7, 5, 3, Image::Encoding::Srgb, Image::Precision::U8);
  std::string bytes, err;
  REQUIRE(encode_image(in, ImageFormat::Png, bytes, err));
  const size_t idat = bytes.find("IDAT");
  REQUIRE(idat != std::string::npos);
  std::string with_empty = bytes;
  const std::string empty_chunk("\0\0\0\0IDAT\x35\xaf\x06\x1e", 12);  // length 0, type, CRC of "IDAT"
  with_empty.insert(idat - 4, empty_chunk + empty_chunk);
  Image a, b;
  REQUIRE_MESSAGE(decode_image(bytes, "plain.png", a, err), err);
  REQUIRE_MESSAGE(decode_image(with_empty, "empty-idat.png", b, err), err);
  CHECK(b.width == 7);
  CHECK(a.pixels == b.pixels);
  // A file that is only an empty IDAT is refused, not read through a null pointer.
  const std::string cut = with_empty.substr(0, idat - 4 + 12);
  CHECK_FALSE(decode_image(cut, "only-empty-idat.png", b, err));
}

TEST_CASE("a PNG cut inside a chunk, or with a chunk longer than the file, is refused before stb sizes its buffer") {
  // stb grew its IDAT buffer to what a chunk claims, reading zeros past the end: an 85-byte
  // file (a chunk header cut after three bytes) asked for 2 GB (fuzzing).
  const Image in = pattern(7, 5, 3, Image::Encoding::Srgb, Image::Precision::U8);
  std::string bytes, err;
  REQUIRE(encode_image(in, ImageFormat::Png, bytes, err));
  const size_t iend = bytes.rfind("IEND");
  REQUIRE(iend != std::string::npos);
  Image out;
  const std::string cut_header = bytes.substr(0, iend - 4) + std::string("\x40\x00\x00", 3);
  CHECK_FALSE(decode_image(cut_header, "cut-header.png", out, err));
  CHECK_MESSAGE(err.find("it ends inside a chunk") != std::string::npos, err);
  std::string long_chunk = bytes;
  const size_t idat = long_chunk.find("IDAT");
  long_chunk.replace(idat - 4, 4, std::string("\x3f\xff\xff\xff", 4));
  CHECK_FALSE(decode_image(long_chunk, "long-chunk.png", out, err));
  CHECK_MESSAGE(err.find("more than the file has left") != std::string::npos, err);
  CHECK(decode_image(bytes + "trailing bytes after IEND", "trailing.png", out, err));
}

TEST_CASE("header-only reads match the decoded image") {
  const auto dir = std::filesystem::temp_directory_path() / "scenec_image_info";
  std::filesystem::create_directories(dir);
  struct Case {
    ImageFormat f;
    Image im;
  } cases[] = {{ImageFormat::Png, pattern(5, 3, 4, Image::Encoding::Srgb, Image::Precision::U8)},
               {ImageFormat::Exr, pattern(5, 3, 3, Image::Encoding::Linear, Image::Precision::Half)},
               {ImageFormat::Pfm, pattern(5, 3, 1, Image::Encoding::Linear, Image::Precision::Float)},
               {ImageFormat::Hdr, pattern(5, 3, 3, Image::Encoding::Linear, Image::Precision::Float)}};
  for (const Case& c : cases) {
    std::string bytes, err;
    REQUIRE(encode_image(c.im, c.f, bytes, err));
    const auto path = (dir / ("i" + std::string(image_format_extension(c.f)))).string();
    std::ofstream(path, std::ios::binary) << bytes;
    ImageInfo info;
    REQUIRE_MESSAGE(read_image_info(path, info, err), err);
    CHECK(info.format == c.f);
    CHECK(info.width == 5);
    CHECK(info.height == 3);
    CHECK(info.channels == c.im.channels);
    CHECK(image_format_from_name(path) == c.f);
  }
  CHECK(image_format_from_name("a/b.JPEG") == ImageFormat::Jpeg);
  CHECK(image_format_from_name("a.b/c") == ImageFormat::Unknown);
  std::filesystem::remove_all(dir);
}
