<?xml version="1.0" encoding="utf-8"?>
<!-- A Nori ttest file with scene children: the mean luminance of the radiance
     along random rays through each scene's 1 x 1 camera, against references.

     Every scene is the same analytic configuration, rendered by a different
     integrator: the camera (fov 0.001 degrees) sees the top point of a diffuse
     sphere (albedo 0.5, normal +z), lit by a black spherical area light of
     radiance 36 and radius 0.5 centred 3 above that point. The light subtends
     a cone of sin^2 = (0.5 / 3)^2 = 1/36 around the normal, so the irradiance
     is E = pi L sin^2 = pi and the reflected radiance 0.5 / pi * E = 0.5.
     Nothing else is seen: the receiver is convex and the light reflects
     nothing. -->
<test type="ttest">
	<string name="references" value="0.5, 0.5, 0.5, 0.5"/>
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

	<scene>
		<integrator type="path_ems"/>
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

	<scene>
		<integrator type="path_mats"/>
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

	<scene>
		<integrator type="whitted"/>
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
