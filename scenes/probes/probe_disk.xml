<?xml version="1.0" encoding="utf-8"?>
<!--
  Probe: the disk shape (Mitsuba's unit disk in z = 0 facing +z, placed by
  to_world). Emitting disks (black BSDF) over a grey floor, seen obliquely
  from above: left, an ellipse (scale 0.5 x 0.25) facing down that lights
  the floor (next-event estimation samples it by area); middle, tilted to
  face the camera (it glows, and lights the floor in front of it); right,
  the same flipped (flip_normals: the camera sees its black back, the
  floor behind it is lit).
-->
<scene version="3.0.0">
    <default name="spp" value="64"/>
    <default name="width" value="48"/>
    <default name="height" value="32"/>

    <integrator type="path">
        <integer name="max_depth" value="3"/>
    </integrator>

    <sensor type="perspective">
        <float name="fov" value="50"/>
        <transform name="to_world">
            <lookat origin="0, 3.2, 4.2" target="0, 0, 0" up="0, 1, 0"/>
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

    <shape type="rectangle">
        <transform name="to_world"><scale value="4, 3, 1"/><rotate x="1" angle="-90"/></transform>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.6, 0.6, 0.6"/></bsdf>
    </shape>

    <shape type="disk">
        <transform name="to_world"><scale value="0.5, 0.25, 1"/><rotate x="1" angle="90"/><translate x="-1.5" y="0.8" z="-0.4"/></transform>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="6, 4, 2"/></emitter>
    </shape>
    <shape type="disk">
        <transform name="to_world"><scale value="0.4"/><rotate x="1" angle="-37"/><translate x="0" y="0.6" z="-0.6"/></transform>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="2, 3, 4"/></emitter>
    </shape>
    <shape type="disk">
        <transform name="to_world"><scale value="0.4"/><rotate x="1" angle="-37"/><translate x="1.5" y="0.6" z="-0.6"/></transform>
        <boolean name="flip_normals" value="true"/>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="3, 4, 2"/></emitter>
    </shape>
</scene>
