// A plugin's warp (sdk/include/warpbench/plugin.h) as a C++ object: made from
// its declared parameters, answering sample, pdf and (optionally) inverse.
#pragma once

#include "renderer/core/math.h"
#include "renderer/plugins/plugin_library.h"

#include <map>
#include <memory>
#include <optional>
#include <string>

namespace wb {

class PluginWarp {
public:
    // Warp `index` of `lib`, created from `props` (declared defaults for
    // absent ones); create() failing is an InputError.
    PluginWarp(std::shared_ptr<const PluginLibrary> lib, int index, const Properties& props);
    ~PluginWarp();
    PluginWarp(const PluginWarp&) = delete;
    PluginWarp& operator=(const PluginWarp&) = delete;

    Vector3f sample(const Point2f& u) const;
    float pdf(const Vector3f& p) const;
    // The same for n points at once: the plugin's batched entry points when
    // it has them.
    void sample_n(size_t n, const Point2f* u, Vector3f* out) const;
    void pdf_n(size_t n, const Vector3f* p, float* out) const;
    // The variates that sample() maps to p, when the plugin has an inverse.
    bool has_inverse() const { return type_.inverse != nullptr; }
    std::optional<Point2f> inverse(const Vector3f& p) const;

    wb_domain domain() const { return type_.domain; }
    const char* name() const { return type_.name; }
    const PluginLibrary& library() const { return *lib_; }

private:
    std::shared_ptr<const PluginLibrary> lib_;
    const wb_warp_type& type_;
    void* object_ = nullptr;
};

// Where the warp of that name lives among the loaded plugins, if anywhere.
struct PluginWarpRef {
    std::shared_ptr<const PluginLibrary> lib;
    int index = -1;
};
std::optional<PluginWarpRef> find_plugin_warp(const std::string& name);

// The warp of `ref` made from key=value text (declared defaults for absent
// keys); an InputError names a key the warp does not declare.
std::shared_ptr<const PluginWarp> create_plugin_warp(const PluginWarpRef& ref,
                                                     const std::map<std::string, std::string>& params);

}  // namespace wb
