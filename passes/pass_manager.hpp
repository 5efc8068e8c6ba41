// Passes are IR -> IR functions with a name; the manager runs them in order and times
// each one (--time-passes), together with the phases the driver adds (parse, write).
#pragma once
#include <chrono>
#include <functional>
#include <string>
#include <vector>

#include "ir/diagnostics.hpp"
#include "ir/scene.hpp"

namespace scenec {

struct PassContext {
  PassContext(Scene& s, DiagnosticEngine& d) : scene(s), diags(d) {}
  Scene& scene;
  DiagnosticEngine& diags;
  // Called by a pass that moved a mesh into Scene::mesh_assets, when the driver writes
  // meshes as they come (it may write the file and release the data: memory then stays
  // bounded by the largest mesh). Empty: the meshes stay in the scene.
  std::function<void(MeshAsset&)> mesh_planned;
};

struct PhaseTime {
  std::string name;
  double seconds;
};

// Phases of one name add up (a streamed conversion runs the passes once per window), and
// a phase timed inside another counts only for itself: the parent's share is its own work.
class PhaseTimer {
 public:
  template <class F>
  auto time(const std::string& name, F&& f) {
    struct Record {
      PhaseTimer* self;
      const std::string& name;
      std::chrono::steady_clock::time_point t0 = std::chrono::steady_clock::now();
      ~Record() { self->finish(name, std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count()); }
    };
    nested_.push_back(0);
    Record rec{this, name};
    return f();
  }
  const std::vector<PhaseTime>& times() const { return times_; }
  // Adds the phases another thread timed (they ran at the same time as this one's).
  void merge(const PhaseTimer& other);
  std::string report() const;

 private:
  void finish(const std::string& name, double seconds);
  std::vector<PhaseTime> times_;
  std::vector<double> nested_;  // per open phase: the time of the phases inside it
};

class PassManager {
 public:
  using Fn = std::function<void(PassContext&)>;
  void add(std::string name, Fn fn) { passes_.push_back({std::move(name), std::move(fn)}); }
  void run(PassContext& ctx, PhaseTimer& timer);
  std::vector<std::string> names() const;

 private:
  struct Entry {
    std::string name;
    Fn fn;
  };
  std::vector<Entry> passes_;
};

}  // namespace scenec
