#include "ir/diagnostics.hpp"

#include <algorithm>
#include <array>

#include <fmt/format.h>

#include "ir/source_manager.hpp"

namespace scenec {
namespace {

constexpr std::array<std::pair<Group, std::string_view>, 9> kGroupNames{{
    {Group::Syntax, "syntax"},
    {Group::Invalid, "invalid"},
    {Group::Io, "io"},
    {Group::Unsupported, "unsupported"},
    {Group::Approximated, "approximated"},
    {Group::UnusedParameter, "unused-parameter"},
    {Group::Deprecated, "deprecated"},
    {Group::Assumption, "assumption"},
    {Group::Redefinition, "redefinition"},
}};

// JSON string escaping (RFC 8259): quotes, backslash and control characters.
std::string json_escape(std::string_view s) {
  std::string out;
  out.reserve(s.size() + 2);
  for (unsigned char c : s) {
    switch (c) {
      case '"': out += "\\\""; break;
      case '\\': out += "\\\\"; break;
      case '\n': out += "\\n"; break;
      case '\r': out += "\\r"; break;
      case '\t': out += "\\t"; break;
      default:
        if (c < 0x20) out += fmt::format("\\u{:04x}", c);
        else out += char(c);
    }
  }
  return out;
}

}  // namespace

std::string_view group_name(Group g) {
  for (auto& [grp, name] : kGroupNames)
    if (grp == g) return name;
  return "?";
}

std::optional<Group> group_from_name(std::string_view name) {
  for (auto& [grp, n] : kGroupNames)
    if (n == name) return grp;
  return std::nullopt;
}

std::string_view severity_name(Severity s) {
  switch (s) {
    case Severity::Note: return "note";
    case Severity::Warning: return "warning";
    case Severity::Error: return "error";
  }
  return "?";
}

namespace {
thread_local Subject t_subject = Subject::None;
}

SubjectScope::SubjectScope(Subject s) : outer_(t_subject) { t_subject = s; }
SubjectScope::~SubjectScope() { t_subject = outer_; }

bool DiagnosticEngine::report(Diagnostic d) {
  if (d.subject == Subject::None) d.subject = t_subject;
  // A message quotes names from the input; a hostile one (a 30 MB file name) is cut.
  constexpr size_t kMaxMessage = 2000;
  if (d.message.size() > kMaxMessage)
    d.message = d.message.substr(0, kMaxMessage / 2) + fmt::format(" [... {} bytes ...] ", d.message.size() - kMaxMessage) +
                d.message.substr(d.message.size() - kMaxMessage / 2);
  if (opts_.exact_materials && d.subject == Subject::Material && d.severity == Severity::Warning &&
      (d.group == Group::Approximated || d.group == Group::Unsupported)) {
    d.severity = Severity::Error;
    d.message += " (--materials=exact: no exact equivalent)";
  }
  // Errors are never disabled: -Wno- only silences warnings and notes.
  if (d.severity != Severity::Error && opts_.disabled.count(d.group)) return false;
  std::lock_guard lock(mutex_);
  if (!seen_.emplace(d.group, d.key.empty() ? d.message : d.key, d.loc).second) return false;
  list_.push_back(std::move(d));
  return true;
}

bool DiagnosticEngine::error(Group g, SourceLoc loc, std::string key, std::string message) {
  return report({Severity::Error, g, loc, std::move(key), std::move(message), {}});
}
bool DiagnosticEngine::warning(Group g, SourceLoc loc, std::string key, std::string message) {
  return report({Severity::Warning, g, loc, std::move(key), std::move(message), {}});
}
bool DiagnosticEngine::note(Group g, SourceLoc loc, std::string key, std::string message) {
  return report({Severity::Note, g, loc, std::move(key), std::move(message), {}});
}

void DiagnosticEngine::fatal(Group g, SourceLoc loc, std::string message) {
  std::string what = message;
  report({Severity::Error, g, loc, {}, std::move(message), {}});
  throw FatalError(what);
}

bool DiagnosticEngine::is_error(const Diagnostic& d) const {
  if (d.severity == Severity::Error) return true;
  if (d.severity == Severity::Warning && (opts_.werror || opts_.werror_groups.count(d.group)))
    return true;
  return false;
}

size_t DiagnosticEngine::error_count() const {
  std::lock_guard lock(mutex_);
  return size_t(std::count_if(list_.begin(), list_.end(), [&](auto& d) { return is_error(d); }));
}

size_t DiagnosticEngine::warning_count() const {
  std::lock_guard lock(mutex_);
  return size_t(std::count_if(list_.begin(), list_.end(), [&](auto& d) {
    return d.severity == Severity::Warning && !is_error(d);
  }));
}

std::vector<const Diagnostic*> DiagnosticEngine::sorted() const {
  std::vector<const Diagnostic*> v;
  v.reserve(list_.size());
  for (auto& d : list_) v.push_back(&d);
  std::stable_sort(v.begin(), v.end(), [](const Diagnostic* a, const Diagnostic* b) {
    // Diagnostics without a location (whole-scene facts) come first.
    if (a->loc.valid() != b->loc.valid()) return !a->loc.valid();
    return a->loc < b->loc;
  });
  return v;
}

std::string DiagnosticEngine::render_text(const SourceManager& sm, bool color) const {
  std::string out;
  for (const Diagnostic* d : sorted()) {
    if (d->severity == Severity::Note && !opts_.show_notes) continue;
    const bool err = is_error(*d);
    std::string_view sev = err ? "error" : severity_name(d->severity);
    std::string where = d->loc.valid() ? sm.format(d->loc) + ": " : std::string("scenec: ");
    std::string flag;
    // An I/O error is no warning group; a missing asset is a warning -Wno-io silences.
    if (d->group != Group::Syntax && !(d->group == Group::Io && d->severity == Severity::Error))
      flag = fmt::format(" [-W{}{}]", err && d->severity != Severity::Error ? "error=" : "",
                         group_name(d->group));
    if (color) {
      const char* c = err ? "\x1b[1;31m" : d->severity == Severity::Warning ? "\x1b[1;35m" : "\x1b[1;36m";
      out += fmt::format("\x1b[1m{}\x1b[0m{}{}:\x1b[0m {}{}\n", where, c, sev, d->message, flag);
    } else {
      out += fmt::format("{}{}: {}{}\n", where, sev, d->message, flag);
    }
    if (err && d->loc.valid()) {
      std::string_view line = sm.line_text(d->loc);
      LineCol lc = sm.line_col(d->loc);
      // A long line (a mesh on one line, 30 MB of attribute) is shown around the column.
      constexpr size_t kShown = 160;
      size_t col = lc.col;  // 1-based, within what is shown
      std::string prefix;
      if (line.size() > kShown) {
        const size_t from = col > kShown / 2 ? std::min(col - 1 - kShown / 2, line.size() - std::min(line.size(), kShown)) : 0;
        line = line.substr(from, kShown);
        col -= from;
        if (from) prefix = "...", col += 3;
      }
      out += fmt::format("  {}{}\n  ", prefix, line);
      const std::string shown = prefix + std::string(line);
      // Keep tabs so the caret lines up under the offending column.
      for (size_t i = 1; i < col && i - 1 < shown.size(); ++i) out += shown[i - 1] == '\t' ? '\t' : ' ';
      out += "^\n";
    }
    for (auto& [nloc, ntext] : d->notes)
      out += fmt::format("{}: note: {}\n", nloc.valid() ? sm.format(nloc) : std::string("scenec"), ntext);
    // Where the file was included from, innermost first.
    if (err && d->loc.valid()) {
      SourceLoc inc = sm.entry(d->loc.file).included_from;
      while (inc.valid()) {
        out += fmt::format("{}: note: included from here\n", sm.format(inc));
        inc = sm.entry(inc.file).included_from;
      }
    }
  }
  return out;
}

std::string DiagnosticEngine::render_json(const SourceManager& sm) const {
  std::string out = "{\n  \"diagnostics\": [";
  bool first = true;
  for (const Diagnostic* d : sorted()) {
    if (d->severity == Severity::Note && !opts_.show_notes) continue;
    out += first ? "\n" : ",\n";
    first = false;
    LineCol lc = sm.line_col(d->loc);
    std::string file = d->loc.valid() ? sm.entry(d->loc.file).display_name : "";
    out += fmt::format(
        "    {{\"severity\": \"{}\", \"group\": \"{}\", \"file\": \"{}\", \"line\": {}, \"column\": {}, "
        "\"key\": \"{}\", \"message\": \"{}\"}}",
        is_error(*d) ? "error" : severity_name(d->severity), group_name(d->group), json_escape(file),
        lc.line, lc.col, json_escape(d->key), json_escape(d->message));
  }
  out += fmt::format("\n  ],\n  \"errors\": {},\n  \"warnings\": {}\n}}\n", error_count(), warning_count());
  return out;
}

std::string DiagnosticEngine::summary() const {
  size_t e = error_count(), w = warning_count();
  if (e == 0 && w == 0) return {};
  std::string s;
  if (w) s += fmt::format("{} warning{}", w, w == 1 ? "" : "s");
  if (e) s += fmt::format("{}{} error{}", w ? " and " : "", e, e == 1 ? "" : "s");
  return s + " generated.\n";
}

}  // namespace scenec
