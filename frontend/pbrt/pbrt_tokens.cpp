#include "frontend/pbrt/pbrt_frontend.hpp"

#include <cmath>
#include <limits>
#include <filesystem>
#include <unordered_map>

#include <fmt/format.h>
#include <tao/pegtl.hpp>

#include "frontend/pbrt/fast_numbers.hpp"
#include "frontend/pbrt/pbrt_parser.hpp"
#include "grammar/lux_grammar.hpp"
#include "grammar/pbrt_grammar.hpp"
#include "ir/number_format.hpp"

namespace scenec::pbrt {
namespace fs = std::filesystem;
namespace pg = tao::pegtl;
namespace gr = scenec::grammar::pbrt;
namespace lx = scenec::grammar::lux;

namespace {

std::optional<ParamType> type_from_name(std::string_view t, VersionSigns& signs, SourceLoc loc) {
  if (t == "float") return ParamType::Float;
  if (t == "integer") return ParamType::Integer;
  if (t == "string") return ParamType::String;
  if (t == "bool") return ParamType::Bool;
  if (t == "texture") return ParamType::Texture;
  if (t == "rgb") return ParamType::Rgb;
  if (t == "spectrum") return ParamType::Spectrum;
  if (t == "blackbody") return ParamType::Blackbody;
  if (t == "point2") return ParamType::Point2;
  if (t == "vector2") return ParamType::Vector2;
  if (t == "point3") return ParamType::Point3;
  if (t == "vector3") return ParamType::Vector3;
  if (t == "normal") return ParamType::Normal3;
  if (t == "normal3") return ParamType::Normal3;  // accepted by neither renderer's reader, but meant clearly
  if (t == "color") { signs.add(Dialect::PbrtV3, loc, "type 'color'"); return ParamType::Rgb; }
  if (t == "point") { signs.add(Dialect::PbrtV3, loc, "type 'point'"); return ParamType::Point3; }
  if (t == "vector") { signs.add(Dialect::PbrtV3, loc, "type 'vector'"); return ParamType::Vector3; }
  if (t == "xyz") { signs.add(Dialect::PbrtV3, loc, "type 'xyz'"); return ParamType::Xyz; }
  return std::nullopt;
}

// The non-canonical spellings type_from_name accepts, as static strings for Param.
std::string_view static_spelling(std::string_view t) {
  for (std::string_view s : {"color", "point", "vector", "normal3"})
    if (s == t) return s;
  return {};
}

std::string describe_token(std::string_view text) {
  if (text.size() > 40) return fmt::format("'{}...'", text.substr(0, 37));
  return fmt::format("'{}'", text);
}

}  // namespace

// ---------------------------------------------------------------------------------------
// Grammar actions: forward token text and byte offsets to the parser.

template <class Rule>
struct Action : pg::nothing<Rule> {};

struct Ctx {
  Parser& p;
  const char* base;
};

template <class In>
uint64_t offset_of(const In& in, const Ctx& c) {
  return uint64_t(in.begin() - c.base);
}

template <> struct Action<gr::string> {
  template <class In> static void apply(const In& in, Ctx& c) { c.p.on_string(in.string_view(), offset_of(in, c)); }
};
template <> struct Action<grammar::number> {
  template <class In> static void apply(const In& in, Ctx& c) { c.p.on_number(in.string_view(), offset_of(in, c)); }
};
template <> struct Action<gr::keyword> {
  template <class In> static void apply(const In& in, Ctx& c) { c.p.on_keyword(in.string_view(), offset_of(in, c)); }
};
template <> struct Action<gr::bare_bool> {
  template <class In> static void apply(const In& in, Ctx& c) { c.p.on_bool(in.string_view()[0] == 't', offset_of(in, c)); }
};
template <> struct Action<gr::active_target> {
  template <class In> static void apply(const In& in, Ctx& c) { c.p.on_active_target(in.string_view(), offset_of(in, c)); }
};
template <> struct Action<grammar::array_open> {
  template <class In> static void apply(const In& in, Ctx& c) { c.p.on_array(true, offset_of(in, c)); }
};
template <> struct Action<grammar::array_close> {
  template <class In> static void apply(const In& in, Ctx& c) { c.p.on_array(false, offset_of(in, c)); }
};
template <> struct Action<gr::unknown_word> {
  template <class In> static void apply(const In& in, Ctx& c) { c.p.on_unknown_word(in.string_view(), offset_of(in, c)); }
};
template <> struct Action<gr::stray_char> {
  template <class In> static void apply(const In& in, Ctx& c) { c.p.on_unknown_word(in.string_view(), offset_of(in, c)); }
};

// LuxRender's rules: the same events.
template <> struct Action<lx::string> {
  template <class In> static void apply(const In& in, Ctx& c) { c.p.on_string(in.string_view(), offset_of(in, c)); }
};
template <> struct Action<lx::keyword> {
  template <class In> static void apply(const In& in, Ctx& c) { c.p.on_keyword(in.string_view(), offset_of(in, c)); }
};
template <> struct Action<lx::bare_bool> {
  template <class In> static void apply(const In& in, Ctx& c) { c.p.on_bool(in.string_view()[0] == 't', offset_of(in, c)); }
};
template <> struct Action<lx::unknown_word> {
  template <class In> static void apply(const In& in, Ctx& c) { c.p.on_unknown_word(in.string_view(), offset_of(in, c)); }
};
template <> struct Action<lx::stray_char> {
  template <class In> static void apply(const In& in, Ctx& c) { c.p.on_unknown_word(in.string_view(), offset_of(in, c)); }
};

// The grammar's file rule with the bulk-array fast path tried first at every token.
struct fast_token : pg::sor<fast_number_run<Ctx>, gr::token> {};
struct fast_file : pg::seq<grammar::skip, pg::star<fast_token, grammar::skip>, pg::eof> {};
struct fast_lux_token : pg::sor<fast_number_run<Ctx>, lx::token> {};
struct fast_lux_file : pg::seq<grammar::skip, pg::star<fast_lux_token, grammar::skip>, pg::eof> {};

// ---------------------------------------------------------------------------------------

bool Parser::run(uint32_t main_file) {
  const auto& e = sm_.entry(main_file);
  main_file_ = main_file;
  std::error_code ec;
  fs::path p = fs::absolute(e.path, ec);
  search_dir_ = fs::absolute(reference_folder(e.path), ec).string();
  include_stack_.push_back(fs::weakly_canonical(p, ec).string());
  gs_.reset();
  try {
    parse_file(main_file);
    finish_statement();
  } catch (const FatalError&) {
    return false;
  }
  if (phase_ == Phase::Skip) phase_ = Phase::Idle;
  gs_.report_unclosed(diags_);
  if (current_object_ != kNone)
    diags_.error(Group::Syntax, scene_.objects[current_object_].loc, {}, "ObjectBegin without ObjectEnd");
  if (!scene_.world_seen && !scene_.order.empty())
    diags_.note(Group::Assumption, {}, "fragment",
                "no WorldBegin: read as a scene fragment (world directives at the top level)");
  collect_plugin_signs(scene_, signs_);
  // A first line "# pbrt-v3 ..." or "# pbrt-v4 ..." declares the version when nothing else
  // tells (scenec writes one; see README "Version detection").
  if (signs_.empty()) {
    std::string_view head = sm_.entry(main_file).buffer->text().substr(0, 64);
    if (head.rfind("# pbrt-v4", 0) == 0) signs_.add(Dialect::PbrtV4, loc(0), "the first-line comment");
    else if (head.rfind("# pbrt-v3", 0) == 0) signs_.add(Dialect::PbrtV3, loc(0), "the first-line comment");
  }
  if (committed_ && dialect_so_far(signs_) != committed_) {
    opts_.windows->abandon();  // windows went out as a version the whole file is not
    return false;
  }
  scene_.dialect = decide_dialect(signs_, opts_.force_dialect, diags_);
  return diags_.error_count() == 0;
}

void Parser::parse_file(uint32_t file) {
  uint32_t saved = file_;
  file_ = file;
  const auto& entry = sm_.entry(file);
  std::string_view text = entry.buffer->text();
  if (text.size() >= 3 && uint8_t(text[0]) == 0xEF && uint8_t(text[1]) == 0xBB && uint8_t(text[2]) == 0xBF)
    text.remove_prefix(3);  // UTF-8 byte-order mark
  else if (text.size() >= 2 && ((uint8_t(text[0]) == 0xFF && uint8_t(text[1]) == 0xFE) ||
                                (uint8_t(text[0]) == 0xFE && uint8_t(text[1]) == 0xFF)))
    diags_.fatal(Group::Syntax, loc(0), fmt::format("file is UTF-16 encoded; {} files must be UTF-8 or ASCII", lux() ? "LuxRender" : "pbrt"));
  pg::memory_input<pg::tracking_mode::lazy, pg::eol::lf_crlf> in(text.data(), text.size(), entry.display_name);
  Ctx ctx{*this, entry.buffer->text().data()};
  try {
    if (lux()) pg::parse<fast_lux_file, Action, lx::control>(in, ctx);
    else pg::parse<fast_file, Action, gr::control>(in, ctx);
  } catch (const pg::parse_error& e) {
    const auto& pos = e.positions().front();
    uint64_t off = uint64_t(pos.byte) + uint64_t(text.data() - entry.buffer->text().data());
    std::string msg(e.message());
    std::string_view all = entry.buffer->text();
    if (msg.find("malformed number") != std::string::npos)  // point at the start of the token
      while (off > 0 && grammar::is_token_char(all[off - 1])) --off;
    if (msg.find("escape") != std::string::npos) {
      if (off > 0 && all[off - 1] == '\\') --off;  // at the backslash
      // A Windows path is the usual cause: say so.
      diags_.report({Severity::Error, Group::Syntax, loc(off), {}, msg,
                     {{loc(off), "a Windows path? write it with '/' (\"C:/models/x.ply\") or double "
                                 "the backslashes (\"C:\\\\models\\\\x.ply\")"}}});
      throw FatalError(msg);
    }
    diags_.fatal(Group::Syntax, loc(off), msg);
  }
  file_ = saved;
}

// ---------------------------------------------------------------------------------------
// Tokens

void Parser::on_keyword(std::string_view kw, uint64_t off) {
  finish_statement();
  if (opts_.windows) maybe_hand_over_window();
  directive_ = *directive_from_keyword(kw);
  directive_loc_ = loc(off);
  if (directive_ == Directive::MotionInstance) {  // "name" t0 t1 "transform": not read yet
    diags_.warning(Group::Unsupported, directive_loc_, "MotionInstance", "MotionInstance is not read yet: dropped");
    phase_ = Phase::Skip;
    return;
  }
  numbers_.clear();
  strings_.clear();
  string_locs_.clear();
  bare_word_.clear();
  params_ = ParamList();
  executed_ = false;
  phase_ = Phase::Positional;
  if (positional_complete()) {
    const auto& spec = directive_spec(directive_);
    phase_ = spec.params ? Phase::ParamName : Phase::Done;
  }
  if (opts_.release_parsed_pages && off > next_release_) {
    // Keep resident memory small on huge files: parsed text is not read again
    // (locations only need the offsets; a diagnostic re-reads its line from the file).
    sm_.entry(file_).buffer->release_before(off - (uint64_t(1) << 20));
    next_release_ = off + (uint64_t(4) << 20);
  }
}

bool Parser::positional_complete() const {
  const auto& s = directive_spec(directive_);
  if (numbers_.size() < s.numbers) return false;
  if (strings_.size() < s.min_strings) return false;
  if (s.bare_word && bare_word_.empty()) return false;
  // MediumInterface takes an optional second name: only "complete" once it has the maximum.
  if (!s.params && strings_.size() < s.max_strings && s.max_strings > s.min_strings) return false;
  return true;
}

void Parser::on_string(std::string_view quoted, uint64_t off) {
  std::string_view body = quoted.substr(1, quoted.size() - 2);
  std::string value;
  if (body.find('\\') == std::string_view::npos) {
    value.assign(body);
  } else {
    value.reserve(body.size());
    for (size_t i = 0; i < body.size(); ++i) {
      char c = body[i];
      if (c != '\\') { value += c; continue; }
      if (lux() && body[i + 1] >= '0' && body[i + 1] <= '7') {  // LuxRender: \ooo
        int code = 0, digits = 0;
        while (digits < 3 && i + 1 < body.size() && body[i + 1] >= '0' && body[i + 1] <= '7')
          code = code * 8 + (body[++i] - '0'), ++digits;
        value += char(code);
        continue;
      }
      switch (body[++i]) {
        case 'b': value += '\b'; break;
        case 'f': value += '\f'; break;
        case 'n': value += '\n'; break;
        case 'r': value += '\r'; break;
        case 't': value += '\t'; break;
        default: value += body[i]; break;  // \\ \' \" (the grammar rejected the rest)
      }
    }
  }
  SourceLoc l = loc(off);
  const auto& spec = directive_spec(directive_);
  switch (phase_) {
    case Phase::Skip: return;
    case Phase::Idle: return error(l, fmt::format("string {} outside of any directive", describe_token(quoted)));
    case Phase::Positional:
      if (spec.max_strings > strings_.size() && numbers_.empty()) {
        strings_.push_back(std::move(value));
        string_locs_.push_back(l);
        if (directive_ == Directive::Include || directive_ == Directive::Import) {
          std::string name = strings_[0];
          phase_ = Phase::Done;
          executed_ = true;
          include(name, l, directive_ == Directive::Import);
          return;
        }
        if (positional_complete()) phase_ = spec.params ? Phase::ParamName : Phase::Done;
        return;
      }
      if (strings_.size() >= spec.min_strings && spec.max_strings > spec.min_strings && !spec.params) {
        // MediumInterface with one name: this string is the second name.
        strings_.push_back(std::move(value));
        phase_ = Phase::Done;
        return;
      }
      return error(l, fmt::format("{} expects {} here, not the string {}", spec.name,
                                  spec.numbers ? fmt::format("{} numbers", spec.numbers) : "a name",
                                  describe_token(quoted)));
    case Phase::ParamName: {
      // "type name"
      size_t a = value.find_first_not_of(" \t");
      size_t b = a == std::string::npos ? a : value.find_first_of(" \t", a);
      size_t c = b == std::string::npos ? b : value.find_first_not_of(" \t", b);
      if (a == std::string::npos || b == std::string::npos || c == std::string::npos)
        return error(l, fmt::format("expected a parameter declaration \"type name\", found {}", describe_token(quoted)));
      size_t d = value.find_first_of(" \t", c);
      std::string_view tname = std::string_view(value).substr(a, b - a);
      std::string_view pname = std::string_view(value).substr(c, d == std::string::npos ? d : d - c);
      if (d != std::string::npos && value.find_first_not_of(" \t", d) != std::string::npos)
        return error(l, fmt::format("parameter declaration {} has more than a type and a name", describe_token(quoted)));
      auto t = type_from_name(tname, signs_, l);
      if (!t) return error(l, fmt::format("unknown parameter type '{}' in {}", tname, describe_token(quoted)));
      Param p;
      p.type = *t;
      p.name = std::string(pname);
      if (tname != param_type_name(*t)) p.spelled_type = static_spelling(tname);
      p.loc = l;
      params_.add(std::move(p));
      phase_ = Phase::ParamValue;
      return;
    }
    case Phase::ParamValue:
      add_value_string(std::move(value), l);
      finish_param();
      phase_ = Phase::ParamName;
      return;
    case Phase::ParamArray: add_value_string(std::move(value), l); return;
    case Phase::PositionalArray:
      return error(l, fmt::format("{} expects numbers, not the string {}", spec.name, describe_token(quoted)));
    case Phase::Done:
      return error(l, fmt::format("unexpected string {} after {}", describe_token(quoted), spec.name));
  }
}

void Parser::on_number(std::string_view text, uint64_t off) {
  SourceLoc l = loc(off);
  const auto& spec = directive_spec(directive_);
  switch (phase_) {
    case Phase::Skip: return;
    case Phase::Idle: return error(l, fmt::format("number {} outside of any directive", describe_token(text)));
    case Phase::Positional:
    case Phase::PositionalArray: {
      if (spec.numbers == 0)
        return error(l, fmt::format("{} expects a quoted name here, not the number {}", spec.name, describe_token(text)));
      if (numbers_.size() >= spec.numbers)
        return error(l, fmt::format("{} takes {} numbers; {} is one too many", spec.name, spec.numbers, describe_token(text)));
      double v;
      if (!parse_double(text, v)) return error(l, fmt::format("number {} is out of range", describe_token(text)));
      // pbrt keeps transforms in single precision: beyond it a matrix entry would be infinite.
      if (std::fabs(v) > double(std::numeric_limits<float>::max()))
        return error(l, fmt::format("number {} overflows a float in {}", describe_token(text), spec.name));
      numbers_.push_back(v);
      positional_numbers_added();
      return;
    }
    case Phase::ParamName:
      return error(l, fmt::format("expected a parameter declaration \"type name\" in {}, found the number {}",
                                  spec.name, describe_token(text)));
    case Phase::ParamValue:
      add_value_number(text, l);
      finish_param();
      phase_ = Phase::ParamName;
      return;
    case Phase::ParamArray: add_value_number(text, l); return;
    case Phase::Done: return error(l, fmt::format("unexpected number {} after {}", describe_token(text), spec.name));
  }
}

void Parser::positional_numbers_added() {
  // Unbracketed positional numbers: the directive runs with its last one.
  if (phase_ == Phase::Positional && positional_complete()) {
    execute();
    if (phase_ != Phase::Skip) phase_ = Phase::Done;
  }
}

void Parser::on_bool(bool v, uint64_t off) {
  SourceLoc l = loc(off);
  if (phase_ == Phase::Skip) return;
  signs_.add(Dialect::PbrtV4, l, "bare bool");
  if (phase_ == Phase::ParamValue) {
    add_value_bool(v, l, false);
    finish_param();
    phase_ = Phase::ParamName;
  } else if (phase_ == Phase::ParamArray) {
    add_value_bool(v, l, false);
  } else {
    error(l, fmt::format("unexpected '{}'", v ? "true" : "false"));
  }
}

void Parser::on_active_target(std::string_view text, uint64_t off) {
  SourceLoc l = loc(off);
  if (phase_ == Phase::Skip) return;
  if (phase_ == Phase::Positional && directive_ == Directive::ActiveTransform) {
    bare_word_ = std::string(text);
    execute();
    if (phase_ != Phase::Skip) phase_ = Phase::Done;
    return;
  }
  error(l, fmt::format("unexpected '{}' (only ActiveTransform takes it)", text));
}

void Parser::on_array(bool open, uint64_t off) {
  SourceLoc l = loc(off);
  const auto& spec = directive_spec(directive_);
  if (phase_ == Phase::Skip) return;
  if (open) {
    if (phase_ == Phase::ParamValue) { phase_ = Phase::ParamArray; return; }
    if (phase_ == Phase::Positional && spec.numbers && numbers_.empty()) { phase_ = Phase::PositionalArray; return; }
    if (phase_ == Phase::ParamArray || phase_ == Phase::PositionalArray) return error(l, "nested '[' is not allowed");
    return error(l, fmt::format("unexpected '[' in {}", spec.name));
  }
  if (phase_ == Phase::ParamArray) {
    Param& p = params_.items().back();
    if (p.value_count() == 0) {
      diags_.error(Group::Invalid, p.loc, p.name, fmt::format("parameter '{}' has no values", p.name));
      params_.items().pop_back();
    } else {
      finish_param();
    }
    phase_ = Phase::ParamName;
    return;
  }
  if (phase_ == Phase::PositionalArray) {
    if (numbers_.size() != spec.numbers)
      return error(l, fmt::format("{} takes {} numbers, found {}", spec.name, spec.numbers, numbers_.size()));
    phase_ = spec.params ? Phase::ParamName : Phase::Done;
    execute();
    if (phase_ != Phase::Skip) phase_ = Phase::Done;
    return;
  }
  error(l, "unexpected ']'");
}

void Parser::on_unknown_word(std::string_view text, uint64_t off) {
  SourceLoc l = loc(off);
  std::string hint;
  if (text == "True" || text == "False" || text == "TRUE" || text == "FALSE")
    hint = " (booleans are written true or false)";
  else if (!text.empty() && std::isupper(uint8_t(text[0])))
    hint = " (directives are case-sensitive; not a pbrt-v3 or pbrt-v4 directive)";
  // An unknown directive aborts the statement before it too: report, then skip to the next keyword.
  finish_statement();
  diags_.error(Group::Syntax, l, {}, fmt::format("unknown directive {}{}", describe_token(text), hint));
  phase_ = Phase::Skip;
}

// ---------------------------------------------------------------------------------------
// Parameter values

void Parser::add_value_number(std::string_view text, SourceLoc l) {
  Param& p = params_.items().back();
  switch (p.type) {
    case ParamType::Integer: {
      int32_t v;
      if (parse_int(text, v)) { p.ints.push_back(v); return; }
      float f;
      if (parse_float(text, f))
        diags_.error(Group::Invalid, l, p.name, fmt::format("integer parameter '{}' given the non-integer value {}", p.name, text));
      else
        diags_.error(Group::Invalid, l, p.name, fmt::format("integer {} is out of range for parameter '{}'", text, p.name));
      return;
    }
    case ParamType::Bool:
    case ParamType::String:
    case ParamType::Texture:
      diags_.error(Group::Invalid, l, p.name, fmt::format("{} parameter '{}' given the number {}", param_type_name(p.type), p.name, text));
      return;
    case ParamType::Spectrum:
      if (!p.strings.empty()) {
        diags_.error(Group::Invalid, l, p.name, fmt::format("spectrum parameter '{}' mixes names and numbers", p.name));
        return;
      }
      [[fallthrough]];
    default: {
      float v;
      if (!parse_float(text, v)) {
        diags_.error(Group::Invalid, l, p.name, fmt::format("number {} overflows a float in parameter '{}'", text, p.name));
        return;
      }
      p.floats.push_back(v);
    }
  }
}

void Parser::add_value_string(std::string value, SourceLoc l) {
  Param& p = params_.items().back();
  switch (p.type) {
    case ParamType::String:
    case ParamType::Texture: p.strings.push_back(std::move(value)); return;
    case ParamType::Spectrum:
      if (!p.floats.empty()) {
        diags_.error(Group::Invalid, l, p.name, fmt::format("spectrum parameter '{}' mixes names and numbers", p.name));
        return;
      }
      p.strings.push_back(std::move(value));
      return;
    case ParamType::Bool:
      if (value == "true" || value == "false") {
        signs_.add(Dialect::PbrtV3, l, "quoted bool");
        add_value_bool(value == "true", l, true);
        return;
      }
      diags_.error(Group::Invalid, l, p.name, fmt::format("bool parameter '{}' given \"{}\" (expected true or false)", p.name, value));
      return;
    default:
      if (lux() && p.value_count() == 0 && (p.type == ParamType::Float || p.type == ParamType::Rgb)) {
        // LuxRender: a name where a value goes refers to a texture ("color Kd" "wood").
        p.type = ParamType::Texture;
        p.spelled_type = {};
        p.strings.push_back(std::move(value));
        return;
      }
      diags_.error(Group::Invalid, l, p.name,
                   fmt::format("{} parameter '{}' given the string \"{}\"", param_type_name(p.type), p.name, value));
  }
}

void Parser::add_value_bool(bool v, SourceLoc l, bool quoted) {
  Param& p = params_.items().back();
  if (p.type != ParamType::Bool) {
    diags_.error(Group::Invalid, l, p.name, fmt::format("{} parameter '{}' given a bool", param_type_name(p.type), p.name));
    return;
  }
  p.ints.push_back(int32_t(v));
}

void Parser::finish_param() {
  Param& p = params_.items().back();
  int arity = param_type_arity(p.type);
  if (arity > 1 && p.floats.size() % size_t(arity) != 0) {
    diags_.error(Group::Invalid, p.loc, p.name,
                 fmt::format("{} parameter '{}' has {} values, not a multiple of {}", param_type_name(p.type), p.name,
                             p.floats.size(), arity));
  }
  if (p.type == ParamType::Spectrum && !p.floats.empty() && p.floats.size() % 2 != 0)
    diags_.error(Group::Invalid, p.loc, p.name,
                 fmt::format("sampled spectrum '{}' has an odd number of values ({}): expected wavelength/value pairs",
                             p.name, p.floats.size()));
  if (p.value_count() == 0) params_.items().pop_back();  // its values were all invalid (reported)
  // pbrt: a later parameter of the same name replaces an earlier one.
  else if (params_.size() > 1) {
    auto& items = params_.items();
    for (size_t i = 0; i + 1 < items.size(); ++i)
      if (items[i].name == items.back().name) {
        diags_.warning(Group::Redefinition, items.back().loc, items.back().name,
                       fmt::format("parameter '{}' given twice; the last one is used", items.back().name));
        items.erase(items.begin() + long(i));
        break;
      }
  }
}

// ---------------------------------------------------------------------------------------
// Statements

void Parser::finish_statement() {
  if (directive_ == Directive::None) { phase_ = Phase::Idle; return; }
  const auto& spec = directive_spec(directive_);
  switch (phase_) {
    case Phase::Skip: break;
    case Phase::Positional:
    case Phase::PositionalArray: {
      std::string want = spec.numbers ? fmt::format("{} numbers", spec.numbers)
                         : spec.bare_word ? "StartTime, EndTime or All"
                                          : fmt::format("{} name{}", spec.min_strings, spec.min_strings > 1 ? "s" : "");
      if (spec.max_strings > spec.min_strings && strings_.size() >= spec.min_strings) {
        execute();  // MediumInterface with one name
        break;
      }
      diags_.error(Group::Syntax, directive_loc_, {},
                   fmt::format("{} expects {}{}", spec.name, want,
                               numbers_.empty() && strings_.empty() ? "" : fmt::format(", found {}", numbers_.size() + strings_.size())));
      break;
    }
    case Phase::ParamValue: {
      auto& p = params_.items().back();
      diags_.error(Group::Syntax, p.loc, {}, fmt::format("parameter '{}' has no value", p.name));
      break;
    }
    case Phase::ParamArray: {
      auto& p = params_.items().back();
      diags_.error(Group::Syntax, p.loc, {}, fmt::format("missing ']' after the values of parameter '{}'", p.name));
      break;
    }
    case Phase::ParamName: execute(); break;
    case Phase::Done:
      // Directives whose last argument was a number ran when it arrived.
      if (!executed_) execute();
      break;
    case Phase::Idle: break;
  }
  directive_ = Directive::None;
  phase_ = Phase::Idle;
}

void Parser::include(const std::string& name, SourceLoc l, bool is_import) {
  if (is_import) signs_.add(Dialect::PbrtV4, directive_loc_, "Import");
  if (int(include_stack_.size()) > opts_.max_include_depth)
    diags_.fatal(Group::Io, l, fmt::format("Include nesting deeper than {} files", opts_.max_include_depth));
  fs::path p(name);
  // pbrt resolves relative names against the main file's folder, also in nested includes.
  if (p.is_relative()) p = fs::path(search_dir_) / p;
  if (!opts_.reads.allows(p)) {
    diags_.error(Group::Io, l, name, opts_.reads.refusal(name, p));
    return;
  }
  std::error_code ec;
  std::string canon = fs::weakly_canonical(p, ec).string();
  for (auto& open : include_stack_)
    if (open == canon) diags_.fatal(Group::Io, l, fmt::format("Include cycle: \"{}\" includes itself", name));
  LoadResult r = load_file(p.string(), opts_.max_gzip_bytes);
  if (!r.buffer) {
    diags_.error(Group::Io, l, name, fmt::format("cannot read included file \"{}\": {}", name, r.error));
    return;
  }
  uint32_t id = sm_.add(p.string(), name, r.buffer, directive_loc_);
  include_stack_.push_back(canon);
  if (is_import) {
    // pbrt-v4 parses an imported file with a copy of the graphics state: its transforms,
    // materials and attributes do not come back; its definitions and shapes do (named
    // materials and textures are global in v4, which the fallback lookup gives).
    if (!in_world_)
      diags_.error(Group::Invalid, directive_loc_, "Import", "Import is only allowed inside the world block");
    const SourceLoc at = directive_loc_;
    push_state(BlockKind::Attribute, at);
    parse_file(id);
    finish_statement();  // an imported file's last statement ends with it
    pop_state(BlockKind::Attribute, at);
  } else {
    parse_file(id);
  }
  include_stack_.pop_back();
}

}  // namespace scenec::pbrt

namespace scenec::pbrt {

bool parse_file(const std::string& path, Scene& scene, SourceManager& sm, DiagnosticEngine& diags,
                const FrontendOptions& opts) {
  LoadResult r = load_file(path, opts.max_gzip_bytes, FileKind::Named);
  if (!r.buffer) {
    diags.error(Group::Io, {}, path, fmt::format("cannot read \"{}\": {}", path, r.error));
    return false;
  }
  uint32_t id = sm.add(path, path, r.buffer);
  Parser p(scene, sm, diags, opts);
  return p.run(id);
}

bool parse_string(std::string text, const std::string& name, Scene& scene, SourceManager& sm,
                  DiagnosticEngine& diags, const FrontendOptions& opts) {
  uint32_t id = sm.add(name, name, make_string_buffer(std::move(text)));
  Parser p(scene, sm, diags, opts);
  return p.run(id);
}

}  // namespace scenec::pbrt
