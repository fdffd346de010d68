<?xml version="1.0" encoding="utf-8"?>
<!--
  Probe: the max_depth and rr_depth defaults of Mitsuba's path integrator
  (max_depth -1: unbounded; rr_depth 5: Russian roulette from the fifth
  bounce), given without parameters. The camera is inside a closed cube
  (flip_normals: its normals point inward) of diffuse reflectance 0.85 lit
  by a small sphere light (black BSDF), so most of the light on the walls
  has bounced many times: a path cut at depth 8 would lose about 0.85^8 =
  27 % of it, and a biased roulette would show everywhere.
-->
<scene version="3.0.0">
    <default name="spp" value="64"/>
    <default name="width" value="32"/>
    <default name="height" value="24"/>

    <integrator type="path"/>

    <sensor type="perspective">
        <float name="fov" value="70"/>
        <transform name="to_world">
            <lookat origin="0.3, -0.2, 0.6" target="-1, 0.4, -1" up="0, 1, 0"/>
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
        <boolean name="flip_normals" value="true"/>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.85, 0.85, 0.85"/></bsdf>
    </shape>
    <shape type="sphere">
        <transform name="to_world"><scale value="0.08"/><translate x="0.5" y="0.75" z="0.4"/></transform>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="80, 70, 60"/></emitter>
    </shape>
</scene>
