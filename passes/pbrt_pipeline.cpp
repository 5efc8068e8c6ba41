#include "passes/pbrt_pipeline.hpp"

#include "passes/check_pbrt_params.hpp"
#include "passes/legalize_pbrt.hpp"
#include "passes/pbrt_downgrade.hpp"
#include "passes/pbrt_upgrade.hpp"

namespace scenec {

void add_pbrt_conversion_passes(PassManager& pm, Dialect source, Dialect target, bool legalize) {
  pm.add("check-pbrt-params", check_pbrt_params);
  if (source == target) return;  // same version: the input is kept as it is
  if (target == Dialect::PbrtV4) {
    pm.add("split-shape-material-params", split_shape_material_params);
    pm.add("pbrt-upgrade", pbrt_upgrade);
  } else {
    pm.add("pbrt-downgrade", pbrt_downgrade);
  }
  if (legalize) pm.add("legalize-pbrt", legalize_pbrt);
}

void convert_pbrt(Scene& scene, DiagnosticEngine& diags, Dialect target) {
  PassManager pm;
  add_pbrt_conversion_passes(pm, scene.dialect, target);
  PassContext ctx{scene, diags};
  PhaseTimer timer;
  pm.run(ctx, timer);
}

}  // namespace scenec
