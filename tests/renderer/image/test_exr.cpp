#include "renderer/image/exr.h"

#include "renderer/core/log.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

namespace wb {
namespace {

namespace fs = std::filesystem;

class ExrTest : public ::testing::Test {
protected:
    void SetUp() override {
        dir_ = fs::temp_directory_path() / fmt::format("wb_exr_{}_{}", ::getpid(),
                                                       ::testing::UnitTest::GetInstance()->current_test_info()->name());
        fs::remove_all(dir_);
        fs::create_directories(dir_);
    }
    void TearDown() override { fs::remove_all(dir_); }
    std::string path(const std::string& name) const { return (dir_ / name).string(); }
    size_t file_count() const { return static_cast<size_t>(std::distance(fs::directory_iterator(dir_), {})); }

    fs::path dir_;
};

Image render_layout_image(int w, int h) {
    std::vector<std::string> channels = RgbChannels;
    channels.insert(channels.end(), VarianceChannels.begin(), VarianceChannels.end());
    channels.push_back(EffectiveSampleCountChannel);
    Image image(w, h, channels);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x)
            for (int c = 0; c < image.channel_count(); ++c)
                // Values needing full float precision (not representable as half).
                image.at(x, y, c) = 0.1f * static_cast<float>(x) + 1e-3f * static_cast<float>(y) + 3.3e-7f * static_cast<float>(c) + 1e4f * static_cast<float>(c == 6);
    return image;
}

TEST_F(ExrTest, RoundTripKeepsChannelsValuesAndAttributes) {
    const Image image = render_layout_image(37, 21);
    RenderAttributes attributes;
    attributes.spp = 64;
    attributes.seconds = 1.25f;
    attributes.seed = 0xfedcba9876543210ULL;
    attributes.integrator = "normals";
    attributes.partial = true;
    write_exr(path("a.exr"), image, attributes);

    const ExrFile file = read_exr(path("a.exr"));
    EXPECT_EQ(file.image.width(), 37);
    EXPECT_EQ(file.image.height(), 21);
    EXPECT_EQ(file.image.channels(), image.channels());
    for (int y = 0; y < 21; ++y)
        for (int x = 0; x < 37; ++x)
            for (int c = 0; c < image.channel_count(); ++c) ASSERT_EQ(file.image.at(x, y, c), image.at(x, y, c));
    EXPECT_EQ(file.attributes.spp, 64);
    EXPECT_EQ(file.attributes.seconds, 1.25f);
    EXPECT_EQ(file.attributes.seed, 0xfedcba9876543210ULL);
    EXPECT_EQ(file.attributes.integrator, "normals");
    EXPECT_EQ(file.attributes.partial, true);
    EXPECT_EQ(file_count(), 1u) << "temporary file left behind";
}

TEST_F(ExrTest, RgbOnlyWithoutAttributes) {
    Image image(4, 3, RgbChannels);
    image.set_color(2, 1, Color3f(1.5f, -2.0f, 3.0f));
    write_exr(path("rgb.exr"), image);
    const ExrFile file = read_exr(path("rgb.exr"));
    EXPECT_EQ(file.image.channels(), RgbChannels);
    EXPECT_EQ(file.image.color(2, 1).matrix(), Color3f(1.5f, -2.0f, 3.0f).matrix());
    EXPECT_EQ(file.image.color(0, 0).matrix(), Color3f::Zero().matrix());
    EXPECT_FALSE(file.attributes.spp.has_value());
    EXPECT_FALSE(file.attributes.partial.has_value());
}

TEST_F(ExrTest, OverwritesExistingFile) {
    Image image(2, 2, RgbChannels);
    write_exr(path("o.exr"), image);
    image.at(1, 1, 0) = 7.0f;
    write_exr(path("o.exr"), image);
    EXPECT_EQ(read_exr(path("o.exr")).image.at(1, 1, 0), 7.0f);
    EXPECT_EQ(file_count(), 1u);
}

void expect_input_error_naming(const std::string& file, const std::string& what) {
    try {
        read_exr(file);
        FAIL() << "expected InputError for " << file;
    } catch (const InputError& e) {
        EXPECT_EQ(e.file(), file);
        EXPECT_NE(std::string(e.what()).find(what), std::string::npos) << e.what();
    }
}

TEST_F(ExrTest, MissingCorruptAndTruncatedFilesAreInputErrors) {
    expect_input_error_naming(path("missing.exr"), "no such image file");

    std::ofstream(path("garbage.exr")) << "this is not an image";
    expect_input_error_naming(path("garbage.exr"), "not a readable OpenEXR file");

    write_exr(path("full.exr"), render_layout_image(64, 64));
    const auto size = fs::file_size(path("full.exr"));
    fs::copy_file(path("full.exr"), path("truncated.exr"));
    fs::resize_file(path("truncated.exr"), size / 2);
    expect_input_error_naming(path("truncated.exr"), "not a readable OpenEXR file");
}

TEST_F(ExrTest, UnwritableDestinationLeavesNothing) {
    const std::string target = path("no_such_dir/out.exr");
    EXPECT_THROW(write_exr(target, Image(2, 2, RgbChannels)), InputError);
    EXPECT_EQ(file_count(), 0u);
    EXPECT_THROW(write_exr(path("empty.exr"), Image(0, 0, RgbChannels)), InputError);
    EXPECT_EQ(file_count(), 0u);
}

}  // namespace
}  // namespace wb
