// Every chunk (a tile, or a block of scanlines) an OpenEXR file's offset table lists is
// there, with data, before OpenEXR's C++ library decodes it: OpenEXR 3.1 reads a chunk of
// size 0 without an error and copies its uninitialized buffer into the image (valgrind: a
// 413-byte tiled file read as NaN and noise), so a broken file became a silently wrong and
// nondeterministic texture. Checked with OpenEXRCore, which reads the offset table and each
// chunk's header the way the file layout defines them.
#pragma once
#include <string>
#include <string_view>

namespace scenec {

// True when every chunk of every part is in the file and holds data; otherwise false and
// `err` says which ("is not a readable OpenEXR file (...)").
bool exr_chunks_present(std::string_view file, std::string& err);

}  // namespace scenec
