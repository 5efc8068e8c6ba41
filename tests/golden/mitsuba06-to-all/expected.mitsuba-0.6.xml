<?xml version="1.0" encoding="utf-8"?>
<!-- mitsuba-0.6 scene, converted by scenec 0.1.0 from input.xml (mitsuba-0.6). -->
<scene version="0.6.0">
    <medium type="homogeneous" id="fog">
        <rgb name="sigmaA" value="0.1, 0.2, 0.3"/>
        <rgb name="sigmaS" value="0.9, 0.8, 0.7"/>
    </medium>
    <integrator type="path">
        <integer name="maxDepth" value="8"/>
        <boolean name="strictNormals" value="true"/>
    </integrator>
    <sensor type="perspective">
        <float name="fov" value="39.3"/>
        <string name="fovAxis" value="smaller"/>
        <transform name="toWorld">
            <matrix value="-1 0 0 0 0 1 0 1 0 0 -1 6.8 0 0 0 1"/>
        </transform>
        <sampler type="sobol">
            <integer name="sampleCount" value="64"/>
        </sampler>
        <film type="ldrfilm">
            <integer name="width" value="640"/>
            <integer name="height" value="480"/>
            <string name="fileFormat" value="png"/>
            <float name="gamma" value="2.2"/>
            <boolean name="banner" value="false"/>
            <rfilter type="gaussian"/>
        </film>
    </sensor>
    <texture type="bitmap" id="wood">
        <string name="filename" value="../case/textures/wood.png"/>
        <float name="uscale" value="4"/>
        <float name="vscale" value="2"/>
        <float name="uoffset" value="0.5"/>
        <string name="filterType" value="ewa"/>
        <float name="gamma" value="1"/>
    </texture>
    <bsdf type="diffuse" id="floor_bsdf_0">
        <ref name="reflectance" id="wood"/>
    </bsdf>
    <bsdf type="twosided" id="floor">
        <ref name="bsdf" id="floor_bsdf_0"/>
    </bsdf>
    <bsdf type="phong" id="shiny">
        <float name="exponent" value="98"/>
        <srgb name="diffuseReflectance" value="0.5, 0.2, 0.2"/>
        <spectrum name="specularReflectance" value="0.3"/>
    </bsdf>
    <bsdf type="diffuse" id="mix_bsdf_0"/>
    <bsdf type="roughconductor" id="mix_bsdf_1">
        <string name="material" value="Au"/>
        <string name="distribution" value="as"/>
        <float name="alphaU" value="0.1"/>
        <float name="alphaV" value="0.3"/>
    </bsdf>
    <bsdf type="mixturebsdf" id="mix">
        <string name="weights" value="0.25, 0.75"/>
        <ref id="mix_bsdf_0"/>
        <ref id="mix_bsdf_1"/>
    </bsdf>
    <bsdf type="diffuse" id="varnish_bsdf_0">
        <rgb name="reflectance" value="0.1, 0.4, 0.1"/>
    </bsdf>
    <bsdf type="coating" id="varnish">
        <float name="intIOR" value="1.6"/>
        <ref name="bsdf" id="varnish_bsdf_0"/>
    </bsdf>
    <bsdf type="checkerboard" id="not-a-bsdf"/>
    <shape type="rectangle">
        <transform name="toWorld">
            <matrix value="2 0 0 0 0 0 2 0 0 -2 0 0 0 0 0 1"/>
        </transform>
        <ref id="floor"/>
    </shape>
    <shape type="sphere">
        <point name="center" x="-0.5" y="0.5" z="0"/>
        <float name="radius" value="0.5"/>
        <ref id="shiny"/>
    </shape>
    <shape type="sphere">
        <point name="center" x="0.6" y="0.4" z="0.3"/>
        <float name="radius" value="0.4"/>
        <ref id="mix"/>
        <ref name="interior" id="fog"/>
    </shape>
    <shape type="cube">
        <transform name="toWorld">
            <matrix value="0.2 0 0 0 0 0.2 0 0.2 0 0 0.2 1 0 0 0 1"/>
        </transform>
        <ref id="varnish"/>
    </shape>
    <shape type="rectangle">
        <transform name="toWorld">
            <matrix value="0.3 0 0 0 0 0 -0.3 1.98 0 0.3 0 0 0 0 0 1"/>
        </transform>
        <emitter type="area">
            <spectrum name="radiance" value="400:10, 700:12"/>
        </emitter>
    </shape>
    <emitter type="envmap">
        <string name="filename" value="../case/sky.exr"/>
        <float name="scale" value="0.5"/>
        <float name="samplingWeight" value="1"/>
    </emitter>
</scene>
