<?xml version="1.0" encoding="utf-8"?>
<!--
  Probe: twosided wrapping. Mitsuba's diffuse BSDF is one-sided: seen from
  the side opposite its normal it reflects nothing. twosided gives the
  back the same BSDF. A point light beside the camera; top row, facing
  the camera: diffuse, twosided diffuse (both lit alike); bottom row,
  turned away (rotate y 180): diffuse (black) and twosided diffuse (lit
  as the top one). A dim diffuse backdrop shows the black one's outline.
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
            <lookat origin="0, 0, 5" target="0, 0, 0" up="0, 1, 0"/>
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

    <emitter type="point">
        <point name="position" value="0.5, 0.6, 4.5"/>
        <rgb name="intensity" value="20, 20, 20"/>
    </emitter>
    <shape type="rectangle">
        <transform name="to_world"><scale value="5, 3, 1"/><translate z="-1"/></transform>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.1, 0.1, 0.1"/></bsdf>
    </shape>
    <shape type="rectangle">
        <transform name="to_world"><scale value="0.8"/><translate x="-1" y="0.9"/></transform>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.8, 0.4, 0.2"/></bsdf>
    </shape>
    <shape type="rectangle">
        <transform name="to_world"><scale value="0.8"/><translate x="1" y="0.9"/></transform>
        <bsdf type="twosided"><bsdf type="diffuse"><rgb name="reflectance" value="0.2, 0.5, 0.8"/></bsdf></bsdf>
    </shape>
    <shape type="rectangle">
        <transform name="to_world"><scale value="0.8"/><rotate y="1" angle="180"/><translate x="-1" y="-0.9"/></transform>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.8, 0.4, 0.2"/></bsdf>
    </shape>
    <shape type="rectangle">
        <transform name="to_world"><scale value="0.8"/><rotate y="1" angle="180"/><translate x="1" y="-0.9"/></transform>
        <bsdf type="twosided"><bsdf type="diffuse"><rgb name="reflectance" value="0.2, 0.5, 0.8"/></bsdf></bsdf>
    </shape>
</scene>
