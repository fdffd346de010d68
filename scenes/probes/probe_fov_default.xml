<?xml version="1.0" encoding="utf-8"?>
<!--
  Probe: the default field of view. No fov and no focal_length: Mitsuba 3
  takes a 50 mm lens on a 36 x 24 mm film and applies the diagonal field of
  view, 2 atan(sqrt(36^2 + 24^2) / (2 * 50)) = 46.79 degrees, to the
  film's own diagonal (fov_axis defaults to x, which does not matter here).
  On this 48 x 36 film (4:3) that is 38.18 degrees horizontal; only on a
  3:2 film is it 2 atan(18 / 50) = 39.60.
  The scene is a 9 x 9 grid of emitting squares (black BSDF, each its own
  colour, red growing with x and green with y) on a black background, seen
  head-on from z = 4: the image border cuts through the grid, so a field
  of view off by a fraction of a degree moves many square edges by a
  pixel or more.
-->
<scene version="3.0.0">
    <default name="spp" value="64"/>
    <default name="width" value="48"/>
    <default name="height" value="36"/>

    <integrator type="path">
        <integer name="max_depth" value="2"/>
    </integrator>

    <sensor type="perspective">
        <transform name="to_world">
            <lookat origin="0, 0, 4" target="0, 0, 0" up="0, 1, 0"/>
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
        <transform name="to_world"><scale value="0.2"/><translate x="-2.4" y="-2.4"/></transform>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="0.3000, 0.3000, 0.5"/></emitter>
    </shape>
    <shape type="rectangle">
        <transform name="to_world"><scale value="0.2"/><translate x="-1.8" y="-2.4"/></transform>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="0.3875, 0.3000, 0.5"/></emitter>
    </shape>
    <shape type="rectangle">
        <transform name="to_world"><scale value="0.2"/><translate x="-1.2" y="-2.4"/></transform>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="0.4750, 0.3000, 0.5"/></emitter>
    </shape>
    <shape type="rectangle">
        <transform name="to_world"><scale value="0.2"/><translate x="-0.6" y="-2.4"/></transform>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="0.5625, 0.3000, 0.5"/></emitter>
    </shape>
    <shape type="rectangle">
        <transform name="to_world"><scale value="0.2"/><translate x="0.0" y="-2.4"/></transform>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="0.6500, 0.3000, 0.5"/></emitter>
    </shape>
    <shape type="rectangle">
        <transform name="to_world"><scale value="0.2"/><translate x="0.6" y="-2.4"/></transform>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="0.7375, 0.3000, 0.5"/></emitter>
    </shape>
    <shape type="rectangle">
        <transform name="to_world"><scale value="0.2"/><translate x="1.2" y="-2.4"/></transform>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="0.8250, 0.3000, 0.5"/></emitter>
    </shape>
    <shape type="rectangle">
        <transform name="to_world"><scale value="0.2"/><translate x="1.8" y="-2.4"/></transform>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="0.9125, 0.3000, 0.5"/></emitter>
    </shape>
    <shape type="rectangle">
        <transform name="to_world"><scale value="0.2"/><translate x="2.4" y="-2.4"/></transform>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="1.0000, 0.3000, 0.5"/></emitter>
    </shape>
    <shape type="rectangle">
        <transform name="to_world"><scale value="0.2"/><translate x="-2.4" y="-1.8"/></transform>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="0.3000, 0.3875, 0.5"/></emitter>
    </shape>
    <shape type="rectangle">
        <transform name="to_world"><scale value="0.2"/><translate x="-1.8" y="-1.8"/></transform>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="0.3875, 0.3875, 0.5"/></emitter>
    </shape>
    <shape type="rectangle">
        <transform name="to_world"><scale value="0.2"/><translate x="-1.2" y="-1.8"/></transform>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="0.4750, 0.3875, 0.5"/></emitter>
    </shape>
    <shape type="rectangle">
        <transform name="to_world"><scale value="0.2"/><translate x="-0.6" y="-1.8"/></transform>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="0.5625, 0.3875, 0.5"/></emitter>
    </shape>
    <shape type="rectangle">
        <transform name="to_world"><scale value="0.2"/><translate x="0.0" y="-1.8"/></transform>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="0.6500, 0.3875, 0.5"/></emitter>
    </shape>
    <shape type="rectangle">
        <transform name="to_world"><scale value="0.2"/><translate x="0.6" y="-1.8"/></transform>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="0.7375, 0.3875, 0.5"/></emitter>
    </shape>
    <shape type="rectangle">
        <transform name="to_world"><scale value="0.2"/><translate x="1.2" y="-1.8"/></transform>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="0.8250, 0.3875, 0.5"/></emitter>
    </shape>
    <shape type="rectangle">
        <transform name="to_world"><scale value="0.2"/><translate x="1.8" y="-1.8"/></transform>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="0.9125, 0.3875, 0.5"/></emitter>
    </shape>
    <shape type="rectangle">
        <transform name="to_world"><scale value="0.2"/><translate x="2.4" y="-1.8"/></transform>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="1.0000, 0.3875, 0.5"/></emitter>
    </shape>
    <shape type="rectangle">
        <transform name="to_world"><scale value="0.2"/><translate x="-2.4" y="-1.2"/></transform>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="0.3000, 0.4750, 0.5"/></emitter>
    </shape>
    <shape type="rectangle">
        <transform name="to_world"><scale value="0.2"/><translate x="-1.8" y="-1.2"/></transform>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="0.3875, 0.4750, 0.5"/></emitter>
    </shape>
    <shape type="rectangle">
        <transform name="to_world"><scale value="0.2"/><translate x="-1.2" y="-1.2"/></transform>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="0.4750, 0.4750, 0.5"/></emitter>
    </shape>
    <shape type="rectangle">
        <transform name="to_world"><scale value="0.2"/><translate x="-0.6" y="-1.2"/></transform>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="0.5625, 0.4750, 0.5"/></emitter>
    </shape>
    <shape type="rectangle">
        <transform name="to_world"><scale value="0.2"/><translate x="0.0" y="-1.2"/></transform>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="0.6500, 0.4750, 0.5"/></emitter>
    </shape>
    <shape type="rectangle">
        <transform name="to_world"><scale value="0.2"/><translate x="0.6" y="-1.2"/></transform>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="0.7375, 0.4750, 0.5"/></emitter>
    </shape>
    <shape type="rectangle">
        <transform name="to_world"><scale value="0.2"/><translate x="1.2" y="-1.2"/></transform>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="0.8250, 0.4750, 0.5"/></emitter>
    </shape>
    <shape type="rectangle">
        <transform name="to_world"><scale value="0.2"/><translate x="1.8" y="-1.2"/></transform>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="0.9125, 0.4750, 0.5"/></emitter>
    </shape>
    <shape type="rectangle">
        <transform name="to_world"><scale value="0.2"/><translate x="2.4" y="-1.2"/></transform>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="1.0000, 0.4750, 0.5"/></emitter>
    </shape>
    <shape type="rectangle">
        <transform name="to_world"><scale value="0.2"/><translate x="-2.4" y="-0.6"/></transform>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="0.3000, 0.5625, 0.5"/></emitter>
    </shape>
    <shape type="rectangle">
        <transform name="to_world"><scale value="0.2"/><translate x="-1.8" y="-0.6"/></transform>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="0.3875, 0.5625, 0.5"/></emitter>
    </shape>
    <shape type="rectangle">
        <transform name="to_world"><scale value="0.2"/><translate x="-1.2" y="-0.6"/></transform>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="0.4750, 0.5625, 0.5"/></emitter>
    </shape>
    <shape type="rectangle">
        <transform name="to_world"><scale value="0.2"/><translate x="-0.6" y="-0.6"/></transform>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="0.5625, 0.5625, 0.5"/></emitter>
    </shape>
    <shape type="rectangle">
        <transform name="to_world"><scale value="0.2"/><translate x="0.0" y="-0.6"/></transform>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="0.6500, 0.5625, 0.5"/></emitter>
    </shape>
    <shape type="rectangle">
        <transform name="to_world"><scale value="0.2"/><translate x="0.6" y="-0.6"/></transform>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="0.7375, 0.5625, 0.5"/></emitter>
    </shape>
    <shape type="rectangle">
        <transform name="to_world"><scale value="0.2"/><translate x="1.2" y="-0.6"/></transform>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="0.8250, 0.5625, 0.5"/></emitter>
    </shape>
    <shape type="rectangle">
        <transform name="to_world"><scale value="0.2"/><translate x="1.8" y="-0.6"/></transform>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="0.9125, 0.5625, 0.5"/></emitter>
    </shape>
    <shape type="rectangle">
        <transform name="to_world"><scale value="0.2"/><translate x="2.4" y="-0.6"/></transform>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="1.0000, 0.5625, 0.5"/></emitter>
    </shape>
    <shape type="rectangle">
        <transform name="to_world"><scale value="0.2"/><translate x="-2.4" y="0.0"/></transform>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="0.3000, 0.6500, 0.5"/></emitter>
    </shape>
    <shape type="rectangle">
        <transform name="to_world"><scale value="0.2"/><translate x="-1.8" y="0.0"/></transform>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="0.3875, 0.6500, 0.5"/></emitter>
    </shape>
    <shape type="rectangle">
        <transform name="to_world"><scale value="0.2"/><translate x="-1.2" y="0.0"/></transform>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="0.4750, 0.6500, 0.5"/></emitter>
    </shape>
    <shape type="rectangle">
        <transform name="to_world"><scale value="0.2"/><translate x="-0.6" y="0.0"/></transform>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="0.5625, 0.6500, 0.5"/></emitter>
    </shape>
    <shape type="rectangle">
        <transform name="to_world"><scale value="0.2"/><translate x="0.0" y="0.0"/></transform>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="0.6500, 0.6500, 0.5"/></emitter>
    </shape>
    <shape type="rectangle">
        <transform name="to_world"><scale value="0.2"/><translate x="0.6" y="0.0"/></transform>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="0.7375, 0.6500, 0.5"/></emitter>
    </shape>
    <shape type="rectangle">
        <transform name="to_world"><scale value="0.2"/><translate x="1.2" y="0.0"/></transform>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="0.8250, 0.6500, 0.5"/></emitter>
    </shape>
    <shape type="rectangle">
        <transform name="to_world"><scale value="0.2"/><translate x="1.8" y="0.0"/></transform>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="0.9125, 0.6500, 0.5"/></emitter>
    </shape>
    <shape type="rectangle">
        <transform name="to_world"><scale value="0.2"/><translate x="2.4" y="0.0"/></transform>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="1.0000, 0.6500, 0.5"/></emitter>
    </shape>
    <shape type="rectangle">
        <transform name="to_world"><scale value="0.2"/><translate x="-2.4" y="0.6"/></transform>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="0.3000, 0.7375, 0.5"/></emitter>
    </shape>
    <shape type="rectangle">
        <transform name="to_world"><scale value="0.2"/><translate x="-1.8" y="0.6"/></transform>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="0.3875, 0.7375, 0.5"/></emitter>
    </shape>
    <shape type="rectangle">
        <transform name="to_world"><scale value="0.2"/><translate x="-1.2" y="0.6"/></transform>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="0.4750, 0.7375, 0.5"/></emitter>
    </shape>
    <shape type="rectangle">
        <transform name="to_world"><scale value="0.2"/><translate x="-0.6" y="0.6"/></transform>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="0.5625, 0.7375, 0.5"/></emitter>
    </shape>
    <shape type="rectangle">
        <transform name="to_world"><scale value="0.2"/><translate x="0.0" y="0.6"/></transform>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="0.6500, 0.7375, 0.5"/></emitter>
    </shape>
    <shape type="rectangle">
        <transform name="to_world"><scale value="0.2"/><translate x="0.6" y="0.6"/></transform>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="0.7375, 0.7375, 0.5"/></emitter>
    </shape>
    <shape type="rectangle">
        <transform name="to_world"><scale value="0.2"/><translate x="1.2" y="0.6"/></transform>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="0.8250, 0.7375, 0.5"/></emitter>
    </shape>
    <shape type="rectangle">
        <transform name="to_world"><scale value="0.2"/><translate x="1.8" y="0.6"/></transform>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="0.9125, 0.7375, 0.5"/></emitter>
    </shape>
    <shape type="rectangle">
        <transform name="to_world"><scale value="0.2"/><translate x="2.4" y="0.6"/></transform>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="1.0000, 0.7375, 0.5"/></emitter>
    </shape>
    <shape type="rectangle">
        <transform name="to_world"><scale value="0.2"/><translate x="-2.4" y="1.2"/></transform>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="0.3000, 0.8250, 0.5"/></emitter>
    </shape>
    <shape type="rectangle">
        <transform name="to_world"><scale value="0.2"/><translate x="-1.8" y="1.2"/></transform>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="0.3875, 0.8250, 0.5"/></emitter>
    </shape>
    <shape type="rectangle">
        <transform name="to_world"><scale value="0.2"/><translate x="-1.2" y="1.2"/></transform>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="0.4750, 0.8250, 0.5"/></emitter>
    </shape>
    <shape type="rectangle">
        <transform name="to_world"><scale value="0.2"/><translate x="-0.6" y="1.2"/></transform>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="0.5625, 0.8250, 0.5"/></emitter>
    </shape>
    <shape type="rectangle">
        <transform name="to_world"><scale value="0.2"/><translate x="0.0" y="1.2"/></transform>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="0.6500, 0.8250, 0.5"/></emitter>
    </shape>
    <shape type="rectangle">
        <transform name="to_world"><scale value="0.2"/><translate x="0.6" y="1.2"/></transform>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="0.7375, 0.8250, 0.5"/></emitter>
    </shape>
    <shape type="rectangle">
        <transform name="to_world"><scale value="0.2"/><translate x="1.2" y="1.2"/></transform>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="0.8250, 0.8250, 0.5"/></emitter>
    </shape>
    <shape type="rectangle">
        <transform name="to_world"><scale value="0.2"/><translate x="1.8" y="1.2"/></transform>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="0.9125, 0.8250, 0.5"/></emitter>
    </shape>
    <shape type="rectangle">
        <transform name="to_world"><scale value="0.2"/><translate x="2.4" y="1.2"/></transform>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="1.0000, 0.8250, 0.5"/></emitter>
    </shape>
    <shape type="rectangle">
        <transform name="to_world"><scale value="0.2"/><translate x="-2.4" y="1.8"/></transform>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="0.3000, 0.9125, 0.5"/></emitter>
    </shape>
    <shape type="rectangle">
        <transform name="to_world"><scale value="0.2"/><translate x="-1.8" y="1.8"/></transform>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="0.3875, 0.9125, 0.5"/></emitter>
    </shape>
    <shape type="rectangle">
        <transform name="to_world"><scale value="0.2"/><translate x="-1.2" y="1.8"/></transform>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="0.4750, 0.9125, 0.5"/></emitter>
    </shape>
    <shape type="rectangle">
        <transform name="to_world"><scale value="0.2"/><translate x="-0.6" y="1.8"/></transform>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="0.5625, 0.9125, 0.5"/></emitter>
    </shape>
    <shape type="rectangle">
        <transform name="to_world"><scale value="0.2"/><translate x="0.0" y="1.8"/></transform>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="0.6500, 0.9125, 0.5"/></emitter>
    </shape>
    <shape type="rectangle">
        <transform name="to_world"><scale value="0.2"/><translate x="0.6" y="1.8"/></transform>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="0.7375, 0.9125, 0.5"/></emitter>
    </shape>
    <shape type="rectangle">
        <transform name="to_world"><scale value="0.2"/><translate x="1.2" y="1.8"/></transform>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="0.8250, 0.9125, 0.5"/></emitter>
    </shape>
    <shape type="rectangle">
        <transform name="to_world"><scale value="0.2"/><translate x="1.8" y="1.8"/></transform>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="0.9125, 0.9125, 0.5"/></emitter>
    </shape>
    <shape type="rectangle">
        <transform name="to_world"><scale value="0.2"/><translate x="2.4" y="1.8"/></transform>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="1.0000, 0.9125, 0.5"/></emitter>
    </shape>
    <shape type="rectangle">
        <transform name="to_world"><scale value="0.2"/><translate x="-2.4" y="2.4"/></transform>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="0.3000, 1.0000, 0.5"/></emitter>
    </shape>
    <shape type="rectangle">
        <transform name="to_world"><scale value="0.2"/><translate x="-1.8" y="2.4"/></transform>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="0.3875, 1.0000, 0.5"/></emitter>
    </shape>
    <shape type="rectangle">
        <transform name="to_world"><scale value="0.2"/><translate x="-1.2" y="2.4"/></transform>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="0.4750, 1.0000, 0.5"/></emitter>
    </shape>
    <shape type="rectangle">
        <transform name="to_world"><scale value="0.2"/><translate x="-0.6" y="2.4"/></transform>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="0.5625, 1.0000, 0.5"/></emitter>
    </shape>
    <shape type="rectangle">
        <transform name="to_world"><scale value="0.2"/><translate x="0.0" y="2.4"/></transform>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="0.6500, 1.0000, 0.5"/></emitter>
    </shape>
    <shape type="rectangle">
        <transform name="to_world"><scale value="0.2"/><translate x="0.6" y="2.4"/></transform>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="0.7375, 1.0000, 0.5"/></emitter>
    </shape>
    <shape type="rectangle">
        <transform name="to_world"><scale value="0.2"/><translate x="1.2" y="2.4"/></transform>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="0.8250, 1.0000, 0.5"/></emitter>
    </shape>
    <shape type="rectangle">
        <transform name="to_world"><scale value="0.2"/><translate x="1.8" y="2.4"/></transform>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="0.9125, 1.0000, 0.5"/></emitter>
    </shape>
    <shape type="rectangle">
        <transform name="to_world"><scale value="0.2"/><translate x="2.4" y="2.4"/></transform>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="1.0000, 1.0000, 0.5"/></emitter>
    </shape>
</scene>
