// Colormaps shared by the heatmap and image shaders. Each is a piecewise
// linear ramp through anchor colours sampled from the published maps
// (turbo: Mikhailov 2019; magma: van der Walt & Smith 2015), so the GUI and
// its colour bars use exactly the same mapping.
const int COLORMAP_MAGMA = 0;
const int COLORMAP_TURBO = 1;
const int COLORMAP_DIVERGING = 2;

vec3 ramp9(vec3 c[9], float t) {
    float x = clamp(t, 0.0, 1.0) * 8.0;
    int i = min(int(floor(x)), 7);
    return mix(c[i], c[i + 1], x - float(i));
}

vec3 magma(float t) {
    vec3 c[9] = vec3[9](vec3(0.001, 0.000, 0.014), vec3(0.110, 0.063, 0.267), vec3(0.310, 0.071, 0.482),
                        vec3(0.506, 0.145, 0.506), vec3(0.710, 0.212, 0.478), vec3(0.898, 0.314, 0.392),
                        vec3(0.984, 0.529, 0.380), vec3(0.996, 0.761, 0.529), vec3(0.987, 0.991, 0.750));
    return ramp9(c, t);
}

vec3 turbo(float t) {
    vec3 c[9] = vec3[9](vec3(0.190, 0.072, 0.232), vec3(0.266, 0.400, 0.861), vec3(0.166, 0.681, 0.984),
                        vec3(0.099, 0.892, 0.728), vec3(0.465, 0.992, 0.371), vec3(0.830, 0.910, 0.204),
                        vec3(0.991, 0.644, 0.193), vec3(0.890, 0.305, 0.050), vec3(0.480, 0.016, 0.011));
    return ramp9(c, t);
}

// Blue - white - red for signed data; t = 0.5 is zero.
vec3 diverging(float t) {
    vec3 c[9] = vec3[9](vec3(0.085, 0.180, 0.550), vec3(0.200, 0.360, 0.760), vec3(0.440, 0.600, 0.880),
                        vec3(0.730, 0.820, 0.950), vec3(0.970, 0.970, 0.970), vec3(0.960, 0.760, 0.680),
                        vec3(0.900, 0.480, 0.380), vec3(0.760, 0.200, 0.170), vec3(0.500, 0.020, 0.080));
    return ramp9(c, t);
}

vec3 apply_colormap(int map, float t) {
    if (map == COLORMAP_TURBO) return turbo(t);
    if (map == COLORMAP_DIVERGING) return diverging(t);
    return magma(t);
}
