<?xml version="1.0" encoding="utf-8"?>
<!-- ttest-scene.xml's analytic scene (reflected radiance 0.5) with a wrong
     reference, 0.55: `warpbench test` must reject it and exit 1. -->
<test type="ttest">
	<string name="references" value="0.55"/>
	<integer name="sampleCount" value="20000"/>

	<scene>
		<integrator type="path_mis"/>
		<camera type="perspective">
			<float name="fov" value="0.001"/>
			<transform name="toWorld">
				<lookat origin="2, 0, 3" target="0, 0, 1" up="0, 0, 1"/>
			</transform>
			<integer name="width" value="1"/>
			<integer name="height" value="1"/>
		</camera>
		<mesh type="sphere">
			<point name="center" value="0, 0, 0"/>
			<float name="radius" value="1"/>
			<bsdf type="diffuse">
				<color name="albedo" value="0.5, 0.5, 0.5"/>
			</bsdf>
		</mesh>
		<mesh type="sphere">
			<point name="center" value="0, 0, 4"/>
			<float name="radius" value="0.5"/>
			<bsdf type="diffuse">
				<color name="albedo" value="0, 0, 0"/>
			</bsdf>
			<emitter type="area">
				<color name="radiance" value="36, 36, 36"/>
			</emitter>
		</mesh>
	</scene>
</test>
