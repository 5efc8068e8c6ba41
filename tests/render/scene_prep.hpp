// The render harness's edits to a scene file (tests/render/): what it takes to render a scene
// small, with a known sample count and seed, into a linear image the comparison can read.
// These edits are made on the text (pbrt, LuxRender) or on the XML tree (Mitsuba) with our
// own small readers, independently of scenec's frontends and passes: the scene a renderer
// sees here is the author's scene, not scenec's reading of it.
#pragma once
#include <string>
#include <vector>

namespace render {

enum class SceneFormat { PbrtV3, PbrtV4, Mitsuba06, Mitsuba3, Lux };

bool parse_scene_format(const std::string& name, SceneFormat& out);

struct PrepOptions {
  int resolution = 0;   // the longer image side in pixels; 0 keeps the scene's
  int spp = 0;          // samples per pixel; 0 keeps the scene's
  int seed = -1;        // Mitsuba's sampler seed; -1 leaves it
  bool mirror = false;  // pbrt: mirror the camera in x (a second pbrt-v3 estimate)
  std::string output;   // LuxRender: the film's output base name (an .exr is written)
  int halt_seconds = 0; // LuxRender: the film's halttime, a guard against endless renders
  bool srgb_primaries = false;  // LuxRender: write sRGB primaries, not its SMPTE-C default
  bool adapt_mitsuba06 = false;  // Mitsuba 0.x: the edits Mitsuba 3 needs to load it
  // Mitsuba 0.x: properties to remove, as "TYPE/NAME" (a plugin type, a property name):
  // those Mitsuba 3 refused as unreferenced, which 0.6 warns about and ignores.
  std::vector<std::string> drop;
};

struct PrepResult {
  std::string text;                 // the edited file
  std::vector<std::string> edits;   // what was changed, one line each (for the case log)
  std::string error;                // why the scene cannot be prepared (text empty then)
};

PrepResult prep_pbrt_like(const std::string& text, SceneFormat format, const PrepOptions& o);
PrepResult prep_mitsuba(const std::string& text, SceneFormat format, const PrepOptions& o);

}  // namespace render
