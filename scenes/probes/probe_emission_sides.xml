<?xml version="1.0" encoding="utf-8"?>
<!--
  Probe: orientation and one-sidedness of emission, seen directly. An area
  light emits only to the side its normal points to: the rectangle's +z
  (Mitsuba's rectangle is [-1, 1]^2 at z = 0), the sphere's and the cube's
  outside; flip_normals turns that side around. In front of a dim emitting
  backdrop (0.15), top row: a rectangle facing the camera (emits red), the
  same turned away by rotate y 180 (a black silhouette), turned away and
  flipped (emits green). Bottom row: a sphere (emits), a flipped sphere (a
  silhouette: it emits inward), a cube rotated to show three faces (emits),
  a flipped cube (a silhouette). Every BSDF is black.
-->
<scene version="3.0.0">
    <default name="spp" value="64"/>
    <default name="width" value="48"/>
    <default name="height" value="32"/>

    <integrator type="path">
        <integer name="max_depth" value="2"/>
    </integrator>

    <sensor type="perspective">
        <float name="fov" value="45"/>
        <transform name="to_world">
            <lookat origin="0, 0, 6" target="0, 0, 0" up="0, 1, 0"/>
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
        <transform name="to_world"><scale value="6, 4, 1"/><translate z="-2"/></transform>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="0.15, 0.15, 0.15"/></emitter>
    </shape>
    <shape type="rectangle">
        <transform name="to_world"><scale value="0.6"/><translate x="-1.6" y="0.8"/></transform>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="1, 0.2, 0.2"/></emitter>
    </shape>
    <shape type="rectangle">
        <transform name="to_world"><scale value="0.6"/><rotate y="1" angle="180"/><translate x="0" y="0.8"/></transform>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="0.2, 0.2, 1"/></emitter>
    </shape>
    <shape type="rectangle">
        <transform name="to_world"><scale value="0.6"/><rotate y="1" angle="180"/><translate x="1.6" y="0.8"/></transform>
        <boolean name="flip_normals" value="true"/>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="0.2, 1, 0.2"/></emitter>
    </shape>
    <shape type="sphere">
        <transform name="to_world"><scale value="0.45"/><translate x="-1.8" y="-0.8"/></transform>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="1, 0.8, 0.3"/></emitter>
    </shape>
    <shape type="sphere">
        <transform name="to_world"><scale value="0.45"/><translate x="-0.6" y="-0.8"/></transform>
        <boolean name="flip_normals" value="true"/>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="0.3, 0.8, 1"/></emitter>
    </shape>
    <shape type="cube">
        <transform name="to_world"><scale value="0.35"/><rotate x="1" angle="30"/><rotate y="1" angle="35"/><translate x="0.6" y="-0.8"/></transform>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="0.9, 0.3, 0.9"/></emitter>
    </shape>
    <shape type="cube">
        <transform name="to_world"><scale value="0.35"/><rotate x="1" angle="30"/><rotate y="1" angle="35"/><translate x="1.8" y="-0.8"/></transform>
        <boolean name="flip_normals" value="true"/>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="0.9, 0.9, 0.3"/></emitter>
    </shape>
</scene>
