// pbrt to pbrt, window by window (pbrt::WindowSink): each window the parser hands over is
// converted by the same passes as a whole scene and printed at once (or only checked, with
// --lint), so that a big scene is never held whole; to LuxRender the same, with the
// header printed last (it depends on every window). pbrt to Mitsuba: each window goes
// through the pbrt passes and its PLY meshes are written at once; the rest (no mesh data)
// is merged, converted and printed at the end. The output files appear only when the
// whole conversion succeeded.
#pragma once
#include <condition_variable>
#include <deque>
#include <exception>
#include <filesystem>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <thread>
#include <vector>

#include "backend/output_sink.hpp"
#include "backend/pbrt/pbrt_writer.hpp"
#include "driver/asset_files.hpp"
#include "driver/window_merge.hpp"
#include "driver/progress_line.hpp"
#include "driver/options.hpp"
#include "frontend/pbrt/pbrt_frontend.hpp"
#include "passes/lux_to_pbrt.hpp"
#include "passes/pass_manager.hpp"

namespace scenec {

// With big entities and two threads or more, a worker converts and prints window N while
// the parser reads window N+1 (at most two windows wait); otherwise each window is
// converted when it comes.
// Either way the windows are converted in order by one thread, so the output is the same.
class StreamedConversion final : public pbrt::WindowSink {
 public:
  StreamedConversion(const Options& o, DiagnosticEngine& diags, SourceManager& sm, PhaseTimer& timer,
                     std::filesystem::path input, std::filesystem::path out_path, ProgressLine& progress,
                     AssetTally& tally)
      : o_(o), diags_(diags), pass_diags_(o.diag), sm_(sm), timer_(timer), input_(std::move(input)),
        out_path_(std::move(out_path)), progress_(progress), tally_(tally) {}
  ~StreamedConversion() override { stop_worker(); }

  void window(Scene& w) override;
  void materials_moved(const std::vector<uint32_t>& old_to_new) override;
  void abandon() override { abandoned_ = true; }
  // A LuxRender file's glass2 indices, scanned before (driver/lux_scan.hpp).
  void set_lux_glass2(const Glass2Indices* g) { lux_glass2_ = g; }

  bool abandoned() const { return abandoned_; }
  bool started() const { return windows_ > 0; }
  // The last window (what the parser holds at the end), then every file closed and
  // published. Returns false with `error` set on an I/O failure; input errors leave
  // nothing written and return true.
  bool finish(Scene& last, std::string& error);

 private:
  struct Task {
    std::unique_ptr<Scene> window;   // a window to convert, or
    std::vector<uint32_t> moved;     // the material indices of the next window
  };
  void run(Task& t);
  void convert(Scene& w);
  void push(Task t);
  void worker_loop();
  void stop_worker();

  const Options& o_;
  DiagnosticEngine& diags_;
  // The passes report here, and these join the parser's diagnostics only when the whole
  // parse succeeded: a failed parse reports what it reports without streaming (no pass
  // runs then), whichever windows had been converted.
  DiagnosticEngine pass_diags_;
  SourceManager& sm_;
  PhaseTimer& timer_;
  std::filesystem::path input_, out_path_;
  ProgressLine& progress_;
  AssetTally& tally_;
  std::optional<PassManager> passes_;
  // pbrt to Mitsuba (merges_windows): the passes after the windows, and what
  // they run on.
  bool merged_ = false;
  std::optional<PassManager> merged_passes_;
  WindowMerge merge_;
  OutputSink out_;
  OutputSink body_;  // LuxRender: the world, until its header is known
  std::optional<PbrtStreamWriter> writer_;
  std::vector<std::unique_ptr<OutputSink>> files_;  // meshes and assets
  std::set<std::string> referenced_;  // the files every window names (Scene::referenced_files)
  std::string error_;
  Dialect source_ = Dialect::PbrtV3;
  size_t windows_ = 0;
  bool abandoned_ = false;
  bool threaded_ = false;  // decided by the first window
  const Glass2Indices* lux_glass2_ = nullptr;

  std::thread worker_;
  std::exception_ptr worker_error_;  // what the worker threw: thrown again on this thread
  PhaseTimer worker_timer_;
  std::mutex mutex_;
  std::condition_variable changed_;
  std::deque<Task> queue_;
  std::vector<std::unique_ptr<Scene>> converted_;  // to be freed by the parser's thread
  bool closing_ = false;
};

}  // namespace scenec
