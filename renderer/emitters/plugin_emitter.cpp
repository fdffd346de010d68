#include "renderer/emitters/plugin_emitter.h"

#include "renderer/bsdfs/catalog.h"
#include "renderer/plugins/plugin_registry.h"

namespace wb {
namespace {

wb_vec3 to_abi(const Vector3f& v) { return {v.x(), v.y(), v.z()}; }
Vector3f from_abi(const wb_vec3& v) { return {v.x, v.y, v.z}; }
Color3f from_abi(const wb_rgb& c) { return {c.r, c.g, c.b}; }

// The refs and directions of n queries as the ABI's arrays.
struct AbiQueries {
    std::vector<wb_vec3> ref, wi;
    AbiQueries(size_t n, const EmitterQuery* q) : ref(n), wi(n) {
        for (size_t i = 0; i < n; ++i) {
            ref[i] = to_abi(q[i].ref);
            wi[i] = to_abi(q[i].wi);
        }
    }
};

}  // namespace

PluginEmitter::PluginEmitter(std::shared_ptr<const PluginLibrary> lib, int index, const Properties& props)
    : lib_(std::move(lib)), type_(lib_->table().emitters[index]) {
    const std::vector<DeclaredParam>& params = lib_->emitter_params(index);
    const std::vector<wb_param_value> values = read_param_values(params, props);
    const std::string what = fmt::format("plugin emitter '{}' ({})", type_.name, lib_->path());
    require_declared(params, props, what);
    object_label_ = fmt::format("emitter '{}'", type_.name);
    const char* names[CallCount] = {"create()", "destroy()", "eval()", "pdf()", "sample()", "eval_n()", "pdf_n()", "sample_n()"};
    for (int c = 0; c < CallCount; ++c) sites_[c] = {lib_->path().c_str(), object_label_.c_str(), names[c]};
    PluginCallScope scope(site(Create));
    object_ = create_plugin_object(type_.create, values, what, props.location());
    description_ = fmt::format("{} [plugin {}]", type_.name, lib_->name());
}

PluginEmitter::~PluginEmitter() {
    PluginCallScope scope(site(Destroy));
    type_.destroy(object_);
}

EmitterQuery PluginEmitter::query(const Point3f& ref, const Vector3f& wi, float distance) {
    EmitterQuery q(ref);
    q.wi = wi;
    q.distance = distance;
    q.p = std::isfinite(distance) ? Point3f(ref + distance * wi) : ref;
    q.n = -wi;
    return q;
}

void PluginEmitter::fill(EmitterQuery& q, const wb_emitter_sample& s) const {
    q = query(q.ref, from_abi(s.wi), s.distance);
}

Color3f PluginEmitter::eval(const EmitterQuery& q) const {
    PluginCallScope scope(site(Eval));
    return from_abi(type_.eval(object_, to_abi(q.ref), to_abi(q.wi)));
}

float PluginEmitter::pdf(const EmitterQuery& q) const {
    PluginCallScope scope(site(Pdf));
    return type_.pdf(object_, to_abi(q.ref), to_abi(q.wi));
}

EmitterSample PluginEmitter::sample(EmitterQuery& q, const Point2f& u) const {
    PluginCallScope scope(site(Sample));
    const wb_emitter_sample s = type_.sample(object_, to_abi(q.ref), u.x(), u.y());
    fill(q, s);
    return {from_abi(s.weight), s.pdf};
}

void PluginEmitter::sample_n(size_t n, EmitterQuery* q, const Point2f* u, EmitterSample* out) const {
    if (!type_.sample_n) return Emitter::sample_n(n, q, u, out);
    const AbiQueries abi(n, q);
    std::vector<float> uu(2 * n);
    for (size_t i = 0; i < n; ++i) {
        uu[2 * i] = u[i].x();
        uu[2 * i + 1] = u[i].y();
    }
    std::vector<wb_emitter_sample> samples(n);
    {
        PluginCallScope scope(site(SampleN));
        type_.sample_n(object_, n, abi.ref.data(), uu.data(), samples.data());
    }
    for (size_t i = 0; i < n; ++i) {
        fill(q[i], samples[i]);
        out[i] = {from_abi(samples[i].weight), samples[i].pdf};
    }
}

void PluginEmitter::pdf_n(size_t n, const EmitterQuery* q, float* out) const {
    if (!type_.pdf_n) return Emitter::pdf_n(n, q, out);
    const AbiQueries abi(n, q);
    PluginCallScope scope(site(PdfN));
    type_.pdf_n(object_, n, abi.ref.data(), abi.wi.data(), out);
}

void PluginEmitter::eval_n(size_t n, const EmitterQuery* q, Color3f* out) const {
    if (!type_.eval_n) {
        for (size_t i = 0; i < n; ++i) out[i] = eval(q[i]);
        return;
    }
    const AbiQueries abi(n, q);
    std::vector<wb_rgb> values(n);
    {
        PluginCallScope scope(site(EvalN));
        type_.eval_n(object_, n, abi.ref.data(), abi.wi.data(), values.data());
    }
    for (size_t i = 0; i < n; ++i) out[i] = from_abi(values[i]);
}

std::vector<Point3f> PluginEmitter::declared_reference_points() const {
    std::vector<Point3f> points;
    for (int i = 0; i < type_.reference_point_count; ++i) points.push_back(from_abi(type_.reference_points[i]));
    return points;
}

std::optional<PluginEmitterRef> find_plugin_emitter(const std::string& name) {
    for (const auto& lib : loaded_plugins())
        for (int i = 0; i < lib->table().emitter_count; ++i)
            if (name == lib->table().emitters[i].name) return PluginEmitterRef{lib, i};
    return std::nullopt;
}

std::vector<std::string> plugin_emitter_names() {
    std::vector<std::string> names;
    for (const auto& lib : loaded_plugins())
        for (int i = 0; i < lib->table().emitter_count; ++i) names.emplace_back(lib->table().emitters[i].name);
    return names;
}

std::unique_ptr<PluginEmitter> create_plugin_emitter(const PluginEmitterRef& ref,
                                                     const std::map<std::string, std::string>& params) {
    Properties props({"<parameters>", 0});
    for (const auto& [key, text] : params) props.set(key, parse_param_value(text));
    return std::make_unique<PluginEmitter>(ref.lib, ref.index, props);
}

}  // namespace wb
