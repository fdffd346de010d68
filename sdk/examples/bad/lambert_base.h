/* A correct Lambertian with an unused parameter "alpha" (range [1e-3, 1],
 * logarithmic, default 0.1), shared by the broken plugins of this folder:
 * each file includes it and breaks one thing, usually only for alpha < 0.01
 * (the low end of the range, which `check` sweeps) so that every other
 * configuration passes. C99 and C++. */
#ifndef LAMBERT_BASE_H
#define LAMBERT_BASE_H

#include <warpbench/plugin.h>

#include <math.h>
#include <stdlib.h>

#define PI 3.14159265358979323846f

typedef struct lambert {
    float alpha;
} lambert;

static const wb_param base_params[] = {
    {"alpha", "roughness (unused)", WB_PARAM_FLOAT, 1, {0.1f, 0, {0, 0, 0}, 0}, 1e-3f, 1.0f, WB_PARAM_LOG, NULL, 0},
};

static void* base_create(const wb_param_value* values, char* error, size_t error_size) {
    lambert* b = (lambert*)malloc(sizeof *b);
    (void)error, (void)error_size;
    if (b) b->alpha = values[0].f;
    return b;
}
static void base_destroy(void* b) { free(b); }
static float base_alpha(const void* b) { return ((const lambert*)b)->alpha; }

static wb_rgb base_eval(const void* b, wb_vec3 wi, wb_vec3 wo, wb_measure measure) {
    const float f = (measure == WB_MEASURE_SOLID_ANGLE && wi.z > 0 && wo.z > 0) ? 0.5f / PI : 0;
    wb_rgb c = {f, f, f};
    (void)b;
    return c;
}

static float base_pdf(const void* b, wb_vec3 wi, wb_vec3 wo, wb_measure measure) {
    (void)b;
    return (measure == WB_MEASURE_SOLID_ANGLE && wi.z > 0 && wo.z > 0) ? wo.z / PI : 0;
}

static wb_bsdf_sample base_sample(const void* b, wb_vec3 wi, float u_lobe, float u1, float u2) {
    wb_bsdf_sample s = {{0, 0, 1}, {0, 0, 0}, 0, 1, WB_MEASURE_SOLID_ANGLE};
    const float r = sqrtf(u1), phi = 2 * PI * u2;
    (void)u_lobe;
    if (wi.z <= 0) return s;
    s.wo.x = r * cosf(phi), s.wo.y = r * sinf(phi), s.wo.z = sqrtf(1 - u1);
    s.pdf = base_pdf(b, wi, s.wo, WB_MEASURE_SOLID_ANGLE);
    if (s.pdf > 0) s.weight.r = s.weight.g = s.weight.b = 0.5f;
    return s;
}

/* A table entry: NAME with the base functions but SAMPLE. */
#define BASE_BSDF(NAME, DESCRIPTION, SAMPLE)                                                                   \
    {NAME, DESCRIPTION, 0, base_params, 1, base_create, base_destroy, base_eval, base_pdf, SAMPLE, NULL, NULL, NULL}

#endif
