/* A shared library without the entry point warpbench_plugin (misspelt). */
#include <warpbench/plugin.h>

WB_PLUGIN_EXPORT const wb_plugin* warpbench_plugins(void) { return NULL; }
