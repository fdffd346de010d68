<?xml version="1.0" encoding="utf-8"?>
<!--
  Probe: <rotate> with an axis that is not a unit vector. Mitsuba 3 (3.9.1)
  does not normalise it: dr::rotate builds c I + (1 - c) a a^T + s [a]x
  from the axis a as written, which for |a| != 1 also scales and shears
  (Nori normalises the axis). A cube rotated 35 degrees about (1, 2, 0.5),
  directly seen as an emitter on black, and a unit-axis twin beside it.
-->
<scene version="3.0.0">
    <default name="spp" value="64"/>
    <default name="width" value="48"/>
    <default name="height" value="32"/>

    <integrator type="path">
        <integer name="max_depth" value="2"/>
    </integrator>

    <sensor type="perspective">
        <float name="fov" value="60"/>
        <transform name="to_world">
            <lookat origin="0.3, 0.2, 5" target="0, 0, 0" up="0.3, 1, 0"/>
        </transform>
        <sampler type="independent">
            <integer name="sample_count" value="$spp"/>
        </sampler>
        <film type="hdrfilm">
            <integer name="width" value="$width"/>
            <integer name="height" value="$height"/>
            <rfilter type="box"/>
        </film>
    </sensor>

    <bsdf type="diffuse" id="black">
        <rgb name="reflectance" value="0, 0, 0"/>
    </bsdf>

    <shape type="cube">
        <transform name="to_world">
            <rotate value="1, 2, 0.5" angle="35"/>
            <scale value="0.35"/>
            <translate value="-1.1, 0, -0.5"/>
        </transform>
        <ref id="black"/>
        <emitter type="area">
            <rgb name="radiance" value="0.2, 0.3, 1"/>
        </emitter>
    </shape>

    <shape type="cube">
        <transform name="to_world">
            <rotate value="0.43644, 0.87287, 0.21822" angle="35"/>
            <scale value="0.45"/>
            <translate value="1.2, 0, -0.5"/>
        </transform>
        <ref id="black"/>
        <emitter type="area">
            <rgb name="radiance" value="1, 0.5, 0.2"/>
        </emitter>
    </shape>
</scene>
