<?xml version="1.0" encoding="utf-8"?>
<!-- A Nori ttest file with bsdf children: the mean luminance of the sample
     weight at wi = spherical(angle, 0) against references, BSDF by BSDF and
     angle by angle. A diffuse BSDF's weight is its albedo; a mirror's is 1. -->
<test type="ttest">
	<string name="angles" value="0, 30, 60, 89"/>
	<string name="references" value="0.5, 0.5, 0.5, 0.5, 1, 1, 1, 1"/>
	<integer name="sampleCount" value="10000"/>
	<bsdf type="diffuse">
		<color name="albedo" value="0.5, 0.5, 0.5"/>
	</bsdf>
	<bsdf type="mirror"/>
</test>
