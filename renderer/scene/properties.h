// A typed property bag: what a loader reads from a scene file for one object
// (BSDF, shape, emitter, ...), in canonical (Mitsuba-style) names. Each value
// remembers where it was written, so that type errors name the file and line,
// and whether anybody asked for it, so that unused properties can be reported.
#pragma once

#include "renderer/core/color.h"
#include "renderer/core/log.h"
#include "renderer/core/transform.h"

#include <map>
#include <optional>
#include <string>
#include <variant>
#include <vector>

namespace wb {

// Where something was written: file and 1-based line (0 = unknown).
struct SourceLocation {
    std::string file;
    int line = 0;
};

class Properties {
public:
    using Value = std::variant<bool, int64_t, float, std::string, Color3f, Vector3f, Transform>;

    Properties() = default;
    explicit Properties(SourceLocation where) : where_(std::move(where)) {}

    // Location of the object these properties belong to.
    const SourceLocation& location() const { return where_; }
    void set_location(SourceLocation where) { where_ = std::move(where); }

    // Setting a name twice is an input error (both dialects forbid it).
    void set(const std::string& name, Value value, SourceLocation where = {});
    bool has(const std::string& name) const { return entries_.count(name) != 0; }
    void remove(const std::string& name) { entries_.erase(name); }

    // Required getters throw InputError naming the object when missing, and
    // the property's own line when it has the wrong type.
    bool get_bool(const std::string& name) const;
    int64_t get_int(const std::string& name) const;
    float get_float(const std::string& name) const;  // integers are accepted
    std::string get_string(const std::string& name) const;
    Color3f get_color(const std::string& name) const;  // a float f is accepted as (f, f, f)
    Vector3f get_vector(const std::string& name) const;  // points and vectors
    Transform get_transform(const std::string& name) const;

    bool get_bool(const std::string& name, bool def) const;
    int64_t get_int(const std::string& name, int64_t def) const;
    float get_float(const std::string& name, float def) const;
    std::string get_string(const std::string& name, const std::string& def) const;
    Color3f get_color(const std::string& name, const Color3f& def) const;
    Vector3f get_vector(const std::string& name, const Vector3f& def) const;
    Transform get_transform(const std::string& name, const Transform& def) const;

    // Range-checked floats: NaN, Inf, or outside [lo, hi] is an input error.
    float get_float_in(const std::string& name, float def, float lo, float hi) const;

    // Names never read by any getter, in file order of their lines.
    std::vector<std::string> unqueried() const;
    // Emits one warning per unused property: "file:line: property 'x' was given but never used".
    void warn_unqueried(const std::string& object_description) const;

    // An error located at the property `name` (or at the object when absent).
    [[noreturn]] void fail(const std::string& name, const std::string& what) const;
    SourceLocation location_of(const std::string& name) const;

private:
    struct Entry {
        Value value;
        SourceLocation where;
        mutable bool queried = false;
    };
    const Entry* find(const std::string& name) const;
    template <typename T>
    T get_typed(const std::string& name, const char* type_name) const;

    SourceLocation where_;
    std::map<std::string, Entry> entries_;
};

}  // namespace wb
