#include <doctest/doctest.h>

#include <thread>

#include "ir/diagnostics.hpp"
#include "ir/source_manager.hpp"

using namespace scenec;

TEST_CASE("one diagnostic per (group, key, location)") {
  SourceManager sm;
  uint32_t f = sm.add("a.pbrt", "a.pbrt", make_string_buffer("Shape \"x\"\n  Foo\n"));
  DiagnosticEngine d;
  CHECK(d.warning(Group::UnusedParameter, {f, 0}, "radius", "\"radius\": unused parameter"));
  CHECK_FALSE(d.warning(Group::UnusedParameter, {f, 0}, "radius", "\"radius\": unused parameter"));
  CHECK(d.warning(Group::UnusedParameter, {f, 3}, "radius", "\"radius\": unused parameter"));
  CHECK(d.all().size() == 2);
}

TEST_CASE("text rendering: file:line:col, caret under the column, group flag") {
  SourceManager sm;
  uint32_t f = sm.add("a.pbrt", "a.pbrt", make_string_buffer("Shape \"x\"\n  Foo 1\n"));
  DiagnosticEngine d;
  d.error(Group::Syntax, {f, 12}, {}, "unknown directive 'Foo'");
  d.warning(Group::Approximated, {f, 0}, "x", "approximated");
  std::string t = d.render_text(sm);
  CHECK(t.find("a.pbrt:1:1: warning: approximated [-Wapproximated]") != std::string::npos);
  CHECK(t.find("a.pbrt:2:3: error: unknown directive 'Foo'\n    Foo 1\n    ^\n") != std::string::npos);
  CHECK(d.summary() == "1 warning and 1 error generated.\n");
}

TEST_CASE("-Wno- silences a group, -Werror promotes warnings") {
  DiagnosticOptions o;
  o.disabled.insert(Group::Deprecated);
  o.werror_groups.insert(Group::Unsupported);
  DiagnosticEngine d(o);
  CHECK_FALSE(d.warning(Group::Deprecated, {}, "a", "old"));
  d.warning(Group::Unsupported, {}, "b", "dropped");
  d.warning(Group::Approximated, {}, "c", "close");
  CHECK(d.error_count() == 1);
  CHECK(d.warning_count() == 1);
  // Errors cannot be disabled.
  DiagnosticOptions o2;
  o2.disabled.insert(Group::Invalid);
  DiagnosticEngine d2(o2);
  CHECK(d2.error(Group::Invalid, {}, "x", "bad"));
}

TEST_CASE("--materials=exact: approximations reported inside a material's scope are errors") {
  DiagnosticOptions o;
  o.exact_materials = true;
  DiagnosticEngine d(o);
  d.warning(Group::Approximated, {}, "a", "a light, approximated");  // no scope: stays a warning
  {
    SubjectScope about(Subject::Material);
    d.warning(Group::Approximated, {}, "b", "a material, approximated");
    d.warning(Group::Unsupported, {}, "c", "a material's parameter, dropped");
    d.warning(Group::UnusedParameter, {}, "d", "unused by the source renderer");  // not a loss of the conversion
    {
      SubjectScope inner(Subject::None);
      d.warning(Group::Approximated, {}, "e", "inside, about something else");
    }
    d.warning(Group::Approximated, {}, "f", "the material again");  // the outer scope is back
    // Another thread (a streamed conversion's parser) has its own subject.
    std::thread([&] { d.warning(Group::Approximated, {}, "g", "other thread"); }).join();
  }
  d.warning(Group::Approximated, {}, "h", "after the scope");
  std::vector<std::string> errors;
  for (const Diagnostic& x : d.all())
    if (x.severity == Severity::Error) errors.push_back(x.key);
  CHECK(errors == std::vector<std::string>{"b", "c", "f"});
  CHECK(d.all()[1].message.find("--materials=exact") != std::string::npos);
  // Without the switch the same scope changes nothing.
  DiagnosticEngine n;
  {
    SubjectScope about(Subject::Material);
    n.warning(Group::Approximated, {}, "b", "a material, approximated");
  }
  CHECK(n.error_count() == 0);
  CHECK(n.all()[0].subject == Subject::Material);
}

TEST_CASE("JSON rendering escapes and counts") {
  SourceManager sm;
  uint32_t f = sm.add("a.pbrt", "a \"b\".pbrt", make_string_buffer("x\n"));
  DiagnosticEngine d;
  d.warning(Group::Unsupported, {f, 0}, "k", "say \"hi\"\n");
  std::string j = d.render_json(sm);
  CHECK(j.find("\"file\": \"a \\\"b\\\".pbrt\"") != std::string::npos);
  CHECK(j.find("\"message\": \"say \\\"hi\\\"\\n\"") != std::string::npos);
  CHECK(j.find("\"warnings\": 1") != std::string::npos);
}
