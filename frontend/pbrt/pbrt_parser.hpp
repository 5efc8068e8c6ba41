// The PBRT parser's state: the token-stream state machine (pbrt_tokens.cpp) and the
// directive semantics on pbrt's graphics state (pbrt_execute.cpp). Private to frontend/pbrt.
#pragma once
#include <optional>
#include <string>
#include <unordered_map>
#include <vector>

#include "frontend/pbrt/graphics_state.hpp"
#include "frontend/pbrt/pbrt_directives.hpp"
#include "frontend/pbrt/pbrt_frontend.hpp"
#include "frontend/pbrt/pbrt_version.hpp"
#include "ir/name_index.hpp"

namespace scenec::pbrt {

// The token-stream state machine: a directive keyword starts a statement; its positional
// arguments follow, then its parameter list ("type name" value pairs). Statements are
// executed when the next keyword (or the end of the main file) shows they are complete,
// so a parameter list may continue after an Include, as it does in pbrt-v4.
class Parser {
 public:
  Parser(Scene& scene, SourceManager& sm, DiagnosticEngine& diags, const FrontendOptions& opts)
      : scene_(scene), sm_(sm), diags_(diags), opts_(opts) {}

  bool run(uint32_t main_file);

  // Token events, called by the grammar actions.
  void on_keyword(std::string_view kw, uint64_t off);
  void on_string(std::string_view quoted, uint64_t off);
  void on_number(std::string_view text, uint64_t off);
  void on_bool(bool v, uint64_t off);
  void on_active_target(std::string_view text, uint64_t off);
  void on_array(bool open, uint64_t off);
  void on_unknown_word(std::string_view text, uint64_t off);

  // The fast path for bulk arrays (fast_numbers.hpp): inside the brackets of a numeric
  // parameter, the array its numbers go to; nullptr elsewhere.
  std::vector<float>* float_sink() {
    if (phase_ != Phase::ParamArray) return nullptr;
    Param& p = params_.items().back();
    return param_type_is_numeric(p.type) && p.type != ParamType::Integer && p.strings.empty() ? &p.floats : nullptr;
  }
  // Positional numbers (Translate 1 2 3): where they go and how many more it takes.
  std::vector<double>* positional_sink(size_t& room) {
    if (phase_ != Phase::Positional && phase_ != Phase::PositionalArray) return nullptr;
    size_t want = directive_spec(directive_).numbers;
    if (want <= numbers_.size()) return nullptr;
    room = want - numbers_.size();
    return &numbers_;
  }
  void positional_numbers_added();
  std::vector<int32_t>* int_sink() {
    if (phase_ != Phase::ParamArray) return nullptr;
    Param& p = params_.items().back();
    return p.type == ParamType::Integer ? &p.ints : nullptr;
  }

 private:
  enum class Phase : uint8_t { Idle, Positional, PositionalArray, ParamName, ParamValue, ParamArray, Done, Skip };

  SourceLoc loc(uint64_t off) const { return {file_, off}; }
  bool lux() const { return opts_.force_dialect == Dialect::Lux; }
  void error(SourceLoc l, std::string msg) {
    diags_.error(Group::Syntax, l, {}, std::move(msg));
    phase_ = Phase::Skip;  // recover at the next directive
  }
  void parse_file(uint32_t file);
  void finish_statement();
  bool positional_complete() const;
  void add_value_number(std::string_view text, SourceLoc l);
  void add_value_string(std::string value, SourceLoc l);
  void add_value_bool(bool v, SourceLoc l, bool quoted);
  void finish_param();
  void execute();
  void include(const std::string& name, SourceLoc l, bool is_import);

  // Directive handlers.
  void apply_transform(const Mat4& m, bool concat);
  Plugin take_plugin();
  void world_only(SourceLoc l);
  void options_only(SourceLoc l);
  void add_shape(Plugin p);
  void resolve_texture_refs(ParamList& params);
  void apply_attribute_defaults(ParamList& params, AttributeTarget t);
  void push_state(BlockKind k, SourceLoc l);
  void pop_state(BlockKind k, SourceLoc l);
  // Streaming (pbrt_window.cpp).
  void maybe_hand_over_window();
  std::optional<Dialect> dialect_so_far(const VersionSigns& signs) const;
  void hand_over_window(Dialect d);
  void order(EntityRef::Kind k, size_t index) { scene_.order.push_back({k, uint32_t(index)}); }

  Scene& scene_;
  // Definitions by name: every MakeNamedMaterial, MediumInterface and ObjectInstance looks
  // one up (a linear search each made parsing quadratic). The parser only appends to them;
  // a new window starts them again (hand_over_window).
  NameIndex<Material> material_names_{scene_.materials};
  NameIndex<Medium> medium_names_{scene_.media};
  NameIndex<ObjectDef> object_names_{scene_.objects};
  SourceManager& sm_;
  DiagnosticEngine& diags_;
  const FrontendOptions& opts_;
  VersionSigns signs_;

  // Where the tokens come from.
  uint32_t file_ = 0;
  uint32_t main_file_ = 0;
  std::vector<std::string> include_stack_;  // canonical paths, for cycle detection
  std::string search_dir_;
  uint64_t next_release_ = uint64_t(4) << 20;

  // The statement being read.
  Phase phase_ = Phase::Idle;
  Directive directive_ = Directive::None;
  SourceLoc directive_loc_;
  std::vector<double> numbers_;
  std::vector<std::string> strings_;
  std::vector<SourceLoc> string_locs_;
  std::string bare_word_;
  ParamList params_;
  bool executed_ = false;  // the statement ran as soon as its last argument arrived

  GraphicsStateStack gs_;
  bool in_world_ = false;
  SourceLoc world_begin_loc_, first_world_directive_;
  uint32_t current_object_ = kNone;
  std::unordered_map<std::string, AnimatedTransform> named_coordsys_;
  int motion_key_ = -1;  // LuxRender: MotionBegin's keyframe being read (-1: outside MotionBegin/MotionEnd)

  // Streaming state.
  size_t window_values_ = 0;        // shape parameter values in the current window
  size_t next_window_at_ = 0;       // world entities (order size) that end the window
  bool streaming_off_ = false;      // the file mixes versions: read it whole
  std::optional<Dialect> committed_;  // the dialect windows were handed over in
  std::optional<RenderOptions> render_as_read_;  // given to every window
};

}  // namespace scenec::pbrt
