<?xml version="1.0" encoding="utf-8"?>
<!-- mitsuba-3 scene, converted by scenec 0.1.0 from input.pbrt (pbrt-v3). -->
<scene version="3.0.0">
    <integrator type="path">
        <integer name="max_depth" value="9"/>
    </integrator>
    <sensor type="perspective">
        <float name="fov" value="39"/>
        <string name="fov_axis" value="smaller"/>
        <transform name="to_world">
            <matrix value="1 0 0 0 0 1 0 1 0 0 -1 3.4 0 0 0 1"/>
        </transform>
        <sampler type="ldsampler">
            <integer name="sample_count" value="64"/>
        </sampler>
        <film type="hdrfilm">
            <integer name="width" value="256"/>
            <integer name="height" value="256"/>
            <rfilter type="box"/>
        </film>
    </sensor>
    <bsdf type="diffuse" id="white_bsdf">
        <rgb name="reflectance" value="0.73, 0.73, 0.73"/>
    </bsdf>
    <bsdf type="twosided" id="white">
        <ref name="bsdf" id="white_bsdf"/>
    </bsdf>
    <bsdf type="diffuse" id="red_bsdf">
        <rgb name="reflectance" value="0.63, 0.065, 0.05"/>
    </bsdf>
    <bsdf type="twosided" id="red">
        <ref name="bsdf" id="red_bsdf"/>
    </bsdf>
    <bsdf type="diffuse" id="green_bsdf">
        <rgb name="reflectance" value="0.14, 0.45, 0.091"/>
    </bsdf>
    <bsdf type="twosided" id="green">
        <ref name="bsdf" id="green_bsdf"/>
    </bsdf>
    <bsdf type="roughconductor" id="chrome_bsdf">
        <string name="distribution" value="ggx"/>
        <float name="alpha" value="0.31254748"/>
        <string name="material" value="Cu"/>
    </bsdf>
    <bsdf type="twosided" id="chrome">
        <ref name="bsdf" id="chrome_bsdf"/>
    </bsdf>
    <shape type="ply">
        <string name="filename" value="out-meshes/mesh_00000.ply"/>
        <boolean name="face_normals" value="true"/>
        <ref id="white"/>
    </shape>
    <shape type="ply">
        <string name="filename" value="out-meshes/mesh_00001.ply"/>
        <boolean name="face_normals" value="true"/>
        <ref id="white"/>
    </shape>
    <shape type="ply">
        <string name="filename" value="out-meshes/mesh_00002.ply"/>
        <boolean name="face_normals" value="true"/>
        <ref id="white"/>
    </shape>
    <shape type="ply">
        <string name="filename" value="out-meshes/mesh_00003.ply"/>
        <boolean name="face_normals" value="true"/>
        <ref id="red"/>
    </shape>
    <shape type="ply">
        <string name="filename" value="out-meshes/mesh_00004.ply"/>
        <boolean name="face_normals" value="true"/>
        <ref id="green"/>
    </shape>
    <shape type="sphere">
        <float name="radius" value="0.3"/>
        <transform name="to_world">
            <matrix value="1 0 0 0.35 0 1 0 0.3 0 0 1 0.2 0 0 0 1"/>
        </transform>
        <ref id="chrome"/>
    </shape>
    <bsdf type="roughplastic" id="material_4_bsdf">
        <string name="distribution" value="ggx"/>
        <float name="alpha" value="0.19253013"/>
        <rgb name="diffuse_reflectance" value="0.2, 0.3, 0.8"/>
        <float name="int_ior" value="1.5"/>
        <float name="ext_ior" value="1"/>
    </bsdf>
    <bsdf type="twosided" id="material_4">
        <ref name="bsdf" id="material_4_bsdf"/>
    </bsdf>
    <shape type="sphere">
        <float name="radius" value="0.25"/>
        <transform name="to_world">
            <matrix value="1 0 0 -0.4 0 1 0 0.25 0 0 1 -0.3 0 0 0 1"/>
        </transform>
        <ref id="material_4"/>
    </shape>
    <shape type="ply">
        <string name="filename" value="out-meshes/mesh_00005.ply"/>
        <boolean name="face_normals" value="true"/>
        <ref id="green"/>
        <emitter type="area">
            <rgb name="radiance" value="17, 12, 4"/>
        </emitter>
    </shape>
</scene>
