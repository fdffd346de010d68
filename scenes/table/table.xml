<?xml version="1.0" encoding="utf-8"?>
<!--
  Nested dielectrics: a glass tumbler half full of water on a table. Every
  surface separates exactly two media and says which (Mitsuba's dielectric:
  int_ior behind the normal, ext_ior on its side), so that a path crossing
  glass into water sees the glass|water interface, not two unrelated ones.
  Meshes from scripts/make-meshes.
-->
<scene version="3.0.0">
    <default name="spp" value="64"/>
    <default name="res" value="64"/>

    <integrator type="path"/>

    <sensor type="perspective">
        <float name="fov" value="34"/>
        <transform name="to_world">
            <lookat origin="0.2, 1.0, 2.3" target="0, 0.35, 0" up="0, 1, 0"/>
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

    <emitter type="constant">
        <rgb name="radiance" value="0.3, 0.32, 0.36"/>
    </emitter>

    <!-- The table top and a wall behind it. -->
    <shape type="rectangle">
        <transform name="to_world">
            <scale value="2, 2, 1"/>
            <rotate x="1" angle="-90"/>
        </transform>
        <bsdf type="diffuse">
            <rgb name="reflectance" value="0.6, 0.45, 0.3"/>
        </bsdf>
    </shape>
    <shape type="rectangle">
        <transform name="to_world">
            <scale value="2, 1.5, 1"/>
            <translate value="0, 1.5, -1.2"/>
        </transform>
        <bsdf type="diffuse">
            <rgb name="reflectance" value="0.7, 0.7, 0.7"/>
        </bsdf>
    </shape>

    <!-- A square light above and to the side, facing the glass. -->
    <shape type="rectangle">
        <transform name="to_world">
            <scale value="0.3, 0.3, 1"/>
            <lookat origin="1.2, 1.8, 0.8" target="0, 0.3, 0" up="0, 1, 0"/>
        </transform>
        <bsdf type="diffuse">
            <rgb name="reflectance" value="0, 0, 0"/>
        </bsdf>
        <emitter type="area">
            <rgb name="radiance" value="30, 28, 25"/>
        </emitter>
    </shape>

    <shape type="obj">
        <string name="filename" value="meshes/glass_air.obj"/>
        <bsdf type="dielectric">
            <float name="int_ior" value="1.5"/>
            <float name="ext_ior" value="1.0"/>
        </bsdf>
    </shape>
    <shape type="obj">
        <string name="filename" value="meshes/glass_water.obj"/>
        <bsdf type="dielectric">
            <float name="int_ior" value="1.5"/>
            <float name="ext_ior" value="1.33"/>
        </bsdf>
    </shape>
    <shape type="obj">
        <string name="filename" value="meshes/water_air.obj"/>
        <bsdf type="dielectric">
            <float name="int_ior" value="1.33"/>
            <float name="ext_ior" value="1.0"/>
        </bsdf>
    </shape>
</scene>
