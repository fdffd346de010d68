#include "renderer/scene/properties.h"

#include <algorithm>

namespace wb {
namespace {

const char* type_name_of(const Properties::Value& v) {
    static constexpr const char* names[] = {"boolean", "integer", "float", "string", "rgb", "vector", "transform"};
    return names[v.index()];
}

}  // namespace

void Properties::set(const std::string& name, Value value, SourceLocation where) {
    if (where.file.empty()) where.file = where_.file;
    if (entries_.count(name))
        throw InputError(where.file, where.line, fmt::format("property '{}' is specified twice", name));
    entries_.emplace(name, Entry{std::move(value), std::move(where)});
}

const Properties::Entry* Properties::find(const std::string& name) const {
    auto it = entries_.find(name);
    if (it == entries_.end()) return nullptr;
    it->second.queried = true;
    return &it->second;
}

SourceLocation Properties::location_of(const std::string& name) const {
    auto it = entries_.find(name);
    return it == entries_.end() ? where_ : it->second.where;
}

void Properties::fail(const std::string& name, const std::string& what) const {
    const SourceLocation at = location_of(name);
    throw InputError(at.file, at.line, what);
}

template <typename T>
T Properties::get_typed(const std::string& name, const char* type_name) const {
    const Entry* e = find(name);
    if (!e) throw InputError(where_.file, where_.line, fmt::format("missing required property '{}' ({})", name, type_name));
    if (const T* v = std::get_if<T>(&e->value)) return *v;
    throw InputError(e->where.file, e->where.line,
                     fmt::format("property '{}' has type {}, expected {}", name, type_name_of(e->value), type_name));
}

bool Properties::get_bool(const std::string& name) const { return get_typed<bool>(name, "boolean"); }
int64_t Properties::get_int(const std::string& name) const { return get_typed<int64_t>(name, "integer"); }
std::string Properties::get_string(const std::string& name) const { return get_typed<std::string>(name, "string"); }
Vector3f Properties::get_vector(const std::string& name) const { return get_typed<Vector3f>(name, "vector"); }
Transform Properties::get_transform(const std::string& name) const { return get_typed<Transform>(name, "transform"); }

float Properties::get_float(const std::string& name) const {
    const Entry* e = find(name);
    if (e) {
        if (const int64_t* i = std::get_if<int64_t>(&e->value)) return static_cast<float>(*i);
    }
    return get_typed<float>(name, "float");
}

Color3f Properties::get_color(const std::string& name) const {
    const Entry* e = find(name);
    if (e) {
        if (const float* f = std::get_if<float>(&e->value)) return Color3f::Constant(*f);
        if (const int64_t* i = std::get_if<int64_t>(&e->value)) return Color3f::Constant(static_cast<float>(*i));
    }
    return get_typed<Color3f>(name, "rgb");
}

bool Properties::get_bool(const std::string& name, bool def) const { return has(name) ? get_bool(name) : def; }
int64_t Properties::get_int(const std::string& name, int64_t def) const { return has(name) ? get_int(name) : def; }
float Properties::get_float(const std::string& name, float def) const { return has(name) ? get_float(name) : def; }
std::string Properties::get_string(const std::string& name, const std::string& def) const {
    return has(name) ? get_string(name) : def;
}
Color3f Properties::get_color(const std::string& name, const Color3f& def) const {
    return has(name) ? get_color(name) : def;
}
Vector3f Properties::get_vector(const std::string& name, const Vector3f& def) const {
    return has(name) ? get_vector(name) : def;
}
Transform Properties::get_transform(const std::string& name, const Transform& def) const {
    return has(name) ? get_transform(name) : def;
}

float Properties::get_float_in(const std::string& name, float def, float lo, float hi) const {
    const float v = get_float(name, def);
    if (!std::isfinite(v) || v < lo || v > hi)
        fail(name, fmt::format("property '{}' = {} is out of range: expected a finite value in [{}, {}]", name, v, lo, hi));
    return v;
}

std::vector<std::string> Properties::unqueried() const {
    std::vector<std::pair<int, std::string>> found;
    for (const auto& [name, e] : entries_)
        if (!e.queried) found.emplace_back(e.where.line, name);
    std::sort(found.begin(), found.end());
    std::vector<std::string> names;
    for (auto& [line, name] : found) names.push_back(name);
    return names;
}

void Properties::warn_unqueried(const std::string& object_description) const {
    for (const std::string& name : unqueried()) {
        const SourceLocation at = location_of(name);
        warn("{}:{}: property '{}' of {} was given but never used", at.file, at.line, name, object_description);
    }
}

}  // namespace wb
