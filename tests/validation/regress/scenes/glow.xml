<?xml version="1.0" encoding="utf-8"?>
<!-- A small noisy scene for the external-renderer tests: two diffuse spheres on
     a floor under a constant sky, path traced (every pixel is noisy, as in a
     real render, and the image is cheap at 32 x 32). -->
<scene version="3.0.0">
    <default name="spp" value="16"/>
    <default name="res" value="32"/>
    <integrator type="path">
        <integer name="max_depth" value="3"/>
    </integrator>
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
    <emitter type="constant">
        <rgb name="radiance" value="1, 0.9, 0.8"/>
    </emitter>
    <bsdf type="diffuse" id="grey">
        <rgb name="reflectance" value="0.6, 0.6, 0.6"/>
    </bsdf>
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
