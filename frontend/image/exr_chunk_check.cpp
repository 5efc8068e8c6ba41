#include "frontend/image/exr_chunk_check.hpp"

#include <openexr.h>

#include <algorithm>
#include <cstring>

#include <fmt/format.h>

namespace scenec {
namespace {

struct Memory {
  std::string_view bytes;
  std::string first_error;  // OpenEXRCore's message, kept instead of printed
};

int64_t read_memory(exr_const_context_t, void* user, void* buffer, uint64_t size, uint64_t offset, exr_stream_error_func_ptr_t) {
  const std::string_view b = static_cast<Memory*>(user)->bytes;
  if (offset >= b.size()) return 0;
  const uint64_t n = std::min<uint64_t>(size, b.size() - offset);
  std::memcpy(buffer, b.data() + offset, n);
  return int64_t(n);
}

int64_t size_of_memory(exr_const_context_t, void* user) { return int64_t(static_cast<Memory*>(user)->bytes.size()); }

void keep_error(exr_const_context_t ctxt, exr_result_t, const char* message) {
  void* user = nullptr;
  if (exr_get_user_data(ctxt, &user) == EXR_ERR_SUCCESS && user) {
    auto* m = static_cast<Memory*>(user);
    if (m->first_error.empty() && message) m->first_error = message;
  }
}

// Closes the context however the check ends.
struct Context {
  exr_context_t ctxt = nullptr;
  ~Context() {
    if (ctxt) exr_finish(&ctxt);
  }
};

}  // namespace

bool exr_chunks_present(std::string_view file, std::string& err) {
  Memory m{file, {}};
  exr_context_initializer_t init = EXR_DEFAULT_CONTEXT_INITIALIZER;
  init.user_data = &m;
  init.read_fn = read_memory;
  init.size_fn = size_of_memory;
  init.error_handler_fn = keep_error;  // the frontend prints nothing; the error says it
  Context c;
  auto fail = [&](const std::string& what) {
    err = fmt::format("is not a readable OpenEXR file ({}{}{})", what, m.first_error.empty() ? "" : ": ", m.first_error);
    return false;
  };
  if (exr_start_read(&c.ctxt, "image", &init) != EXR_ERR_SUCCESS) return fail("its header");
  int parts = 0;
  if (exr_get_count(c.ctxt, &parts) != EXR_ERR_SUCCESS) return fail("its parts");
  for (int part = 0; part < parts; ++part) {
    exr_storage_t storage;
    exr_attr_box2i_t dw;
    if (exr_get_storage(c.ctxt, part, &storage) != EXR_ERR_SUCCESS || exr_get_data_window(c.ctxt, part, &dw) != EXR_ERR_SUCCESS)
      return fail("a part's header");
    // The offset table has a place for every chunk: one larger than the file is a lie (and
    // walking it would take for ever).
    int32_t chunks = 0;
    if (exr_get_chunk_count(c.ctxt, part, &chunks) != EXR_ERR_SUCCESS || chunks < 0 || uint64_t(chunks) * 8 > file.size())
      return fail("its offset table");
    exr_chunk_info_t chunk;
    auto has_data = [&](exr_result_t r) { return r == EXR_ERR_SUCCESS && chunk.packed_size > 0; };
    if (storage == EXR_STORAGE_SCANLINE) {
      int32_t lines = 0;
      if (exr_get_scanlines_per_chunk(c.ctxt, part, &lines) != EXR_ERR_SUCCESS || lines < 1) return fail("its compression");
      for (int64_t y = dw.min.y; y <= dw.max.y; y += lines)
        if (!has_data(exr_read_scanline_chunk_info(c.ctxt, part, int(y), &chunk)))
          return fail(fmt::format("the scanlines from {} are missing or empty", y));
    } else if (storage == EXR_STORAGE_TILED) {
      // The full-resolution level only: it is the one InputFile reads (and OpenEXRCore 3.1
      // refused the other levels of a valid ripmap written by OpenEXR: exr_header_test).
      int32_t lw = 0, lh = 0, sw = 0, sh = 0;
      if (exr_get_level_sizes(c.ctxt, part, 0, 0, &lw, &lh) != EXR_ERR_SUCCESS ||
          exr_get_tile_sizes(c.ctxt, part, 0, 0, &sw, &sh) != EXR_ERR_SUCCESS || sw < 1 || sh < 1)
        return fail("its tiles");
      for (int ty = 0; ty < (lh + sh - 1) / sh; ++ty)
        for (int tx = 0; tx < (lw + sw - 1) / sw; ++tx)
          if (!has_data(exr_read_tile_chunk_info(c.ctxt, part, tx, ty, 0, 0, &chunk)))
            return fail(fmt::format("tile ({}, {}) is missing or empty", tx, ty));
    }
    // Deep parts: OpenEXR's InputFile refuses them (we read flat images only).
  }
  return true;
}

}  // namespace scenec
