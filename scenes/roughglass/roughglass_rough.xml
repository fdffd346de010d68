<?xml version="1.0" encoding="utf-8"?>
<!--
  The classic check of a Walter et al. 2007 rough dielectric: a sculpture of
  rough glass (GGX, alpha 0.1, int_ior 1.2) in the Cornell box. roughglass_smooth.xml
  (alpha 0.0001) must look like smooth glass, roughglass_rough.xml (0.1)
  frosted; neither may darken or brighten the box. The knot comes from
  scripts/make-meshes, the walls from ../cbox.
-->
<scene version="3.0.0">
    <default name="spp" value="64"/>
    <default name="res" value="64"/>

    <integrator type="path"/>

    <sensor type="perspective">
        <float name="fov" value="40"/>
        <transform name="to_world">
            <lookat origin="0, 0, 3.75" target="0, 0, 0" up="0, 1, 0"/>
        </transform>
        <sampler type="independent">
            <integer name="sample_count" value="$spp"/>
        </sampler>
        <film type="hdrfilm">
            <integer name="width" value="$res"/>
            <integer name="height" value="$res"/>
            <rfilter type="box"/>
        </film>
    </sensor>

    <bsdf type="diffuse" id="white">
        <rgb name="reflectance" value="0.725, 0.71, 0.68"/>
    </bsdf>
    <shape type="obj">
        <string name="filename" value="../cbox/meshes/floor.obj"/>
        <ref id="white"/>
    </shape>
    <shape type="obj">
        <string name="filename" value="../cbox/meshes/ceiling.obj"/>
        <ref id="white"/>
    </shape>
    <shape type="obj">
        <string name="filename" value="../cbox/meshes/back.obj"/>
        <ref id="white"/>
    </shape>
    <shape type="obj">
        <string name="filename" value="../cbox/meshes/left.obj"/>
        <bsdf type="diffuse">
            <rgb name="reflectance" value="0.63, 0.065, 0.05"/>
        </bsdf>
    </shape>
    <shape type="obj">
        <string name="filename" value="../cbox/meshes/right.obj"/>
        <bsdf type="diffuse">
            <rgb name="reflectance" value="0.14, 0.45, 0.091"/>
        </bsdf>
    </shape>
    <shape type="obj">
        <string name="filename" value="../cbox/meshes/light.obj"/>
        <ref id="white"/>
        <emitter type="area">
            <rgb name="radiance" value="17, 12, 4"/>
        </emitter>
    </shape>

    <shape type="obj">
        <string name="filename" value="meshes/knot.obj"/>
        <transform name="to_world">
            <rotate x="1" angle="80"/>
            <scale value="1.0, 1.0, 1.0"/>
            <translate value="0, -0.12, 0"/>
        </transform>
        <bsdf type="roughdielectric">
            <string name="distribution" value="ggx"/>
            <float name="alpha" value="0.1"/>
            <float name="int_ior" value="1.2"/>
            <float name="ext_ior" value="1.0"/>
        </bsdf>
    </shape>
</scene>
