<?xml version="1.0" encoding="utf-8"?>
<!-- mitsuba-0.6 scene, converted by scenec 0.1.0 from input.pbrt (pbrt-v3). -->
<scene version="0.6.0">
    <integrator type="path">
        <integer name="maxDepth" value="2"/>
    </integrator>
    <sensor type="perspective">
        <float name="fov" value="30"/>
        <string name="fovAxis" value="smaller"/>
        <transform name="toWorld">
            <matrix value="-1 0 0 0 0 1 0 0 0 0 1 -5 0 0 0 1"/>
        </transform>
        <sampler type="ldsampler">
            <integer name="sampleCount" value="16"/>
        </sampler>
        <film type="hdrfilm">
            <integer name="width" value="640"/>
            <integer name="height" value="480"/>
            <rfilter type="gaussian">
                <float name="stddev" value="0.5"/>
            </rfilter>
        </film>
    </sensor>
    <emitter type="envmap">
        <string name="filename" value="../case/sky.exr"/>
        <float name="scale" value="4"/>
        <transform name="toWorld">
            <matrix value="0 0 -1 0 1 0 0 0 0 1 0 0 0 0 0 1"/>
        </transform>
    </emitter>
    <texture type="bitmap" id="tile">
        <string name="filename" value="../case/tile.png"/>
        <float name="uscale" value="1"/>
        <float name="vscale" value="-1"/>
        <float name="uoffset" value="0"/>
        <float name="voffset" value="1"/>
    </texture>
    <bsdf type="roughplastic" id="a_bsdf">
        <string name="distribution" value="ggx"/>
        <float name="alpha" value="0.68383646"/>
        <rgb name="diffuseReflectance" value="0.5, 0.5, 0.5"/>
        <float name="intIOR" value="1.5"/>
        <float name="extIOR" value="1"/>
    </bsdf>
    <bsdf type="twosided" id="a">
        <ref name="bsdf" id="a_bsdf"/>
    </bsdf>
    <bsdf type="dielectric" id="b">
        <float name="intIOR" value="1.33"/>
        <float name="extIOR" value="1"/>
    </bsdf>
    <bsdf type="mixturebsdf" id="m">
        <ref id="b"/>
        <ref id="a"/>
        <string name="weights" value="0.7, 0.3"/>
    </bsdf>
    <shape type="sphere">
        <float name="radius" value="1"/>
        <ref id="m"/>
    </shape>
    <bsdf type="conductor" id="material_3_bsdf">
        <string name="material" value="none"/>
        <rgb name="specularReflectance" value="0.9, 0.9, 0.9"/>
    </bsdf>
    <bsdf type="twosided" id="material_3">
        <ref name="bsdf" id="material_3_bsdf"/>
    </bsdf>
    <shape type="ply">
        <string name="filename" value="out-meshes/mesh_00000.ply"/>
        <boolean name="faceNormals" value="true"/>
        <ref id="material_3"/>
    </shape>
    <bsdf type="diffuse" id="material_4_bsdf"/>
    <bsdf type="twosided" id="material_4">
        <ref name="bsdf" id="material_4_bsdf"/>
    </bsdf>
    <shape type="ply">
        <string name="filename" value="out-meshes/mesh_00001.ply"/>
        <ref id="material_4"/>
    </shape>
    <shape type="disk">
        <transform name="toWorld">
            <matrix value="0.1 0 0 0 0 0.1 0 0 0 0 1 0 0 0 0 1"/>
        </transform>
        <ref id="material_4"/>
        <emitter type="area">
            <rgb name="radiance" value="3.6910048, 3.4860125, 3.6653528"/>
        </emitter>
    </shape>
</scene>
