<?xml version="1.0" encoding="utf-8"?>
<!-- A small diffuse-only scene for the regress tests: two spheres on a floor. -->
<scene version="3.0.0">
    <default name="spp" value="8"/>
    <default name="res" value="48"/>
    <integrator type="normals"/>
    <sensor type="perspective">
        <float name="fov" value="45"/>
        <transform name="to_world">
            <lookat origin="0, 1, 4" target="0, 0, 0" up="0, 1, 0"/>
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
    <bsdf type="diffuse" id="grey"/>
    <shape type="sphere">
        <point name="center" value="-0.6, 0, 0"/>
        <float name="radius" value="0.5"/>
        <ref id="grey"/>
    </shape>
    <shape type="sphere">
        <point name="center" value="0.6, 0.1, -0.4"/>
        <float name="radius" value="0.6"/>
        <ref id="grey"/>
    </shape>
    <shape type="rectangle">
        <transform name="to_world">
            <scale value="3"/>
            <rotate x="1" angle="-90"/>
            <translate value="0, -0.5, 0"/>
        </transform>
        <ref id="grey"/>
    </shape>
</scene>
