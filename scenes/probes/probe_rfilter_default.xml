<?xml version="1.0" encoding="utf-8"?>
<!--
  Probe: the film's default reconstruction filter. The film gives width and
  height but no rfilter: Mitsuba's hdrfilm then uses a Gaussian of stddev
  0.5 with radius 2 (4 stddev), which blurs every edge over about two
  pixels (a box filter would leave them one pixel wide). Emitting bars one
  and two pixels wide, a tilted square and a half-plane on black, head on
  (at different depths: none overlap in a plane).
  Emitter BSDFs are black.
-->
<scene version="3.0.0">
    <default name="spp" value="64"/>
    <default name="width" value="48"/>
    <default name="height" value="32"/>

    <integrator type="path">
        <integer name="max_depth" value="2"/>
    </integrator>

    <sensor type="perspective">
        <float name="fov" value="40"/>
        <transform name="to_world">
            <lookat origin="0, 0, 4" target="0, 0, 0" up="0, 1, 0"/>
        </transform>
        <sampler type="independent">
            <integer name="sample_count" value="$spp"/>
        </sampler>
        <film type="hdrfilm">
            <integer name="width" value="$width"/>
            <integer name="height" value="$height"/>
        </film>
    </sensor>

    <bsdf type="diffuse" id="black">
        <rgb name="reflectance" value="0, 0, 0"/>
    </bsdf>

    <shape type="rectangle">
        <transform name="to_world"><scale x="2" y="0.03"/><rotate z="1" angle="3"/><translate y="0.7" z="0.3"/></transform>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="1, 1, 1"/></emitter>
    </shape>
    <shape type="rectangle">
        <transform name="to_world"><scale x="2" y="0.06"/><rotate z="1" angle="-2"/><translate y="0.35" z="0.2"/></transform>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="1, 0.6, 0.3"/></emitter>
    </shape>
    <shape type="rectangle">
        <transform name="to_world"><scale x="0.03" y="1.2"/><rotate z="1" angle="4"/><translate x="-1.1" z="0.1"/></transform>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="0.3, 0.6, 1"/></emitter>
    </shape>
    <shape type="rectangle">
        <transform name="to_world"><scale value="0.35"/><rotate z="1" angle="20"/><translate x="-0.3" y="-0.3"/></transform>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="1, 1, 0.4"/></emitter>
    </shape>
    <shape type="rectangle">
        <transform name="to_world"><scale x="0.6" y="2"/><rotate z="1" angle="7"/><translate x="1.3" y="-0.2" z="-0.3"/></transform>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="0.6, 1, 0.6"/></emitter>
    </shape>
</scene>
