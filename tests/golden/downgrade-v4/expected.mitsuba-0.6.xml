<?xml version="1.0" encoding="utf-8"?>
<!-- mitsuba-0.6 scene, converted by scenec 0.1.0 from input.pbrt (pbrt-v4). -->
<scene version="0.6.0">
    <integrator type="volpath">
        <integer name="maxDepth" value="6"/>
    </integrator>
    <sensor type="perspective">
        <float name="fov" value="45"/>
        <string name="fovAxis" value="smaller"/>
        <transform name="toWorld">
            <matrix value="-1 0 0 0 0 1 0 0 0 0 1 0 0 0 0 1"/>
        </transform>
        <sampler type="ldsampler">
            <integer name="sampleCount" value="32"/>
        </sampler>
        <film type="hdrfilm">
            <integer name="width" value="400"/>
            <integer name="height" value="200"/>
        </film>
    </sensor>
    <bsdf type="roughplastic" id="material_0_bsdf">
        <string name="distribution" value="ggx"/>
        <float name="alpha" value="0.2"/>
        <rgb name="diffuseReflectance" value="0.5, 0.2, 0.1"/>
        <float name="intIOR" value="1.5"/>
        <float name="extIOR" value="1"/>
    </bsdf>
    <bsdf type="twosided" id="material_0">
        <ref name="bsdf" id="material_0_bsdf"/>
    </bsdf>
    <shape type="sphere">
        <float name="radius" value="0.5"/>
        <ref id="material_0"/>
    </shape>
    <bsdf type="roughconductor" id="material_1_bsdf">
        <string name="distribution" value="ggx"/>
        <float name="alpha" value="0.1"/>
        <string name="material" value="Au"/>
    </bsdf>
    <bsdf type="twosided" id="material_1">
        <ref name="bsdf" id="material_1_bsdf"/>
    </bsdf>
    <shape type="sphere">
        <float name="radius" value="0.5"/>
        <ref id="material_1"/>
    </shape>
    <bsdf type="dielectric" id="material_2">
        <float name="intIOR" value="1.5"/>
        <float name="extIOR" value="1"/>
    </bsdf>
    <shape type="disk">
        <transform name="toWorld">
            <matrix value="0.5 0 0 0 0 0.5 0 0 0 0 1 0 0 0 0 1"/>
        </transform>
        <ref id="material_2"/>
    </shape>
</scene>
