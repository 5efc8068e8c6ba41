// The PBRT frontend: walks the token stream of a pbrt-v3/v4 file (grammar/pbrt_grammar.hpp),
// keeps pbrt's graphics state, follows Include/Import and lowers every directive into the IR
// in the source dialect. The pbrt version is decided afterwards from what the file used
// (pbrt_version.hpp), unless the caller forces it. LuxRender 1.x files (pbrt-v1's syntax with
// directives of its own) go through the same state machine with their own grammar
// (grammar/lux_grammar.hpp) when the caller asks for Dialect::Lux.
#pragma once
#include <optional>
#include <string>
#include <vector>

#include "ir/diagnostics.hpp"
#include "ir/read_policy.hpp"
#include "ir/scene.hpp"
#include "ir/source_manager.hpp"

namespace scenec::pbrt {

// Streaming conversion ("model only what a scene needs"): instead of building the whole
// world, the parser hands it over in windows of entities, each complete in itself, and
// forgets them once the sink has converted and printed them. Memory then stays bounded by
// a window, not the scene. The parser keeps what later windows can refer to (named
// materials and textures, media, objects, the materials and area lights the graphics
// state holds) and puts copies of them, as they were read, into the next window marked
// `carried`, so that every window is processed exactly like a whole scene would be.
class WindowSink {
 public:
  virtual ~WindowSink() = default;
  // Every world entity read since the last window, in the file's dialect, plus the
  // carried definitions. The sink may rewrite it (run passes); the parser then drops it.
  virtual void window(Scene& window) = 0;
  // After a window: for each material index of that window, its index in the next one
  // (kNone when it is gone).
  virtual void materials_moved(const std::vector<uint32_t>& old_to_new) = 0;
  // A window was handed over in a dialect that the rest of the file contradicts (a
  // pbrt-v4 sign after windows were read as pbrt-v3): the parse stops (returns false) and
  // the caller starts again without streaming.
  virtual void abandon() = 0;
};

struct FrontendOptions {
  std::optional<Dialect> force_dialect;  // --from pbrt-v3|pbrt-v4; Dialect::Lux reads LuxRender 1.x
  int max_include_depth = 64;
  uint64_t max_gzip_bytes = uint64_t(4) << 30;
  bool release_parsed_pages = true;  // let the OS drop parsed pages of big files
  WindowSink* windows = nullptr;      // streaming; nullptr: the whole scene at once
  size_t window_entities = 4096;      // a window ends after this many world entities...
  size_t window_values = size_t(1) << 20;  // ...or this many shape parameter values
  ReadPolicy reads;  // where Include and Import may read (the driver: the input's folder tree)
};

// Parses `path` (and what it includes) into `scene`. Errors and warnings go to `diags`;
// returns false when an error stopped the parse or made the scene unusable.
bool parse_file(const std::string& path, Scene& scene, SourceManager& sm, DiagnosticEngine& diags,
                const FrontendOptions& opts = {});
// The same for text in memory (tests); `name` is what diagnostics call it and the folder
// of `name` is where Include looks.
bool parse_string(std::string text, const std::string& name, Scene& scene, SourceManager& sm,
                  DiagnosticEngine& diags, const FrontendOptions& opts = {});

}  // namespace scenec::pbrt
