#include "frontend/image/jpeg_decoder.hpp"

#include <csetjmp>
#include <cstdio>

#include <jpeglib.h>
#include <jerror.h>

#include <fmt/format.h>

namespace scenec {
namespace {

// libjpeg reports errors through a callback that must not return: it jumps back to decode.
struct ErrorManager {
  jpeg_error_mgr pub;
  std::jmp_buf jump;
  char message[JMSG_LENGTH_MAX] = {};
};

[[noreturn]] void jump_on_error(j_common_ptr c) {
  auto* e = reinterpret_cast<ErrorManager*>(c->err);
  (*c->err->format_message)(c, e->message);
  std::longjmp(e->jump, 1);
}

// Warnings (level -1) are kept, not printed, and decode refuses them: libjpeg goes on past
// corrupt or truncated data by making pixels up (grey, or a scan's zeros). Stray bytes
// before a marker are the exception: cameras write them, and no pixel is lost.
void keep_warning(j_common_ptr c, int level) {
  auto* e = reinterpret_cast<ErrorManager*>(c->err);
  if (level >= 0 || c->err->msg_code == JWRN_EXTRANEOUS_DATA) return;
  if (c->err->num_warnings++ == 0) (*c->err->format_message)(c, e->message);
}

// The part that may jump: only trivially destructible locals live here, so a longjmp out of
// it skips no destructor.
bool run(jpeg_decompress_struct& cinfo, ErrorManager& em, std::string_view b, Image& out, std::string& err,
         bool (*size_ok)(long long, long long, int, size_t, std::string&)) {
  if (setjmp(em.jump)) return false;
  jpeg_mem_src(&cinfo, reinterpret_cast<const unsigned char*>(b.data()), static_cast<unsigned long>(b.size()));
  jpeg_read_header(&cinfo, TRUE);
  // CMYK and YCCK (Adobe's, as Photoshop writes them) come out as CMYK, which libjpeg will
  // not turn into RGB: done below, as stb_image did.
  const bool cmyk = cinfo.jpeg_color_space == JCS_CMYK || cinfo.jpeg_color_space == JCS_YCCK;
  cinfo.out_color_space = cinfo.num_components == 1 ? JCS_GRAYSCALE : cmyk ? JCS_CMYK : JCS_RGB;
  jpeg_calc_output_dimensions(&cinfo);
  const int c = cinfo.out_color_space == JCS_GRAYSCALE ? 1 : 3, stored = cmyk ? 4 : c;
  if (!size_ok(cinfo.output_width, cinfo.output_height, c, b.size(), err)) return false;
  out.width = int(cinfo.output_width);
  out.height = int(cinfo.output_height);
  out.channels = c;
  out.encoding = Image::Encoding::Srgb;
  out.precision = Image::Precision::U8;
  out.pixels.resize(size_t(out.width) * size_t(out.height) * size_t(c));
  jpeg_start_decompress(&cinfo);
  JSAMPARRAY row = (*cinfo.mem->alloc_sarray)(reinterpret_cast<j_common_ptr>(&cinfo), JPOOL_IMAGE, cinfo.output_width * JDIMENSION(stored), 1);
  while (cinfo.output_scanline < cinfo.output_height) {
    const size_t y = cinfo.output_scanline;
    if (jpeg_read_scanlines(&cinfo, row, 1) != 1) break;
    float* dst = out.pixels.data() + y * size_t(out.width) * size_t(c);
    const JSAMPLE* src = row[0];
    if (cmyk) {  // Adobe stores CMYK inverted: a channel's code value times K's
      for (size_t x = 0; x < size_t(out.width); ++x, src += 4)
        for (int k = 0; k < 3; ++k) dst[x * 3 + size_t(k)] = float((unsigned(src[k]) * src[3] + 127) / 255) / 255.f;
    } else {
      for (size_t i = 0; i < size_t(out.width) * size_t(c); ++i) dst[i] = float(src[i]) / 255.f;
    }
  }
  jpeg_finish_decompress(&cinfo);
  return true;
}

}  // namespace

bool decode_jpeg(std::string_view b, Image& out, std::string& err, bool (*size_ok)(long long, long long, int, size_t, std::string&)) {
  err.clear();  // set below only by size_ok, or from libjpeg's message
  jpeg_decompress_struct cinfo;
  ErrorManager em;
  cinfo.err = jpeg_std_error(&em.pub);
  em.pub.error_exit = jump_on_error;
  em.pub.emit_message = keep_warning;
  jpeg_create_decompress(&cinfo);
  bool ok = false;
  try {
    ok = run(cinfo, em, b, out, err, size_ok);
  } catch (...) {  // out of memory for the pixels
    jpeg_destroy_decompress(&cinfo);
    throw;
  }
  const long warnings = em.pub.num_warnings;
  jpeg_destroy_decompress(&cinfo);
  if (!ok || warnings > 0) out = Image{};
  if (!ok) {
    if (err.empty()) err = fmt::format("is not a readable JPEG file ({})", em.message);
    return false;
  }
  if (warnings > 0) return (err = fmt::format("is not a readable JPEG file ({})", em.message), false);
  return true;
}

}  // namespace scenec
