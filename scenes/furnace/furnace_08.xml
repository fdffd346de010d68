<?xml version="1.0" encoding="utf-8"?>
<!--
  White-furnace test: a closed enclosure whose walls are diffuse with albedo a =
  0.8 and emit radiance 1 into the box. Every ray from the camera inside sees
  L = 1 + a L, so every pixel is exactly 1 / (1 - a) = 5.0.
  The enclosure is a sphere (normals flipped inward) rather than a cube: seen
  from inside a sphere, cos(x) cos(y) / |x - y|^2 is the same for every pair
  of points, so light sampling by area has finite variance; near a cube's
  edges that term is unbounded and the variance of next-event estimation is
  infinite, which no per-pixel test can cope with.
-->
<scene version="3.0.0">
    <default name="spp" value="64"/>
    <default name="res" value="8"/>

    <integrator type="path"/>

    <sensor type="perspective">
        <float name="fov" value="90"/>
        <transform name="to_world">
            <lookat origin="0.1, -0.2, 0.3" target="0.6, 0.3, -1" up="0, 1, 0"/>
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

    <shape type="sphere">
        <float name="radius" value="1"/>
        <boolean name="flip_normals" value="true"/>
        <bsdf type="diffuse">
            <rgb name="reflectance" value="0.8, 0.8, 0.8"/>
        </bsdf>
        <emitter type="area">
            <rgb name="radiance" value="1, 1, 1"/>
        </emitter>
    </shape>
</scene>
