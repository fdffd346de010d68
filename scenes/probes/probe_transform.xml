<?xml version="1.0" encoding="utf-8"?>
<!--
  Probe: transform order. Every object is a directly seen emitter (black
  BSDF) on a black background, so a pixel is its emitter's radiance or 0
  and only the edges are noisy: any difference in where a shape lands
  fails many pixels. Each <transform> child is applied after the previous
  ones (M = M_last ... M_first): scale then rotate gives a rotated slab,
  rotate then non-uniform scale a sheared one. The camera's lookat has a
  tilted up vector, one rectangle is placed by a row-major <matrix> with a
  shear followed by a translate, and one is mirrored. The shapes sit at
  different depths, so none of them overlap in a plane.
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

    <!-- scale, then rotate about z, then translate: a rotated bar. -->
    <shape type="rectangle">
        <transform name="to_world">
            <scale x="1.0" y="0.25"/>
            <rotate z="1" angle="30"/>
            <translate x="-1.6" y="0.9" z="0"/>
        </transform>
        <ref id="black"/>
        <emitter type="area">
            <rgb name="radiance" value="1, 0.2, 0.2"/>
        </emitter>
    </shape>

    <!-- rotate about z, then scale non-uniformly, then translate: a sheared
         parallelogram (the reverse order would give a rotated bar). -->
    <shape type="rectangle">
        <transform name="to_world">
            <rotate z="1" angle="45"/>
            <scale x="1.0" y="0.3"/>
            <translate x="1.4" y="0.9" z="0.1"/>
        </transform>
        <ref id="black"/>
        <emitter type="area">
            <rgb name="radiance" value="0.2, 1, 0.2"/>
        </emitter>
    </shape>

    <!-- a cube rotated about the unit skew axis (1, 2, 0.5) / |(1, 2, 0.5)| (the sign
         of the angle matters; probe_rotate_axis.xml has the axis unnormalised),
         then scaled and moved. -->
    <shape type="cube">
        <transform name="to_world">
            <rotate value="0.43644, 0.87287, 0.21822" angle="35"/>
            <scale value="0.45"/>
            <translate value="-1.3, -0.8, -0.5"/>
        </transform>
        <ref id="black"/>
        <emitter type="area">
            <rgb name="radiance" value="0.2, 0.3, 1"/>
        </emitter>
    </shape>

    <!-- a row-major matrix with a shear (x += 0.8 y) and a scale, then a
         translate after it. -->
    <shape type="rectangle">
        <transform name="to_world">
            <matrix value="0.5 0.4 0 0  0 0.5 0 0  0 0 1 0  0 0 0 1"/>
            <translate x="1.3" y="-0.8" z="0.2"/>
        </transform>
        <ref id="black"/>
        <emitter type="area">
            <rgb name="radiance" value="1, 1, 0.3"/>
        </emitter>
    </shape>

    <!-- translate, then rotate about z by +90 degrees: the square ends up
         above the centre, at (0, 0.9). Rotating first would leave it at
         (0.9, 0); the opposite sign of rotation, at (0, -0.9). -->
    <shape type="rectangle">
        <transform name="to_world">
            <scale value="0.3"/>
            <translate x="0.9"/>
            <rotate z="1" angle="90"/>
            <translate z="0.3"/>
        </transform>
        <ref id="black"/>
        <emitter type="area">
            <rgb name="radiance" value="0.8, 0.8, 0.8"/>
        </emitter>
    </shape>

    <!-- a mirror (scale x by -1: to_world flips handedness) turns the
         triangles' winding around but not the normal Mitsuba emits along,
         which follows the inverse transpose of to_world: +z, toward the
         camera. -->
    <shape type="rectangle">
        <transform name="to_world">
            <scale x="-0.5" y="0.25"/>
            <translate x="0.1" y="-1.2" z="0.4"/>
        </transform>
        <ref id="black"/>
        <emitter type="area">
            <rgb name="radiance" value="0.3, 1, 1"/>
        </emitter>
    </shape>
</scene>
