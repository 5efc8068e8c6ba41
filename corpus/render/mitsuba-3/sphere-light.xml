<?xml version="1.0" encoding="utf-8"?>
<!-- Render test scene (tests/render): a small, distant sphere light whose radiance is one
     <spectrum> value (an equal-energy spectrum in Mitsuba 3), over a diffuse floor and ball. -->
<scene version="3.0.0">
  <integrator type="path"><integer name="max_depth" value="3"/></integrator>
  <sensor type="perspective">
    <float name="fov" value="40"/>
    <transform name="to_world"><lookat origin="0, 1.5, 4" target="0, 0.3, 0" up="0, 1, 0"/></transform>
    <sampler type="independent"><integer name="sample_count" value="64"/></sampler>
    <film type="hdrfilm"><integer name="width" value="96"/><integer name="height" value="72"/><rfilter type="gaussian"/></film>
  </sensor>
  <bsdf type="twosided" id="white"><bsdf type="diffuse"><rgb name="reflectance" value="0.6, 0.6, 0.6"/></bsdf></bsdf>
  <shape type="rectangle"><transform name="to_world"><scale value="3"/><rotate x="1" angle="-90"/></transform><ref id="white"/></shape>
  <shape type="sphere">
    <point name="center" x="0" y="0.5" z="0"/><float name="radius" value="0.5"/>
    <bsdf type="twosided"><bsdf type="diffuse"><rgb name="reflectance" value="0.2, 0.4, 0.7"/></bsdf></bsdf>
  </shape>
  <!-- Radius 0.05 at about 8 units: LuxRender's own sphere-light sampling loses light here. -->
  <shape type="sphere">
    <point name="center" x="3" y="6" z="5"/><float name="radius" value="0.05"/>
    <bsdf type="diffuse"><rgb name="reflectance" value="0, 0, 0"/></bsdf>
    <emitter type="area"><spectrum name="radiance" value="6000"/></emitter>
  </shape>
</scene>
