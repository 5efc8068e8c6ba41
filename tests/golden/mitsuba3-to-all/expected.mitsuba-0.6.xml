<?xml version="1.0" encoding="utf-8"?>
<!-- mitsuba-0.6 scene, converted by scenec 0.1.0 from input.xml (mitsuba-3). -->
<scene version="0.6.0">
    <integrator type="volpath">
        <integer name="maxDepth" value="12"/>
    </integrator>
    <sensor type="thinlens">
        <float name="fov" value="45"/>
        <string name="fovAxis" value="y"/>
        <float name="apertureRadius" value="0.05"/>
        <float name="focusDistance" value="5"/>
        <transform name="toWorld">
            <matrix value="-0.9805806756909201 -0.05534716228536823 -0.18814417367671946 1 0 0.9593508129463825 -0.2822162605150792 2 0.19611613513818404 -0.2767358114268411 -0.9407208683835973 5 0 0 0 1"/>
        </transform>
        <sampler type="stratified">
            <integer name="sampleCount" value="32"/>
        </sampler>
        <film type="hdrfilm">
            <integer name="width" value="400"/>
            <integer name="height" value="300"/>
            <string name="pixelFormat" value="rgba"/>
            <rfilter type="mitchell"/>
        </film>
    </sensor>
    <texture type="checkerboard" id="checks">
        <rgb name="color0" value="0.1, 0.1, 0.1"/>
        <rgb name="color1" value="0.9, 0.9, 0.9"/>
        <float name="uscale" value="8"/>
        <float name="vscale" value="8"/>
        <float name="uoffset" value="0"/>
        <float name="voffset" value="0"/>
    </texture>
    <texture type="bitmap" id="albedo">
        <string name="filename" value="../case/textures/albedo.png"/>
        <string name="wrapMode" value="mirror"/>
        <float name="gamma" value="1"/>
    </texture>
    <bsdf type="diffuse" id="ground">
        <ref name="reflectance" id="checks"/>
    </bsdf>
    <bsdf type="diffuse" id="blend_bsdf_0">
        <ref name="reflectance" id="albedo"/>
    </bsdf>
    <bsdf type="dielectric" id="blend_bsdf_1">
        <float name="intIOR" value="1.33"/>
    </bsdf>
    <bsdf type="mixturebsdf" id="blend">
        <ref id="blend_bsdf_0"/>
        <ref id="blend_bsdf_1"/>
        <string name="weights" value="0.7, 0.3"/>
    </bsdf>
    <bsdf type="diffuse" id="paint">
        <rgb name="reflectance" value="0.8, 0.1, 0.1"/>
    </bsdf>
    <shape type="rectangle">
        <transform name="toWorld">
            <matrix value="10 0 0 0 0 0 10 0 0 -10 0 0 0 0 0 1"/>
        </transform>
        <ref id="ground"/>
    </shape>
    <shape type="shapegroup" id="ball">
        <shape type="sphere">
            <float name="radius" value="0.5"/>
            <ref id="blend"/>
        </shape>
    </shape>
    <shape type="instance">
        <transform name="toWorld">
            <matrix value="1 0 0 -1 0 1 0 0.5 0 0 1 0 0 0 0 1"/>
        </transform>
        <ref id="ball"/>
    </shape>
    <shape type="instance">
        <transform name="toWorld">
            <matrix value="1 0 0 1 0 1 0 0.5 0 0 1 0 0 0 0 1"/>
        </transform>
        <ref id="ball"/>
    </shape>
    <shape type="cube">
        <transform name="toWorld">
            <matrix value="0.3 0 0 0 0 0.3 0 0.3 0 0 0.3 -1 0 0 0 1"/>
        </transform>
        <ref id="paint"/>
    </shape>
    <shape type="disk">
        <transform name="toWorld">
            <matrix value="1 0 0 0 0 0 -1 4 0 1 0 0 0 0 0 1"/>
        </transform>
        <emitter type="area">
            <rgb name="radiance" value="20, 20, 20"/>
        </emitter>
    </shape>
    <emitter type="constant">
        <rgb name="radiance" value="0.05, 0.05, 0.05"/>
    </emitter>
</scene>
