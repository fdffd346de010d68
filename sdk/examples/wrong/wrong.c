/* Deliberately wrong objects: `warpbench check --plugin wrong.so` must fail
 * each with the check named below, and exit 1.
 *   lambert_pdf_missing_cosine     cosine-weighted samples, pdf() says 1/pi   -> chi2
 *   lambert_weight_missing_cosine  weight f / pdf, without |cos theta_o|      -> consistency
 *   lambert_eval_n_doubled         eval_n twice eval (sample, eval, pdf right) -> batch
 *   disk_linear_radius (warp)      r = u1 on the disk, pdf says 1/pi          -> chi2
 * Everything else about them is right, so that only that check trips. */
#include <warpbench/plugin.h>

#include <math.h>
#include <stdlib.h>

#define PI 3.14159265358979323846f

typedef struct lambert {
    float albedo;
} lambert;

static const wb_param params[] = {
    {.name = "reflectance", .description = "albedo", .kind = WB_PARAM_FLOAT, .has_default = 1,
     .default_value = {.f = 0.5f}, .min = 0.2f, .max = 0.8f},
};

static void* create(const wb_param_value* values, char* error, size_t error_size) {
    lambert* b = malloc(sizeof *b);
    (void)error, (void)error_size;
    if (b) b->albedo = values[0].f;
    return b;
}
static void destroy(void* b) { free(b); }

static int lit(wb_vec3 wi, wb_vec3 wo, wb_measure m) { return m == WB_MEASURE_SOLID_ANGLE && wi.z > 0 && wo.z > 0; }

static wb_rgb eval(const void* b, wb_vec3 wi, wb_vec3 wo, wb_measure measure) {
    const float f = lit(wi, wo, measure) ? ((const lambert*)b)->albedo / PI : 0;
    wb_rgb c = {f, f, f};
    return c;
}

/* Right: cos theta_o / pi.  Wrong: 1 / pi, which integrates to 2. */
static float pdf_right(const void* b, wb_vec3 wi, wb_vec3 wo, wb_measure measure) {
    (void)b;
    return lit(wi, wo, measure) ? wo.z / PI : 0;
}
static float pdf_missing_cosine(const void* b, wb_vec3 wi, wb_vec3 wo, wb_measure measure) {
    (void)b;
    return lit(wi, wo, measure) ? 1 / PI : 0;
}

static wb_rgb scaled(wb_rgb c, float s) {
    c.r *= s, c.g *= s, c.b *= s;
    return c;
}

static wb_vec3 cosine_direction(float u1, float u2) {
    const float r = sqrtf(u1), phi = 2 * PI * u2;
    wb_vec3 w = {r * cosf(phi), r * sinf(phi), sqrtf(1 - u1)};
    return w;
}

/* pdf and weight agree with pdf() and eval() (weight = eval cos / pdf): only chi2 can see it. */
static wb_bsdf_sample sample_pdf_missing_cosine(const void* b, wb_vec3 wi, float u_lobe, float u1, float u2) {
    wb_bsdf_sample s = {{0, 0, 1}, {0, 0, 0}, 0, 1, WB_MEASURE_SOLID_ANGLE};
    (void)u_lobe;
    if (wi.z <= 0) return s;
    s.wo = cosine_direction(u1, u2);
    s.pdf = pdf_missing_cosine(b, wi, s.wo, WB_MEASURE_SOLID_ANGLE);
    if (s.pdf > 0) s.weight = scaled(eval(b, wi, s.wo, WB_MEASURE_SOLID_ANGLE), s.wo.z / s.pdf);
    return s;
}

/* Directions and pdf right (chi2 passes); weight = f / pdf = albedo / cos theta_o. */
static wb_bsdf_sample sample_weight_missing_cosine(const void* b, wb_vec3 wi, float u_lobe, float u1, float u2) {
    wb_bsdf_sample s = {{0, 0, 1}, {0, 0, 0}, 0, 1, WB_MEASURE_SOLID_ANGLE};
    (void)u_lobe;
    if (wi.z <= 0) return s;
    s.wo = cosine_direction(u1, u2);
    s.pdf = pdf_right(b, wi, s.wo, WB_MEASURE_SOLID_ANGLE);
    if (s.pdf > 0) s.weight = scaled(eval(b, wi, s.wo, WB_MEASURE_SOLID_ANGLE), 1 / s.pdf);
    return s;
}

/* All right one query at a time; the batched eval answers twice eval. */
static wb_bsdf_sample sample_right(const void* b, wb_vec3 wi, float u_lobe, float u1, float u2) {
    wb_bsdf_sample s = {{0, 0, 1}, {0, 0, 0}, 0, 1, WB_MEASURE_SOLID_ANGLE};
    (void)u_lobe;
    if (wi.z <= 0) return s;
    s.wo = cosine_direction(u1, u2);
    s.pdf = pdf_right(b, wi, s.wo, WB_MEASURE_SOLID_ANGLE);
    if (s.pdf > 0) s.weight = scaled(eval(b, wi, s.wo, WB_MEASURE_SOLID_ANGLE), s.wo.z / s.pdf);
    return s;
}
static void eval_n_doubled(const void* b, size_t n, const wb_vec3* wi, const wb_vec3* wo, wb_measure measure,
                           wb_rgb* out) {
    for (size_t i = 0; i < n; ++i) out[i] = scaled(eval(b, wi[i], wo[i], measure), 2);
}

/* ---- disk_linear_radius: r = u1 instead of sqrt(u1) --------------------- */

static int warp_object;
static void* warp_create(const wb_param_value* values, char* error, size_t error_size) {
    (void)values, (void)error, (void)error_size;
    return &warp_object;
}
static void warp_destroy(void* w) { (void)w; }
static wb_vec3 disk_sample(const void* w, float u1, float u2) {
    wb_vec3 p = {u1 * cosf(2 * PI * u2), u1 * sinf(2 * PI * u2), 0};
    (void)w;
    return p;
}
static float disk_pdf(const void* w, wb_vec3 p) {
    (void)w;
    return p.x * p.x + p.y * p.y <= 1 ? 1 / PI : 0;
}

static const wb_bsdf_type bsdfs[] = {
    {.name = "lambert_pdf_missing_cosine", .description = "cosine sampling, pdf() = 1/pi (wrong)",
     .params = params, .param_count = 1, .create = create, .destroy = destroy, .eval = eval,
     .pdf = pdf_missing_cosine, .sample = sample_pdf_missing_cosine},
    {.name = "lambert_weight_missing_cosine", .description = "weight = f / pdf, no cosine (wrong)",
     .params = params, .param_count = 1, .create = create, .destroy = destroy, .eval = eval,
     .pdf = pdf_right, .sample = sample_weight_missing_cosine},
    {.name = "lambert_eval_n_doubled", .description = "eval_n = 2 eval, the rest right (wrong)",
     .params = params, .param_count = 1, .create = create, .destroy = destroy, .eval = eval,
     .pdf = pdf_right, .sample = sample_right, .eval_n = eval_n_doubled},
};

static const wb_warp_type warps[] = {
    {.name = "disk_linear_radius", .description = "r = u1 on the disk, pdf 1/pi (wrong)",
     .domain = WB_DOMAIN_DISK, .create = warp_create, .destroy = warp_destroy, .sample = disk_sample,
     .pdf = disk_pdf},
};

static const wb_plugin plugin = {WB_PLUGIN_ABI_VERSION, "wrong", bsdfs, 3, warps, 1};

WB_PLUGIN_EXPORT const wb_plugin* warpbench_plugin(void) { return &plugin; }
