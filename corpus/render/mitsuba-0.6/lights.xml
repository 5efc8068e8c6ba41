<?xml version="1.0" encoding="utf-8"?>
<!-- Render test scene (tests/render): Mitsuba 0.6's point, spot and directional emitters and
     a checkerboard texture, seen through an orthographic camera. -->
<scene version="0.6.0">
  <integrator type="direct"/>
  <sensor type="orthographic">
    <transform name="toWorld"><scale x="2.4" y="2.4"/><lookAt origin="0, 3, 5" target="0, 0.5, 0" up="0, 1, 0"/></transform>
    <sampler type="independent"><integer name="sampleCount" value="64"/></sampler>
    <film type="hdrfilm"><integer name="width" value="96"/><integer name="height" value="72"/><rfilter type="box"/></film>
  </sensor>
  <emitter type="point"><point name="position" x="-1" y="2" z="1"/><rgb name="intensity" value="3, 2.5, 2"/></emitter>
  <emitter type="spot">
    <transform name="toWorld"><lookAt origin="1.5, 3, 0" target="1, 0, 0" up="0, 0, 1"/></transform>
    <rgb name="intensity" value="8, 8, 10"/><float name="cutoffAngle" value="25"/><float name="beamWidth" value="20"/>
  </emitter>
  <emitter type="directional"><vector name="direction" x="0" y="-1" z="-1"/><rgb name="irradiance" value="0.4, 0.4, 0.5"/></emitter>
  <shape type="rectangle">
    <transform name="toWorld"><scale value="3"/><rotate x="1" angle="-90"/></transform>
    <bsdf type="diffuse">
      <texture type="checkerboard" name="reflectance">
        <rgb name="color0" value="0.8, 0.8, 0.8"/><rgb name="color1" value="0.2, 0.2, 0.2"/>
        <float name="uscale" value="3"/><float name="vscale" value="3"/>
      </texture>
    </bsdf>
  </shape>
  <shape type="sphere">
    <point name="center" x="-0.8" y="0.5" z="0"/><float name="radius" value="0.5"/>
    <bsdf type="diffuse"><texture type="bitmap" name="reflectance"><string name="filename" value="../textures/grid.png"/></texture></bsdf>
  </shape>
  <shape type="cube">
    <transform name="toWorld"><scale value="0.4"/><rotate y="1" angle="30"/><translate x="1" y="0.4"/></transform>
    <bsdf type="diffuse"><rgb name="reflectance" value="0.3, 0.5, 0.7"/></bsdf>
  </shape>
</scene>
