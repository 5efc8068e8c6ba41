<?xml version="1.0" encoding="utf-8"?>
<!-- mitsuba-3 scene, converted by scenec 0.1.0 from input.xml (mitsuba-0.6). -->
<scene version="3.0.0">
    <medium type="homogeneous" id="fog">
        <rgb name="sigma_t" value="1, 1, 1"/>
        <rgb name="albedo" value="0.9, 0.8, 0.7"/>
    </medium>
    <integrator type="path">
        <integer name="max_depth" value="8"/>
    </integrator>
    <sensor type="perspective">
        <float name="fov" value="39.3"/>
        <string name="fov_axis" value="smaller"/>
        <transform name="to_world">
            <matrix value="-1 0 0 0 0 1 0 1 0 0 -1 6.8 0 0 0 1"/>
        </transform>
        <sampler type="ldsampler">
            <integer name="sample_count" value="64"/>
        </sampler>
        <film type="hdrfilm">
            <integer name="width" value="640"/>
            <integer name="height" value="480"/>
            <rfilter type="gaussian"/>
        </film>
    </sensor>
    <texture type="bitmap" id="wood">
        <string name="filename" value="../case/textures/wood.png"/>
        <string name="filter_type" value="bilinear"/>
        <transform name="to_uv">
            <matrix value="4 0 0 0.5 0 2 0 0 0 0 1 0 0 0 0 1"/>
        </transform>
        <boolean name="raw" value="true"/>
    </texture>
    <bsdf type="diffuse" id="floor_bsdf_0">
        <ref name="reflectance" id="wood"/>
    </bsdf>
    <bsdf type="twosided" id="floor">
        <ref name="bsdf" id="floor_bsdf_0"/>
    </bsdf>
    <bsdf type="roughplastic" id="shiny">
        <rgb name="diffuse_reflectance" value="0.21404114, 0.033104762, 0.033104762"/>
        <spectrum name="specular_reflectance" value="0.3"/>
        <string name="distribution" value="beckmann"/>
        <float name="alpha" value="0.14142135"/>
    </bsdf>
    <bsdf type="diffuse" id="mix_bsdf_0"/>
    <bsdf type="roughconductor" id="mix_bsdf_1">
        <string name="material" value="Au"/>
        <string name="distribution" value="ggx"/>
        <float name="alpha_u" value="0.1"/>
        <float name="alpha_v" value="0.3"/>
    </bsdf>
    <bsdf type="blendbsdf" id="mix">
        <ref id="mix_bsdf_0"/>
        <ref id="mix_bsdf_1"/>
        <float name="weight" value="0.75"/>
    </bsdf>
    <bsdf type="diffuse" id="varnish_bsdf_0">
        <rgb name="reflectance" value="0.1, 0.4, 0.1"/>
    </bsdf>
    <bsdf type="plastic" id="varnish">
        <float name="int_ior" value="1.6"/>
        <rgb name="diffuse_reflectance" value="0.1, 0.4, 0.1"/>
    </bsdf>
    <bsdf type="checkerboard" id="not-a-bsdf"/>
    <shape type="rectangle">
        <transform name="to_world">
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
        <transform name="to_world">
            <matrix value="0.2 0 0 0 0 0.2 0 0.2 0 0 0.2 1 0 0 0 1"/>
        </transform>
        <ref id="varnish"/>
    </shape>
    <shape type="rectangle">
        <transform name="to_world">
            <matrix value="0.3 0 0 0 0 0 -0.3 1.98 0 0.3 0 0 0 0 0 1"/>
        </transform>
        <emitter type="area">
            <spectrum name="radiance" value="400:10, 700:12"/>
        </emitter>
    </shape>
    <emitter type="envmap">
        <string name="filename" value="../case/sky.exr"/>
        <float name="scale" value="0.5"/>
    </emitter>
</scene>
