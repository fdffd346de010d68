<?xml version="1.0" encoding="utf-8"?>
<!--
  A polygonal luminaire over a diffuse floor: the irradiance from a
  Lambertian polygon has a closed form (Lambert; Arvo 1994, eq. 1),
      E(x) = L / 2 * sum_i Theta_i (Gamma_i . n),
  so the floor's radiance rho / pi * E(x) is known exactly. The pentagon
  (meshes/pentagon.obj, tilted 30 degrees, emitting downward) is black, so
  no light comes back from it, and the floor is a plane, which sees nothing
  of itself: there is no other light transport.
-->
<scene version="3.0.0">
    <default name="spp" value="64"/>
    <default name="res" value="24"/>

    <integrator type="path"/>

    <sensor type="perspective">
        <float name="fov" value="55"/>
        <transform name="to_world">
            <lookat origin="-0.1, 0.6, 0.1" target="-0.45, 0, -0.35" up="0, 1, 0"/>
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

    <shape type="rectangle">
        <transform name="to_world">
            <scale value="6, 6, 1"/>
            <rotate x="1" angle="-90"/>
        </transform>
        <bsdf type="diffuse">
            <rgb name="reflectance" value="0.7, 0.5, 0.3"/>
        </bsdf>
    </shape>

    <shape type="obj">
        <string name="filename" value="meshes/pentagon.obj"/>
        <bsdf type="diffuse">
            <rgb name="reflectance" value="0, 0, 0"/>
        </bsdf>
        <emitter type="area">
            <rgb name="radiance" value="10, 8, 6"/>
        </emitter>
    </shape>
</scene>
