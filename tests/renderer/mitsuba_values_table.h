// tests/data/mitsuba-values.json (written by `scripts/mitsuba-defaults
// values`): Mitsuba 3's own BSDF, Fresnel and emitter values, read once.
#pragma once

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <fstream>
#include <string>

namespace wb::test {

inline const nlohmann::json& mitsuba_values_table() {
    static const nlohmann::json t = [] {
        std::ifstream in(std::string(WARPBENCH_SOURCE_DIR) + "/tests/data/mitsuba-values.json");
        EXPECT_TRUE(in.good()) << "tests/data/mitsuba-values.json is missing (scripts/mitsuba-defaults values)";
        return nlohmann::json::parse(in);
    }();
    return t;
}

}  // namespace wb::test
