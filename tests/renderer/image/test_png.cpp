#include "renderer/image/png.h"

#include "renderer/core/log.h"

// The test binary does not get stb's include directory; the library links libstb.
#include <stb/stb_image.h>

#include <gtest/gtest.h>

#include <filesystem>

namespace wb {
namespace {

TEST(Png, SrgbTransferFunction) {
    EXPECT_EQ(to_srgb8(0.0f), 0);
    EXPECT_EQ(to_srgb8(-1.0f), 0);
    EXPECT_EQ(to_srgb8(std::nanf("")), 0);
    EXPECT_EQ(to_srgb8(1.0f), 255);
    EXPECT_EQ(to_srgb8(50.0f), 255);
    // Linear segment: 0.002 * 12.92 * 255 = 6.59.
    EXPECT_EQ(to_srgb8(0.002f), 7);
    // Mid grey 0.18 encodes to 0.4614 (118 of 255); 0.5 to 0.7354 (188).
    EXPECT_EQ(to_srgb8(0.18f), 118);
    EXPECT_EQ(to_srgb8(0.5f), 188);
}

TEST(Png, WritesRgbPreviewReadableByDecoder) {
    const auto path = (std::filesystem::temp_directory_path() / fmt::format("wb_png_{}.png", ::getpid())).string();
    Image image(5, 4, {"R", "G", "B", "variance.R"});
    image.set_color(0, 0, Color3f(1.0f, 0.0f, 0.5f));
    image.set_color(4, 3, Color3f(0.18f, 2.0f, -1.0f));
    write_png(path, image);
    int w = 0, h = 0, n = 0;
    unsigned char* pixels = stbi_load(path.c_str(), &w, &h, &n, 3);
    ASSERT_NE(pixels, nullptr);
    EXPECT_EQ(w, 5);
    EXPECT_EQ(h, 4);
    EXPECT_EQ(pixels[0], 255);
    EXPECT_EQ(pixels[1], 0);
    EXPECT_EQ(pixels[2], 188);
    const unsigned char* last = pixels + (3 * 5 + 4) * 3;
    EXPECT_EQ(last[0], 118);
    EXPECT_EQ(last[1], 255);
    EXPECT_EQ(last[2], 0);
    stbi_image_free(pixels);
    std::filesystem::remove(path);
}

TEST(Png, RequiresRgbChannels) {
    EXPECT_THROW(write_png("/tmp/never_written.png", Image(2, 2, {"Y"})), InputError);
    EXPECT_FALSE(std::filesystem::exists("/tmp/never_written.png"));
}

}  // namespace
}  // namespace wb
