<?xml version="1.0" encoding="utf-8"?>
<!-- mitsuba-3 scene, converted by scenec 0.1.0 from input.lxs (lux). -->
<scene version="3.0.0">
    <medium type="homogeneous" id="smoke">
        <rgb name="sigma_t" value="0.25, 0.25, 0.25"/>
        <rgb name="albedo" value="0.8, 0.8, 0.8"/>
        <phase type="hg">
            <float name="g" value="0.3"/>
        </phase>
    </medium>
    <integrator type="volpath">
        <integer name="max_depth" value="9"/>
    </integrator>
    <sensor type="perspective">
        <float name="fov" value="40"/>
        <string name="fov_axis" value="x"/>
        <transform name="to_world">
            <matrix value="-1 0 0 0 0 0.1643989873053573 0.9863939238321437 -6 0 0.9863939238321437 -0.1643989873053573 2 0 0 0 1"/>
        </transform>
        <sampler type="ldsampler">
            <integer name="sample_count" value="64"/>
        </sampler>
        <film type="hdrfilm">
            <integer name="width" value="400"/>
            <integer name="height" value="300"/>
            <rfilter type="mitchell">
                <float name="B" value="0.3333"/>
                <float name="C" value="0.3333"/>
            </rfilter>
        </film>
    </sensor>
    <bsdf type="diffuse" id="default_bsdf">
        <rgb name="reflectance" value="0.5, 0.5, 0.5"/>
    </bsdf>
    <bsdf type="twosided" id="default">
        <ref name="bsdf" id="default_bsdf"/>
    </bsdf>
    <texture type="checkerboard" id="checks">
        <rgb name="color0" value="0, 0, 0"/>
        <rgb name="color1" value="1, 1, 1"/>
        <transform name="to_uv">
            <matrix value="4 0 0 0 0 4 0 0 0 0 1 0 0 0 0 1"/>
        </transform>
    </texture>
    <texture type="checkerboard" id="floorcolor">
        <rgb name="color0" value="0.8, 0.1, 0.1"/>
        <rgb name="color1" value="0.9, 0.9, 0.9"/>
        <transform name="to_uv">
            <matrix value="4 0 0 0 0 4 0 0 0 0 1 0 0 0 0 1"/>
        </transform>
    </texture>
    <bsdf type="diffuse" id="floor_bsdf">
        <ref name="reflectance" id="floorcolor"/>
    </bsdf>
    <bsdf type="twosided" id="floor">
        <ref name="bsdf" id="floor_bsdf"/>
    </bsdf>
    <bsdf type="diffuse" id="white_bsdf">
        <rgb name="reflectance" value="0.9, 0.9, 0.9"/>
    </bsdf>
    <bsdf type="twosided" id="white">
        <ref name="bsdf" id="white_bsdf"/>
    </bsdf>
    <bsdf type="roughplastic" id="shiny_bsdf">
        <string name="distribution" value="ggx"/>
        <float name="alpha" value="0.05"/>
        <rgb name="diffuse_reflectance" value="0.2, 0.3, 0.8"/>
        <float name="int_ior" value="1.5"/>
        <float name="ext_ior" value="1"/>
    </bsdf>
    <bsdf type="twosided" id="shiny">
        <ref name="bsdf" id="shiny_bsdf"/>
    </bsdf>
    <bsdf type="blendbsdf" id="blend">
        <ref id="white"/>
        <ref id="shiny"/>
        <float name="weight" value="0.3"/>
    </bsdf>
    <bsdf type="roughconductor" id="gold_bsdf">
        <string name="distribution" value="ggx"/>
        <float name="alpha" value="0.1"/>
        <rgb name="eta" value="0.168, 0.35, 1.508"/>
        <rgb name="k" value="3.14, 2.71, 1.88"/>
    </bsdf>
    <bsdf type="twosided" id="gold">
        <ref name="bsdf" id="gold_bsdf"/>
    </bsdf>
    <shape type="disk">
        <transform name="to_world">
            <matrix value="0.5 0 0 0 0 0.5 0 0 0 0 1 4 0 0 0 1"/>
        </transform>
        <ref id="default"/>
        <emitter type="area">
            <rgb name="radiance" value="753.7705, 678.39343, 603.0164"/>
        </emitter>
    </shape>
    <shape type="sphere">
        <float name="radius" value="0.2"/>
        <transform name="to_world">
            <matrix value="1 0 0 2 0 1 0 0 0 0 1 3 0 0 0 1"/>
        </transform>
        <ref id="default"/>
        <emitter type="area">
            <rgb name="radiance" value="8, 8, 8"/>
        </emitter>
    </shape>
    <emitter type="point">
        <rgb name="intensity" value="2.5, 2.5, 2.5"/>
        <point name="position" x="-2" y="-2" z="3"/>
    </emitter>
    <shape type="ply">
        <string name="filename" value="out-meshes/mesh_00000.ply"/>
        <boolean name="face_normals" value="true"/>
        <ref id="floor"/>
    </shape>
    <shape type="sphere">
        <float name="radius" value="0.8"/>
        <transform name="to_world">
            <matrix value="1 0 0 -1 0 1 0 0 0 0 1 1 0 0 0 1"/>
        </transform>
        <ref id="blend"/>
        <ref name="interior" id="smoke"/>
    </shape>
    <shape type="sphere">
        <float name="radius" value="0.6"/>
        <transform name="to_world">
            <matrix value="1 0 0 1.2 0 1 0 0 0 0 1 0.6 0 0 0 1"/>
        </transform>
        <ref id="gold"/>
    </shape>
</scene>
