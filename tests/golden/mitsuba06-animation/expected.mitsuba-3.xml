<?xml version="1.0" encoding="utf-8"?>
<!-- mitsuba-3 scene, converted by scenec 0.1.0 from input.xml (mitsuba-0.6). -->
<scene version="3.0.0">
    <sensor type="perspective">
        <float name="fov" value="40"/>
        <float name="shutter_open" value="0.25"/>
        <float name="shutter_close" value="0.75"/>
        <transform name="to_world">
            <matrix value="-1 0 0 0 0 1 0 0 0 0 -1 5 0 0 0 1"/>
        </transform>
        <film type="hdrfilm">
            <integer name="width" value="64"/>
            <integer name="height" value="48"/>
        </film>
    </sensor>
    <shape type="sphere">
        <transform name="to_world">
            <matrix value="1 0 0 -1 0 1 0 0 0 0 1 0 0 0 0 1"/>
        </transform>
    </shape>
    <shape type="rectangle">
        <transform name="to_world">
            <matrix value="1 0 0 0 0 1 0 0 0 0 1 -2 0 0 0 1"/>
        </transform>
    </shape>
</scene>
