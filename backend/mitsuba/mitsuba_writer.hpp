// The Mitsuba 0.6 and Mitsuba 3 backend: prints an IR in the Mitsuba dialect as one XML
// scene. It prints; it does not decide: the passes have put parameter names and plugins
// in the target version's vocabulary (passes/mitsuba_version.cpp). The two versions differ
// here only in the scene version written ("0.6.0": Mitsuba 0.6 refuses 0.5.0 files it
// would otherwise read; "3.0.0") and the name of the to-world transform.
//
// Layout: media (the sensor may sit in one), integrator, sensor (with its sampler and
// film, the filter in the film), then the world in declaration order. Every material, texture and medium is printed once at the
// top level with its IR name as id and referred to by <ref>: Mitsuba needs definitions
// before uses, which the declaration order gives.
#pragma once
#include <string>

#include "backend/output_sink.hpp"
#include "ir/scene.hpp"

namespace scenec {

struct MitsubaWriteOptions {
  Dialect target = Dialect::Mitsuba3;
  std::string header_comment;  // printed as an XML comment
  int digits = 0;              // significant digits of every number (0: shortest that reads back exactly)
};

void write_mitsuba(const Scene& scene, OutputSink& out, const MitsubaWriteOptions& opts);

}  // namespace scenec
