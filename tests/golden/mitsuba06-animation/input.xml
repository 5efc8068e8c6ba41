<?xml version="1.0"?>
<!-- Motion blur in Mitsuba 0.6: <animation> keyframes on the sensor and a shape, and a
     shutter interval [0.25, 0.75]. pbrt gets ActiveTransform/TransformTimes and, for
     pbrt-v4, iso 200 (it scales the image by the 0.5 exposure time, Mitsuba does not);
     Mitsuba 3 has no <animation>: the first keyframe, with a warning. -->
<scene version="0.6.0">
  <sensor type="perspective">
    <float name="fov" value="40"/>
    <float name="shutterOpen" value="0.25"/>
    <float name="shutterClose" value="0.75"/>
    <animation name="toWorld">
      <transform time="0"><lookAt origin="0,0,5" target="0,0,0" up="0,1,0"/></transform>
      <transform time="1"><lookAt origin="1,0,5" target="0,0,0" up="0,1,0"/></transform>
    </animation>
    <film type="hdrfilm"><integer name="width" value="64"/><integer name="height" value="48"/></film>
  </sensor>
  <shape type="sphere">
    <animation name="toWorld">
      <transform time="0"><translate x="-1"/></transform>
      <transform time="0.5"><translate x="0"/></transform>
      <transform time="1"><translate x="1"/><scale value="0.5"/></transform>
    </animation>
  </shape>
  <shape type="rectangle">
    <animation name="toWorld">
      <transform time="0"><translate z="-2"/></transform>
      <transform time="1"><rotate y="1" angle="30"/><translate z="-2"/></transform>
    </animation>
  </shape>
</scene>
