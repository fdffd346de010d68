/* A one-BSDF plugin for the loader's tests, built twice: as "A" (albedo 0.25)
 * and, with -DVARIANT_B, as "B" (albedo 0.75). A Lambertian reflector. */
#include <warpbench/plugin.h>

#include <math.h>
#include <stdlib.h>
#include <string.h>

#ifdef VARIANT_B
#define ALBEDO 0.75f
#define DESCRIPTION "B"
#else
#define ALBEDO 0.25f
#define DESCRIPTION "A"
#endif

static const float InvPi = 0.31830988618f;

static void* create(const wb_param_value* values, char* error, size_t size) {
    (void)values, (void)error, (void)size;
    return malloc(1);
}

static wb_rgb eval(const void* bsdf, wb_vec3 wi, wb_vec3 wo, wb_measure measure) {
    (void)bsdf;
    const float f = measure == WB_MEASURE_SOLID_ANGLE && wi.z > 0 && wo.z > 0 ? ALBEDO * InvPi : 0;
    wb_rgb c = {f, f, f};
    return c;
}

static float pdf(const void* bsdf, wb_vec3 wi, wb_vec3 wo, wb_measure measure) {
    (void)bsdf;
    return measure == WB_MEASURE_SOLID_ANGLE && wi.z > 0 && wo.z > 0 ? wo.z * InvPi : 0;
}

static wb_bsdf_sample sample(const void* bsdf, wb_vec3 wi, float u_lobe, float u1, float u2) {
    wb_bsdf_sample s;
    memset(&s, 0, sizeof s);
    s.eta = 1;
    (void)u_lobe;
    if (wi.z <= 0) return s;
    const float r = sqrtf(u1), phi = 6.2831853f * u2;
    s.wo.x = r * cosf(phi);
    s.wo.y = r * sinf(phi);
    s.wo.z = sqrtf(1 - u1);
    s.pdf = pdf(bsdf, wi, s.wo, WB_MEASURE_SOLID_ANGLE);
    if (s.pdf > 0) s.weight.r = s.weight.g = s.weight.b = ALBEDO;
    return s;
}

static const wb_bsdf_type bsdfs[] = {{.name = "reload_test", .description = DESCRIPTION, .create = create,
                                      .destroy = free, .eval = eval, .pdf = pdf, .sample = sample}};
static const wb_plugin plugin = {WB_PLUGIN_ABI_VERSION, "reload_test", bsdfs, 1, NULL, 0};

WB_PLUGIN_EXPORT const wb_plugin* warpbench_plugin(void) { return &plugin; }
