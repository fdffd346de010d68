<?xml version="1.0" encoding="utf-8"?>
<!-- A Nori chi2test file: the microfacet BSDF at a few roughnesses, plus a
     diffuse and a dielectric-free rough case (sampleCount reduced so that
     ctest stays fast). -->
<test type="chi2test">
	<float name="significanceLevel" value="0.01"/>
	<integer name="sampleCount" value="100000"/>
	<integer name="testCount" value="3"/>
	<bsdf type="microfacet">
		<float name="alpha" value="0.6"/>
		<color name="kd" value="0, 0, 0"/>
	</bsdf>
	<bsdf type="microfacet">
		<float name="alpha" value="0.2"/>
		<color name="kd" value="0.5, 0.5, 0.5"/>
		<float name="intIOR" value="1.7"/>
	</bsdf>
	<bsdf type="diffuse">
		<color name="albedo" value="0.5, 0.5, 0.5"/>
	</bsdf>
</test>
