<?xml version="1.0" encoding="utf-8"?>
<!-- mitsuba-0.6 scene, converted by scenec 0.1.0 from input.xml (mitsuba-0.6). -->
<scene version="0.6.0">
    <sensor type="perspective">
        <float name="fov" value="40"/>
        <float name="shutterOpen" value="0.25"/>
        <float name="shutterClose" value="0.75"/>
        <animation name="toWorld">
            <transform time="0">
                <matrix value="-1 0 0 0 0 1 0 0 0 0 -1 5 0 0 0 1"/>
            </transform>
            <transform time="1">
                <matrix value="-0.9805806756909202 0 -0.19611613513818404 1 0 1 0 0 0.19611613513818404 0 -0.9805806756909202 5 0 0 0 1"/>
            </transform>
        </animation>
        <film type="hdrfilm">
            <integer name="width" value="64"/>
            <integer name="height" value="48"/>
        </film>
    </sensor>
    <shape type="sphere">
        <animation name="toWorld">
            <transform time="0">
                <matrix value="1 0 0 -1 0 1 0 0 0 0 1 0 0 0 0 1"/>
            </transform>
            <transform time="1">
                <matrix value="0.5 0 0 0.5 0 0.5 0 0 0 0 0.5 0 0 0 0 1"/>
            </transform>
        </animation>
    </shape>
    <shape type="rectangle">
        <animation name="toWorld">
            <transform time="0">
                <matrix value="1 0 0 0 0 1 0 0 0 0 1 -2 0 0 0 1"/>
            </transform>
            <transform time="1">
                <matrix value="0.8660254 0 0.5 0 0 1 0 0 -0.5 0 0.8660254 -2 0 0 0 1"/>
            </transform>
        </animation>
    </shape>
</scene>
