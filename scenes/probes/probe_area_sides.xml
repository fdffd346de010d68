<?xml version="1.0" encoding="utf-8"?>
<!--
  Probe: area-light radiance on its two sides, seen by a lit floor (next-
  event estimation and BSDF sampling must agree on which side emits).
  Three square lights hang 0.8 above a grey diffuse floor, seen obliquely
  from above: left, facing down (rotate x 90: the floor under it is lit);
  middle, facing up (the camera sees it glow, the floor under it stays
  dark); right, facing up but flipped (flip_normals: it emits downward and
  lights the floor, the camera sees its black back). In front, a sphere
  light and a flipped one (emits inward only: the floor around it is dark).
  Emitter BSDFs are black.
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
    <shape type="rectangle">
        <transform name="to_world"><scale value="0.4"/><rotate x="1" angle="90"/><translate x="-1.5" y="0.8" z="-0.6"/></transform>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="4, 3, 2"/></emitter>
    </shape>
    <shape type="rectangle">
        <transform name="to_world"><scale value="0.4"/><rotate x="1" angle="-90"/><translate x="0" y="0.8" z="-0.6"/></transform>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="2, 3, 4"/></emitter>
    </shape>
    <shape type="rectangle">
        <transform name="to_world"><scale value="0.4"/><rotate x="1" angle="-90"/><translate x="1.5" y="0.8" z="-0.6"/></transform>
        <boolean name="flip_normals" value="true"/>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="3, 4, 2"/></emitter>
    </shape>
    <shape type="sphere">
        <transform name="to_world"><scale value="0.2"/><translate x="-0.8" y="0.3" z="1"/></transform>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="5, 5, 5"/></emitter>
    </shape>
    <shape type="sphere">
        <transform name="to_world"><scale value="0.2"/><translate x="0.8" y="0.3" z="1"/></transform>
        <boolean name="flip_normals" value="true"/>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="5, 5, 5"/></emitter>
    </shape>
</scene>
