#include "driver/streamed_conversion.hpp"

#include "driver/conversion_steps.hpp"

namespace scenec {

namespace {
constexpr size_t kMaxWaiting = 2;  // windows read but not yet converted
}

void StreamedConversion::window(Scene& w) {
  if (windows_++ == 0) {
    // A worker thread pays off for big entities (meshes: the parse of one window overlaps
    // the printing of the last). For many small ones it does not: the data the parser
    // just wrote has to move to the other core's cache, and the two threads contend for
    // the allocator (measured on the benchmark's 100k-block scene: 1.4x slower).
    size_t values = 0;
    for (auto& sh : w.shapes)
      for (auto& q : sh.params.items()) values += q.value_count();
    threaded_ = o_.threads >= 2 && !w.shapes.empty() && values / w.shapes.size() >= 256;
  }
  push({std::make_unique<Scene>(std::move(w)), {}});
  // Converted windows are freed here, on the thread that allocated them, not on the
  // worker (that would take the parser's malloc arena lock for every free).
  std::vector<std::unique_ptr<Scene>> done;
  {
    std::lock_guard lock(mutex_);
    done.swap(converted_);
  }
}

void StreamedConversion::materials_moved(const std::vector<uint32_t>& old_to_new) { push({nullptr, old_to_new}); }

void StreamedConversion::push(Task t) {
  if (!threaded_) {
    run(t);
    return;
  }
  if (!worker_.joinable()) worker_ = std::thread([this] { worker_loop(); });
  std::unique_lock lock(mutex_);
  changed_.wait(lock, [&] { return queue_.size() < kMaxWaiting * 2 || worker_error_; });  // a window and its remap each
  if (worker_error_) std::rethrow_exception(worker_error_);
  queue_.push_back(std::move(t));
  changed_.notify_all();
}

void StreamedConversion::worker_loop() {
  for (;;) {
    Task t;
    {
      std::unique_lock lock(mutex_);
      changed_.wait(lock, [&] { return closing_ || !queue_.empty(); });
      if (queue_.empty()) return;
      t = std::move(queue_.front());
      queue_.pop_front();
      changed_.notify_all();
    }
    try {
      run(t);
    } catch (...) {  // std::bad_alloc, say: the parser's thread throws it again (push, finish)
      std::lock_guard lock(mutex_);
      worker_error_ = std::current_exception();
      queue_.clear();
      changed_.notify_all();
      return;
    }
  }
}

void StreamedConversion::stop_worker() {
  if (!worker_.joinable()) return;
  {
    std::lock_guard lock(mutex_);
    closing_ = true;
    changed_.notify_all();
  }
  worker_.join();
  timer_.merge(worker_timer_);
}

void StreamedConversion::run(Task& t) {
  if (t.window) {
    convert(*t.window);
    if (threaded_) {
      std::lock_guard lock(mutex_);
      converted_.push_back(std::move(t.window));
    }
  } else if (merged_) {
    merge_.materials_moved(t.moved);
  } else if (writer_) {
    writer_->materials_moved(t.moved);
  }
}

void StreamedConversion::convert(Scene& w) {
  PhaseTimer& timer = threaded_ ? worker_timer_ : timer_;
  if (!passes_) {
    source_ = w.dialect;  // before the passes change it
    passes_.emplace();
    merged_ = merges_windows(o_);
    add_conversion_passes(*passes_, o_, false, w.dialect, sm_, input_, out_path_,
                          merged_ ? PassStage::Window : PassStage::Whole, lux_glass2_);
    if (merged_) {
      merged_passes_.emplace();
      add_conversion_passes(*merged_passes_, o_, false, w.dialect, sm_, input_, out_path_, PassStage::Merged, lux_glass2_);
    }
  }
  PassContext ctx{w, pass_diags_};
  // Merged windows: each mesh is written as it is planned and its data freed (as the whole
  // scene's path does, driver/pipeline.cpp); the rest waits for the end. Under --lint or
  // after an error nothing is written, but the data is freed all the same.
  if (merged_)
    ctx.mesh_planned = [&](MeshAsset& a) {
      const bool writing = !o_.lint && !diags_.error_count() && !pass_diags_.error_count() && error_.empty();
      if (writing) timer.time("write-meshes", [&] { return write_mesh_asset(a, out_path_.parent_path(), files_, error_); });
      a.release();
    };
  passes_->run(ctx, timer);
  referenced_.insert(w.referenced_files.begin(), w.referenced_files.end());
  if (merged_) {
    timer.time("merge-windows", [&] {
      merge_.add(w);
      return 0;
    });
    return;
  }
  // After an error nothing is written, but every window is still checked: the user gets
  // every diagnostic, as without streaming.
  if (o_.lint || diags_.error_count() || pass_diags_.error_count() || !error_.empty()) return;
  if (!timer.time("write-meshes", [&] { return write_mesh_assets(w, out_path_.parent_path(), files_, error_); })) return;
  if (!timer.time("write-assets", [&] {
        return copy_assets(w, sm_, out_path_.parent_path(), files_, error_, progress_, tally_) &&
               write_asset_conversions(w, sm_, out_path_.parent_path(), files_, error_, progress_, tally_);
      }))
    return;
  if (!writer_) {
    if (!out_.open(o_.output, error_)) return;
    if (o_.to == Format::Lux || source_ == Dialect::Lux) {
      // The header waits for the last window (PbrtStreamWriter: LuxRender's volume
      // integrator, a LuxRender camera's volume): the world goes to a temporary file beside
      // the output, copied after the header at the end.
      if (!body_.open(o_.output + ".world", error_)) return;
      writer_.emplace(out_, body_, pbrt_write_options(o_, source_));
    } else {
      writer_.emplace(out_, pbrt_write_options(o_, source_));
    }
  }
  timer.time("write", [&] {
    writer_->window(w);
    return 0;
  });
}

bool StreamedConversion::finish(Scene& last, std::string& error) {
  push({std::make_unique<Scene>(std::move(last)), {}});
  stop_worker();
  if (worker_error_) std::rethrow_exception(worker_error_);
  if (merged_) {
    PassContext ctx{merge_.scene(), pass_diags_};
    merged_passes_->run(ctx, timer_);
  }
  diags_.merge(pass_diags_);
  if (!error_.empty()) return (error = error_, false);
  if (o_.lint || diags_.error_count()) return true;  // the temporaries are removed unpublished
  // Included files are known only now: none may be the output.
  if (is_an_input(sm_, o_.output)) {
    error = "the output is an input of this conversion; refusing to overwrite it";
    return false;
  }
  if (merged_) {
    Scene& s = merge_.scene();
    const bool ok = timer_.time("write-assets", [&] {
      return copy_assets(s, sm_, out_path_.parent_path(), files_, error, progress_, tally_) &&
             write_asset_conversions(s, sm_, out_path_.parent_path(), files_, error, progress_, tally_);
    });
    if (!ok || !out_.open(o_.output, error)) return false;
    timer_.time("write", [&] {
      if (is_mitsuba_target(o_)) write_mitsuba(s, out_, mitsuba_write_options(o_, source_));
      else write_pbrt(s, out_, pbrt_write_options(o_, source_));
      return 0;
    });
  } else if (!timer_.time("write", [&] { return writer_->finish(error); })) {
    return false;
  }
  if (writes_over_a_reference(out_, files_, referenced_, error)) return false;
  return timer_.time("commit", [&] { return commit_together(out_, files_, error); });
}

}  // namespace scenec
