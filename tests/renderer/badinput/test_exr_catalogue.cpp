// Bad-input catalogue for images: missing, corrupt, truncated, empty or
// absurdly large OpenEXR files are each an InputError naming the file, and
// writing an empty image or into an unwritable place leaves nothing behind.
#include "renderer/image/exr.h"
#include "tests/renderer/scene/scene_test_util.h"

#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace wb {
namespace {

namespace fs = std::filesystem;

std::string read_bytes(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

void write_bytes(const std::string& path, const std::string& bytes) {
    std::ofstream(path, std::ios::binary) << bytes;
}

// A valid 8 x 4 RGB render, as bytes.
std::string small_exr() {
    Image image(8, 4, RgbChannels);
    for (int y = 0; y < 4; ++y)
        for (int x = 0; x < 8; ++x) image.set_color(x, y, Color3f(float(x), float(y), 0.5f));
    const std::string path = test::temp_dir() / "small.exr";
    write_exr(path, image);
    return read_bytes(path);
}

// The bytes with the data window's maximum corner replaced (the window is a
// box2i attribute: four int32 after "dataWindow\0box2i\0" and its size).
std::string with_data_window_max(std::string bytes, int32_t max_x, int32_t max_y) {
    const std::string key("dataWindow\0box2i\0", 17);
    const size_t at = bytes.find(key);
    if (at == std::string::npos) throw std::logic_error("no dataWindow attribute");
    const size_t value = at + key.size() + 4;
    std::memcpy(&bytes[value + 8], &max_x, 4);
    std::memcpy(&bytes[value + 12], &max_y, 4);
    return bytes;
}

// The bytes with one attribute `name\0 type\0 int32 size, value` inserted
// first in the header (right after the 8-byte signature).
std::string with_attribute_first(std::string bytes, const std::string& name, const std::string& type, int32_t size,
                                 const std::string& value) {
    std::string attribute = name + '\0' + type + '\0' + std::string(4, '\0') + value;
    std::memcpy(&attribute[name.size() + type.size() + 2], &size, 4);
    return bytes.insert(8, attribute);
}

std::string int32_bytes(int32_t value) { return {reinterpret_cast<const char*>(&value), 4}; }

std::string case_file(const std::string& name, const std::string& bytes) {
    const std::string path = test::temp_dir() / name;
    write_bytes(path, bytes);
    return path;
}

void expect_read_error(const std::string& path, const std::string& message) {
    test::expect_input_error([&] { read_exr(path); }, message);
    try {
        read_exr(path);
    } catch (const InputError& e) {
        EXPECT_EQ(e.file(), path);
    }
}

TEST(ExrCatalogue, MissingFile) { expect_read_error((test::temp_dir() / "missing.exr").string(), "no such image file"); }

TEST(ExrCatalogue, DirectoryInsteadOfFile) { expect_read_error(test::temp_dir().string(), "no such image file"); }

TEST(ExrCatalogue, EmptyFile) { expect_read_error(case_file("empty.exr", ""), "shorter than its 8-byte signature"); }

TEST(ExrCatalogue, NotAnExrFile) {
    expect_read_error(case_file("text.exr", "this is a PNG, honestly\n"), "not a readable OpenEXR file");
}

TEST(ExrCatalogue, CorruptPixels) {
    std::string bytes = small_exr();
    // Scramble the compressed pixel data at the end, keeping the header.
    for (size_t i = bytes.size() - 40; i < bytes.size(); ++i) bytes[i] = static_cast<char>(0xA5 ^ i);
    expect_read_error(case_file("corrupt.exr", bytes), "not a readable OpenEXR file");
}

TEST(ExrCatalogue, TruncatedFile) {
    const std::string bytes = small_exr();
    expect_read_error(case_file("truncated.exr", bytes.substr(0, bytes.size() / 2)), "");
    expect_read_error(case_file("header_only.exr", bytes.substr(0, 40)), "truncated or corrupt");
}

TEST(ExrCatalogue, HugeDataWindowIsRejectedBeforeAllocating) {
    expect_read_error(case_file("huge.exr", with_data_window_max(small_exr(), 99999, 99999)), "100000 x 100000 pixels");
}

TEST(ExrCatalogue, EmptyDataWindow) {
    // max < min: a 0 x 0 image.
    expect_read_error(case_file("zero.exr", with_data_window_max(small_exr(), -1, -1)), "0 x 0 pixels");
}

// Found by fuzz_exr: OpenEXR allocates one tile's buffers from the tile
// description alone (402 MB for a 4 KB file).
TEST(ExrCatalogue, HugeTilesAreRejectedBeforeAllocating) {
    const std::string tiles = int32_bytes(1 << 16) + int32_bytes(1 << 16) + std::string(1, '\0');
    expect_read_error(case_file("tiles.exr", with_attribute_first(small_exr(), "tiles", "tiledesc", 9, tiles)),
                      "tiles of 65536 x 65536 pixels");
}

// Found by fuzz_exr: OpenEXR reads a channel list up to its terminator,
// whatever size it declares, so a wrong size made the pre-scan lose its
// place and miss a 20 MB string attribute behind it.
TEST(ExrCatalogue, AttributeSizeThatDoesNotHoldItsValue) {
    std::string bytes = small_exr();
    const size_t at = bytes.find(std::string("channels\0chlist\0", 16));
    ASSERT_NE(at, std::string::npos);
    const int32_t wrong = 18;
    std::memcpy(&bytes[at + 16], &wrong, 4);
    expect_read_error(case_file("chlist.exr", bytes), "'channels' of type chlist declares 18 bytes");
    expect_read_error(case_file("int.exr", with_attribute_first(small_exr(), "spp", "int", 3, "abc")),
                      "'spp' of type int declares 3 bytes");
}

// Found by fuzz_exr: OpenEXR 3.1 reads names of up to 255 characters even
// without the long-names flag; the pre-scan stopped at 31 and lost its place.
TEST(ExrCatalogue, LongAttributeNameWithAHugeSize) {
    const std::string name(40, 'n');
    expect_read_error(case_file("long_name.exr", with_attribute_first(small_exr(), name, "opaque", 1 << 30, "")),
                      "declares 1073741824 bytes where");
}

TEST(ExrCatalogue, WritingAnEmptyImageWritesNothing) {
    const fs::path path = test::temp_dir() / "empty_out.exr";
    test::expect_input_error([&] { write_exr(path.string(), Image(0, 0, RgbChannels)); }, "empty image");
    EXPECT_FALSE(fs::exists(path));
}

TEST(ExrCatalogue, WritingWhereADirectoryIsExpectedLeavesNothing) {
    const std::string file = case_file("a_file", "x");
    test::expect_input_error([&] { write_exr(file + "/out.exr", Image(2, 2, RgbChannels)); }, "cannot create");
    EXPECT_EQ(read_bytes(file), "x");
}

TEST(ExrCatalogue, ReadingFromMemoryMatchesTheFile) {
    const std::string bytes = small_exr();
    const ExrFile from_memory = read_exr_from_memory(bytes.data(), bytes.size(), "small.exr");
    ASSERT_EQ(from_memory.image.width(), 8);
    EXPECT_TRUE((from_memory.image.color(7, 3) == Color3f(7, 3, 0.5f)).all());
}

}  // namespace
}  // namespace wb
