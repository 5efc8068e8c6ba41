<?xml version="1.0" encoding="utf-8"?>
<!-- Render test scene (tests/render): the materials box under an area light whose radiance is a sampled spectrum. -->
<scene version="3.0.0">
  <integrator type="path"><integer name="max_depth" value="6"/></integrator>
  <sensor type="perspective">
    <float name="fov" value="40"/>
    <string name="fov_axis" value="smaller"/>
    <transform name="to_world"><lookat origin="0, 1, 4.5" target="0, 0.8, 0" up="0, 1, 0"/></transform>
    <sampler type="independent"><integer name="sample_count" value="64"/></sampler>
    <film type="hdrfilm"><integer name="width" value="96"/><integer name="height" value="72"/><rfilter type="gaussian"/></film>
  </sensor>
  <bsdf type="twosided" id="white"><bsdf type="diffuse"><rgb name="reflectance" value="0.7, 0.7, 0.7"/></bsdf></bsdf>
  <bsdf type="twosided" id="red"><bsdf type="diffuse"><rgb name="reflectance" value="0.6, 0.1, 0.1"/></bsdf></bsdf>
  <bsdf type="twosided" id="green"><bsdf type="diffuse"><rgb name="reflectance" value="0.1, 0.5, 0.1"/></bsdf></bsdf>
  <shape type="rectangle">
    <transform name="to_world"><scale value="0.5"/><rotate x="1" angle="90"/><translate y="1.99"/></transform>
    <bsdf type="diffuse"><rgb name="reflectance" value="0, 0, 0"/></bsdf>
    <emitter type="area"><spectrum name="radiance" value="400:6, 500:8, 600:9, 700:10"/></emitter>
  </shape>
  <shape type="rectangle"><transform name="to_world"><scale value="2"/><rotate x="1" angle="-90"/></transform><ref id="white"/></shape>
  <shape type="rectangle"><transform name="to_world"><scale value="2"/><translate y="1" z="-2"/></transform><ref id="white"/></shape>
  <shape type="rectangle"><transform name="to_world"><scale value="2"/><rotate y="1" angle="90"/><translate x="-2" y="1"/></transform><ref id="red"/></shape>
  <shape type="rectangle"><transform name="to_world"><scale value="2"/><rotate y="1" angle="-90"/><translate x="2" y="1"/></transform><ref id="green"/></shape>
  <shape type="sphere">
    <point name="center" x="-1.1" y="0.4" z="-0.6"/><float name="radius" value="0.4"/>
    <bsdf type="roughplastic"><rgb name="diffuse_reflectance" value="0.1, 0.2, 0.6"/><float name="alpha" value="0.1"/><string name="distribution" value="ggx"/></bsdf>
  </shape>
  <shape type="sphere">
    <point name="center" x="0" y="0.4" z="-0.8"/><float name="radius" value="0.4"/>
    <bsdf type="roughconductor"><string name="material" value="Au"/><float name="alpha" value="0.05"/><string name="distribution" value="ggx"/></bsdf>
  </shape>
  <shape type="sphere">
    <point name="center" x="1.1" y="0.4" z="-0.6"/><float name="radius" value="0.4"/>
    <bsdf type="dielectric"><float name="int_ior" value="1.5"/><float name="ext_ior" value="1"/></bsdf>
  </shape>
  <shape type="sphere">
    <point name="center" x="0.5" y="0.25" z="0.5"/><float name="radius" value="0.25"/>
    <bsdf type="plastic"><rgb name="diffuse_reflectance" value="0.5, 0.4, 0.2"/></bsdf>
  </shape>
  <shape type="sphere">
    <point name="center" x="-0.4" y="0.2" z="0.5"/><float name="radius" value="0.2"/>
    <bsdf type="conductor"/>
  </shape>
</scene>
