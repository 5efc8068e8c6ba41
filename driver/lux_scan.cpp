#include "driver/lux_scan.hpp"

#include "ir/diagnostics.hpp"
#include "ir/source_manager.hpp"

namespace scenec {
namespace {

class Glass2Scan final : public pbrt::WindowSink {
 public:
  explicit Glass2Scan(Glass2Indices& out) : out_(out) {}
  void window(Scene& w) override { find_glass2_indices(w, out_); }
  void materials_moved(const std::vector<uint32_t>&) override {}
  void abandon() override {}  // a forced dialect is never abandoned

 private:
  Glass2Indices& out_;
};

}  // namespace

bool scan_lux_glass2(const Options& o, pbrt::FrontendOptions fo, Glass2Indices& out) {
  Glass2Scan scan(out);
  fo.windows = &scan;
  fo.window_entities = o.stream_window;
  SourceManager sm;
  Scene last;
  DiagnosticEngine diags(o.diag);
  const bool ok = pbrt::parse_file(o.input, last, sm, diags, fo);
  find_glass2_indices(last, out);  // what the parser holds at the end
  return ok;
}

}  // namespace scenec
