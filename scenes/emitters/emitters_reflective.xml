<?xml version="1.0" encoding="utf-8"?>
<!--
  emitters_mitsuba.xml with an explicit diffuse 0.5 on every emitter: what
  Nori gives a mesh without a BSDF, emitters included. Rendered by Mitsuba 3,
  it is the reference of emitters_nori.xml (and is a suite case itself).
-->
<scene version="3.0.0">
    <default name="spp" value="16"/>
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

    <bsdf type="diffuse" id="half">
        <rgb name="reflectance" value="0.5"/>
    </bsdf>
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
        <ref id="half"/>
        <emitter type="area">
            <rgb name="radiance" value="17, 12, 4"/>
        </emitter>
    </shape>
    <shape type="sphere">
        <point name="center" value="-0.35, -0.6, -0.1"/>
        <float name="radius" value="0.4"/>
        <ref id="half"/>
        <emitter type="area">
            <rgb name="radiance" value="1.2346, 1.2346, 1.2346"/>
        </emitter>
    </shape>
    <shape type="sphere">
        <point name="center" value="0.35, -0.75, 0.35"/>
        <float name="radius" value="0.15"/>
        <ref id="half"/>
        <emitter type="area">
            <rgb name="radiance" value="4, 12, 20"/>
        </emitter>
    </shape>
</scene>
