/* Built as if against another version of plugin.h: abi_version 42. */
#include "lambert_base.h"

static const wb_bsdf_type bsdfs[] = {BASE_BSDF("future_lambert", "Lambertian", base_sample)};
static const wb_plugin plugin = {42, "wrong_abi", bsdfs, 1, NULL, 0};

WB_PLUGIN_EXPORT const wb_plugin* warpbench_plugin(void) { return &plugin; }
