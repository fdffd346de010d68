// Every input the fuzzers found a crash, hang or runaway allocation on is
// kept in tests/data/fuzz/ and must now be rejected with a clean InputError.
#include "renderer/core/log.h"
#include "renderer/image/exr.h"
#include "renderer/scene/scene.h"
#include "renderer/shapes/obj.h"
#include "validation/regress/suite.h"

#include <gtest/gtest.h>

#include <filesystem>

namespace wb {
namespace {

namespace fs = std::filesystem;

void load_by_extension(const fs::path& path) {
    const std::string ext = path.extension().string();
    if (ext == ".exr") read_exr(path.string());
    else if (ext == ".obj") load_obj(path.string(), {"fuzz.xml", 1});
    else if (ext == ".xml") load_scene(path.string());
    else if (ext == ".json") regress::load_suite(path.string());
    else FAIL() << "no loader for " << path;
}

TEST(FuzzRegressions, EveryFoundInputIsACleanInputError) {
    const fs::path dir = fs::path(WARPBENCH_SOURCE_DIR) / "tests/data/fuzz";
    int count = 0;
    for (const auto& entry : fs::directory_iterator(dir)) {
        SCOPED_TRACE(entry.path().string());
        EXPECT_THROW(load_by_extension(entry.path()), InputError);
        ++count;
    }
    EXPECT_GT(count, 0);
}

}  // namespace
}  // namespace wb
