<?xml version="1.0" encoding="utf-8"?>
<!-- Render test scene (tests/render): a homogeneous medium inside a sphere (a null BSDF), lit
     by a spot emitter and an area light, and a glass sphere beside it. -->
<scene version="3.0.0">
  <integrator type="volpath"><integer name="max_depth" value="9"/></integrator>
  <sensor type="perspective">
    <float name="fov" value="40"/>
    <string name="fov_axis" value="smaller"/>
    <transform name="to_world"><lookat origin="0, 1.2, 4" target="0, 0.6, 0" up="0, 1, 0"/></transform>
    <sampler type="independent"><integer name="sample_count" value="64"/></sampler>
    <film type="hdrfilm"><integer name="width" value="96"/><integer name="height" value="72"/></film>
  </sensor>
  <medium type="homogeneous" id="fog">
    <rgb name="sigma_t" value="0.85, 0.9, 0.95"/><float name="scale" value="2"/>
    <rgb name="albedo" value="0.88, 0.83, 0.79"/>
    <phase type="hg"><float name="g" value="0.3"/></phase>
  </medium>
  <emitter type="spot">
    <transform name="to_world"><lookat origin="0, 3, 0.5" target="-0.3, 0.6, 0" up="0, 0, 1"/></transform>
    <rgb name="intensity" value="10, 10, 10"/><float name="cutoff_angle" value="20"/><float name="beam_width" value="15"/>
  </emitter>
  <shape type="rectangle">
    <transform name="to_world"><scale value="2"/><rotate x="1" angle="90"/><translate y="3"/></transform>
    <bsdf type="diffuse"><rgb name="reflectance" value="0, 0, 0"/></bsdf>
    <emitter type="area"><rgb name="radiance" value="2, 2, 2"/></emitter>
  </shape>
  <shape type="rectangle">
    <transform name="to_world"><scale value="3"/><rotate x="1" angle="-90"/></transform>
    <bsdf type="diffuse"><rgb name="reflectance" value="0.6, 0.6, 0.6"/></bsdf>
  </shape>
  <shape type="sphere">
    <point name="center" x="-0.4" y="0.6" z="0"/><float name="radius" value="0.6"/>
    <bsdf type="null"/>
    <ref name="interior" id="fog"/>
  </shape>
  <shape type="sphere">
    <point name="center" x="0.9" y="0.4" z="0.3"/><float name="radius" value="0.4"/>
    <bsdf type="dielectric"><float name="int_ior" value="1.33"/></bsdf>
  </shape>
</scene>
