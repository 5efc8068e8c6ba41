// Diagnostics, as a compiler reports them: a severity, a group that -W flags select, a
// message and the source location it is about. One message per (group, key, location);
// a summary at the end; text or JSON.
#pragma once
#include <cstdint>
#include <map>
#include <optional>
#include <mutex>
#include <set>
#include <stdexcept>
#include <string>
#include <string_view>
#include <tuple>
#include <vector>

#include "ir/source_loc.hpp"

namespace scenec {

class SourceManager;

enum class Severity : uint8_t { Note, Warning, Error };

// The groups a user can name in -W<group> / -Wno-<group>.
enum class Group : uint8_t {
  Syntax,           // the text cannot be parsed (always an error)
  Invalid,          // a value a renderer would reject (an error)
  Io,               // a file cannot be read or written (an error)
  Unsupported,      // the target cannot express it: dropped
  Approximated,     // converted to the nearest equivalent
  UnusedParameter,  // an input parameter nothing reads
  Deprecated,       // old syntax read and upgraded
  Assumption,       // the compiler had to guess (e.g. the pbrt version of a file)
  Redefinition,     // a name defined twice
};

std::string_view group_name(Group g);
std::optional<Group> group_from_name(std::string_view name);
std::string_view severity_name(Severity s);

// What a diagnostic is about, when a pass says so (SubjectScope): --materials=exact turns
// every material that is not carried exactly into an error.
enum class Subject : uint8_t { None, Material };

struct Diagnostic {
  Severity severity = Severity::Warning;
  Group group = Group::Invalid;
  SourceLoc loc;
  std::string key;      // what the message is about (a parameter or plugin name): for de-duplication
  std::string message;
  std::vector<std::pair<SourceLoc, std::string>> notes;  // extra located lines ("defined here")
  Subject subject = Subject::None;  // set from the reporting thread's SubjectScope
};

// Thrown after a fatal error was reported: parsing cannot go on.
struct FatalError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct DiagnosticOptions {
  std::set<Group> disabled;        // -Wno-<group>
  bool werror = false;             // -Werror: warnings count as errors
  std::set<Group> werror_groups;   // -Werror=<group>
  bool show_notes = true;          // stand-alone notes (notes attached to a diagnostic always show)
  // --materials=exact: a material the target cannot express exactly (an approximated or
  // dropped part) is an error, not a warning: nothing is written then.
  bool exact_materials = false;
};

// While alive, the diagnostics this thread reports are about `s` (a pass converting one
// material opens one; nested scopes restore the outer subject).
class SubjectScope {
 public:
  explicit SubjectScope(Subject s);
  ~SubjectScope();
  SubjectScope(const SubjectScope&) = delete;
  SubjectScope& operator=(const SubjectScope&) = delete;

 private:
  Subject outer_;
};

class DiagnosticEngine {
 public:
  explicit DiagnosticEngine(DiagnosticOptions opts = {}) : opts_(std::move(opts)) {}

  // Records a diagnostic; returns false when it was a duplicate or is disabled.
  bool report(Diagnostic d);
  bool error(Group g, SourceLoc loc, std::string key, std::string message);
  bool warning(Group g, SourceLoc loc, std::string key, std::string message);
  bool note(Group g, SourceLoc loc, std::string key, std::string message);
  // Reports an error and throws FatalError.
  [[noreturn]] void fatal(Group g, SourceLoc loc, std::string message);

  const std::vector<Diagnostic>& all() const { return list_; }
  size_t error_count() const;    // includes warnings promoted by -Werror
  size_t warning_count() const;  // warnings not promoted
  bool is_error(const Diagnostic& d) const;
  void clear() { list_.clear(); seen_.clear(); }
  // Reports every diagnostic of `other`, in its order (duplicates dropped as usual).
  void merge(const DiagnosticEngine& other) {
    for (const Diagnostic& d : other.all()) report(d);
  }
  DiagnosticOptions& options() { return opts_; }

  // Sorted by location (file order, offset), then by insertion.
  std::vector<const Diagnostic*> sorted() const;
  // `file:line:col: warning: message [-Wgroup]`, with the line and a caret for errors.
  std::string render_text(const SourceManager& sm, bool color = false) const;
  std::string render_json(const SourceManager& sm) const;
  std::string summary() const;

 private:
  DiagnosticOptions opts_;
  std::vector<Diagnostic> list_;
  std::set<std::tuple<Group, std::string, SourceLoc>> seen_;
  // A streamed conversion reports from the parser and from the thread converting the
  // previous window at the same time.
  mutable std::mutex mutex_;
};

}  // namespace scenec
