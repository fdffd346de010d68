<?xml version="1.0" encoding="utf-8"?>
<!--
  Veach's multiple-importance-sampling scene (Veach and Guibas 1995, fig. 8):
  four rough metal plates (Beckmann alpha 0.005, 0.02, 0.05, 0.1 from the
  back to the front) reflect four spherical lights of radius 0.03, 0.1, 0.3
  and 0.9 that all emit the same power. BSDF sampling wins for large lights
  on smooth plates, light sampling for small lights on rough plates, and MIS
  does well on all sixteen reflections. Each plate is tilted so that it
  mirrors the row of lights toward the camera.
-->
<scene version="3.0.0">
    <default name="spp" value="64"/>
    <default name="width" value="96"/>
    <default name="height" value="64"/>

    <integrator type="path"/>

    <sensor type="perspective">
        <float name="fov" value="46"/>
        <transform name="to_world">
            <lookat origin="0, 1.2, 7.5" target="0, -1.5, 1.5" up="0, 1, 0"/>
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

    <bsdf type="diffuse" id="wall">
        <rgb name="reflectance" value="0.4, 0.4, 0.4"/>
    </bsdf>
    <!-- Floor and back wall catch the light so the plates have a setting. -->
    <shape type="rectangle">
        <transform name="to_world">
            <scale value="12, 12, 1"/>
            <rotate x="1" angle="-90"/>
            <translate value="0, -2.5, 0"/>
        </transform>
        <ref id="wall"/>
    </shape>
    <shape type="rectangle">
        <transform name="to_world">
            <scale value="12, 8, 1"/>
            <translate value="0, 0, -4"/>
        </transform>
        <ref id="wall"/>
    </shape>

    <shape type="rectangle">
        <transform name="to_world">
            <scale value="4.5, 0.4, 1"/>
            <rotate x="1" angle="-64.773"/>
            <translate value="0, -1.0, 0.0"/>
        </transform>
        <bsdf type="roughconductor">
            <string name="distribution" value="beckmann"/>
            <float name="alpha" value="0.005"/>
            <string name="material" value="none"/>
        </bsdf>
    </shape>
    <shape type="rectangle">
        <transform name="to_world">
            <scale value="4.5, 0.4, 1"/>
            <rotate x="1" angle="-73.539"/>
            <translate value="0, -1.35, 1.2"/>
        </transform>
        <bsdf type="roughconductor">
            <string name="distribution" value="beckmann"/>
            <float name="alpha" value="0.02"/>
            <string name="material" value="none"/>
        </bsdf>
    </shape>
    <shape type="rectangle">
        <transform name="to_world">
            <scale value="4.5, 0.4, 1"/>
            <rotate x="1" angle="-81.209"/>
            <translate value="0, -1.65, 2.4"/>
        </transform>
        <bsdf type="roughconductor">
            <string name="distribution" value="beckmann"/>
            <float name="alpha" value="0.05"/>
            <string name="material" value="none"/>
        </bsdf>
    </shape>
    <shape type="rectangle">
        <transform name="to_world">
            <scale value="4.5, 0.4, 1"/>
            <rotate x="1" angle="-88.847"/>
            <translate value="0, -1.9, 3.6"/>
        </transform>
        <bsdf type="roughconductor">
            <string name="distribution" value="beckmann"/>
            <float name="alpha" value="0.1"/>
            <string name="material" value="none"/>
        </bsdf>
    </shape>

    <shape type="sphere">
        <point name="center" value="-3.75, 2.5, -1.5"/>
        <float name="radius" value="0.03"/>
        <bsdf type="diffuse">
            <rgb name="reflectance" value="0, 0, 0"/>
        </bsdf>
        <emitter type="area">
            <rgb name="radiance" value="720, 720, 720"/>
        </emitter>
    </shape>
    <shape type="sphere">
        <point name="center" value="-1.25, 2.5, -1.5"/>
        <float name="radius" value="0.1"/>
        <bsdf type="diffuse">
            <rgb name="reflectance" value="0, 0, 0"/>
        </bsdf>
        <emitter type="area">
            <rgb name="radiance" value="64.8, 64.8, 64.8"/>
        </emitter>
    </shape>
    <shape type="sphere">
        <point name="center" value="1.25, 2.5, -1.5"/>
        <float name="radius" value="0.3"/>
        <bsdf type="diffuse">
            <rgb name="reflectance" value="0, 0, 0"/>
        </bsdf>
        <emitter type="area">
            <rgb name="radiance" value="7.2, 7.2, 7.2"/>
        </emitter>
    </shape>
    <shape type="sphere">
        <point name="center" value="3.75, 2.5, -1.5"/>
        <float name="radius" value="0.9"/>
        <bsdf type="diffuse">
            <rgb name="reflectance" value="0, 0, 0"/>
        </bsdf>
        <emitter type="area">
            <rgb name="radiance" value="0.8, 0.8, 0.8"/>
        </emitter>
    </shape>
</scene>
