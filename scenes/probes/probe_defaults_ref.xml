<?xml version="1.0" encoding="utf-8"?>
<!--
  Probe: <default>/$name substitution and <ref> sharing. $name is replaced
  textually in any attribute, also inside a longer value ("-$offset, ..."),
  in a plugin type (type="$material") and in a colour ("$light, $light,
  $light"); a BSDF declared once with an id is attached by <ref> to three
  shapes, one of them through <ref name="bsdf" .../>. A rectangle light
  over three diffuse squares on a floor.
-->
<scene version="3.0.0">
    <default name="spp" value="64"/>
    <default name="width" value="48"/>
    <default name="height" value="32"/>
    <default name="depth" value="3"/>
    <default name="material" value="diffuse"/>
    <default name="albedo" value="0.2, 0.7, 0.4"/>
    <default name="offset" value="1.2"/>
    <default name="light" value="6"/>

    <integrator type="path">
        <integer name="max_depth" value="$depth"/>
    </integrator>

    <sensor type="perspective">
        <float name="fov" value="45"/>
        <transform name="to_world">
            <lookat origin="0, 2.5, 4" target="0, 0, 0" up="0, 1, 0"/>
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

    <bsdf type="$material" id="shared">
        <rgb name="reflectance" value="$albedo"/>
    </bsdf>
    <bsdf type="diffuse" id="black">
        <rgb name="reflectance" value="0, 0, 0"/>
    </bsdf>

    <shape type="rectangle">
        <transform name="to_world"><scale value="3, 2, 1"/><rotate x="1" angle="-90"/></transform>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.5, 0.5, 0.5"/></bsdf>
    </shape>
    <shape type="cube">
        <transform name="to_world"><scale value="0.35"/><translate value="-$offset, 0.35, 0"/></transform>
        <ref id="shared"/>
    </shape>
    <shape type="cube">
        <transform name="to_world"><scale value="0.35"/><translate value="0, 0.35, 0"/></transform>
        <ref name="bsdf" id="shared"/>
    </shape>
    <shape type="sphere">
        <point name="center" value="$offset, 0.4, 0"/>
        <float name="radius" value="0.4"/>
        <ref id="shared"/>
    </shape>
    <shape type="rectangle">
        <transform name="to_world"><scale value="0.8, 0.5, 1"/><rotate x="1" angle="90"/><translate y="2"/></transform>
        <ref id="black"/>
        <emitter type="area"><rgb name="radiance" value="$light, $light, $light"/></emitter>
    </shape>
</scene>
