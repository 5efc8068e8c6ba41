<?xml version="1.0" encoding="utf-8"?>
<!-- Render test scene (tests/render): Mitsuba 3's point, spot and directional emitters on
     diffuse shapes, seen through an orthographic camera. -->
<scene version="3.0.0">
  <integrator type="path"><integer name="max_depth" value="4"/></integrator>
  <sensor type="orthographic">
    <transform name="to_world"><scale x="2.4" y="2.4"/><lookat origin="0, 3, 5" target="0, 0.5, 0" up="0, 1, 0"/></transform>
    <sampler type="independent"><integer name="sample_count" value="64"/></sampler>
    <film type="hdrfilm"><integer name="width" value="96"/><integer name="height" value="72"/><rfilter type="box"/></film>
  </sensor>
  <emitter type="point"><point name="position" x="-1" y="2" z="1"/><rgb name="intensity" value="3, 2.5, 2"/></emitter>
  <emitter type="spot">
    <transform name="to_world"><lookat origin="1.5, 3, 0" target="1, 0, 0" up="0, 0, 1"/></transform>
    <rgb name="intensity" value="8, 8, 10"/><float name="cutoff_angle" value="25"/><float name="beam_width" value="20"/>
  </emitter>
  <emitter type="directional"><vector name="direction" x="0" y="-1" z="-1"/><rgb name="irradiance" value="0.4, 0.4, 0.5"/></emitter>
  <shape type="rectangle">
    <transform name="to_world"><scale value="3"/><rotate x="1" angle="-90"/></transform>
    <bsdf type="diffuse"><rgb name="reflectance" value="0.7, 0.7, 0.7"/></bsdf>
  </shape>
  <shape type="sphere">
    <point name="center" x="-0.8" y="0.5" z="0"/><float name="radius" value="0.5"/>
    <bsdf type="diffuse"><rgb name="reflectance" value="0.6, 0.3, 0.2"/></bsdf>
  </shape>
  <shape type="cube">
    <transform name="to_world"><scale value="0.4"/><rotate y="1" angle="30"/><translate x="1" y="0.4"/></transform>
    <bsdf type="diffuse"><rgb name="reflectance" value="0.3, 0.5, 0.7"/></bsdf>
  </shape>
</scene>
