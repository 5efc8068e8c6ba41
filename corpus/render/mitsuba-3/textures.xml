<?xml version="1.0" encoding="utf-8"?>
<!-- Render test scene (tests/render): Mitsuba 3's textures (checkerboard, bitmap) under a
     constant environment and a directional emitter. -->
<scene version="3.0.0">
  <integrator type="path"><integer name="max_depth" value="4"/></integrator>
  <sensor type="perspective">
    <float name="fov" value="45"/>
    <string name="fov_axis" value="y"/>
    <transform name="to_world"><lookat origin="0, 1.5, 4" target="0, 0.4, 0" up="0, 1, 0"/></transform>
    <sampler type="independent"><integer name="sample_count" value="64"/></sampler>
    <film type="hdrfilm"><integer name="width" value="96"/><integer name="height" value="72"/></film>
  </sensor>
  <emitter type="constant"><rgb name="radiance" value="0.8, 0.8, 0.8"/></emitter>
  <emitter type="directional"><vector name="direction" x="-1" y="-2" z="-1"/><rgb name="irradiance" value="1.5, 1.5, 1.4"/></emitter>
  <shape type="rectangle">
    <transform name="to_world"><scale value="2"/><rotate x="1" angle="-90"/></transform>
    <bsdf type="diffuse">
      <texture type="checkerboard" name="reflectance">
        <rgb name="color0" value="0.8, 0.8, 0.8"/><rgb name="color1" value="0.1, 0.1, 0.1"/>
        <transform name="to_uv"><scale x="2" y="2"/></transform>
      </texture>
    </bsdf>
  </shape>
  <shape type="rectangle">
    <transform name="to_world"><scale value="0.5"/><translate x="-0.7" y="0.5"/></transform>
    <bsdf type="twosided"><bsdf type="diffuse"><texture type="bitmap" name="reflectance"><string name="filename" value="../textures/grid.png"/></texture></bsdf></bsdf>
  </shape>
  <shape type="rectangle">
    <transform name="to_world"><scale value="0.5"/><translate x="0.7" y="0.5"/></transform>
    <bsdf type="twosided"><bsdf type="diffuse"><texture type="bitmap" name="reflectance"><string name="filename" value="../textures/grid.png"/><string name="filter_type" value="nearest"/></texture></bsdf></bsdf>
  </shape>
  <shape type="sphere">
    <point name="center" x="0" y="0.3" z="1"/><float name="radius" value="0.3"/>
    <bsdf type="blendbsdf">
      <float name="weight" value="0.4"/>
      <bsdf type="diffuse"><rgb name="reflectance" value="0.7, 0.2, 0.2"/></bsdf>
      <bsdf type="roughconductor"><string name="material" value="none"/><float name="alpha" value="0.05"/><string name="distribution" value="ggx"/></bsdf>
    </bsdf>
  </shape>
</scene>
