// The one adapter that makes a plugin's light (sdk/include/warpbench/plugin.h,
// wb_emitter_type) a wb::Emitter, so that the emitter checks, the chi2
// command and the workbench's emitter view run on it unchanged. The ABI's
// conventions are those of renderer/emitters/emitter.h (world space, wi from
// ref toward the light, solid-angle densities); a plugin light answers from
// (ref, wi) alone, so the adapter fills the query's point as ref + distance
// wi and its normal as -wi (a plugin does not say which surface it hit).
//
// Plugin lights are checked, not rendered: they have no shape for a ray to
// hit, and scenes do not create them.
#pragma once

#include "renderer/emitters/emitter.h"
#include "renderer/plugins/plugin_call.h"
#include "renderer/plugins/plugin_library.h"

#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace wb {

class PluginEmitter final : public Emitter {
public:
    // Emitter `index` of `lib`, created from `props` (declared defaults for
    // absent ones); an undeclared property or create() failing is an InputError.
    PluginEmitter(std::shared_ptr<const PluginLibrary> lib, int index, const Properties& props);
    ~PluginEmitter() override;
    PluginEmitter(const PluginEmitter&) = delete;
    PluginEmitter& operator=(const PluginEmitter&) = delete;

    Color3f eval(const EmitterQuery& q) const override;
    EmitterSample sample(EmitterQuery& q, const Point2f& u) const override;
    float pdf(const EmitterQuery& q) const override;
    bool is_delta() const override { return (type_.flags & WB_EMITTER_DELTA) != 0; }
    bool is_environment() const override { return (type_.flags & WB_EMITTER_ENVIRONMENT) != 0; }
    // Unknown (the ABI does not ask for it) and unused: no scene holds a plugin light.
    float power() const override { return 1.0f; }
    std::string to_string() const override { return description_; }

    // The same for n queries: the plugin's batched entry points when it has
    // them, else the one-query forms (batch_checks.h compares the two).
    bool has_batched_forms() const { return type_.sample_n || type_.pdf_n || type_.eval_n; }
    void sample_n(size_t n, EmitterQuery* q, const Point2f* u, EmitterSample* out) const override;
    void pdf_n(size_t n, const EmitterQuery* q, float* out) const override;
    void eval_n(size_t n, const EmitterQuery* q, Color3f* out) const;

    // The query a ray from ref along wi makes of this light (what a query
    // found by a ray hit is for a built-in light).
    static EmitterQuery query(const Point3f& ref, const Vector3f& wi, float distance = Infinity);

    // The reference points the plugin declares (empty: the suite's).
    std::vector<Point3f> declared_reference_points() const;
    const char* name() const { return type_.name; }
    const PluginLibrary& library() const { return *lib_; }

private:
    enum Call { Create, Destroy, Eval, Pdf, Sample, EvalN, PdfN, SampleN, CallCount };
    const PluginCallSite* site(Call c) const { return &sites_[c]; }
    void fill(EmitterQuery& q, const wb_emitter_sample& s) const;

    std::shared_ptr<const PluginLibrary> lib_;
    const wb_emitter_type& type_;
    void* object_ = nullptr;
    std::string description_;
    std::string object_label_;  // "emitter 'name'"
    PluginCallSite sites_[CallCount];
};

// Where the emitter of that name lives among the loaded plugins, if anywhere.
struct PluginEmitterRef {
    std::shared_ptr<const PluginLibrary> lib;
    int index = -1;
};
std::optional<PluginEmitterRef> find_plugin_emitter(const std::string& name);
// The names of every loaded plugin's emitters, in load and table order.
std::vector<std::string> plugin_emitter_names();

// The emitter of `ref` made from key=value text (declared defaults for
// absent keys); an InputError names a key the emitter does not declare.
std::unique_ptr<PluginEmitter> create_plugin_emitter(const PluginEmitterRef& ref,
                                                     const std::map<std::string, std::string>& params);

}  // namespace wb
