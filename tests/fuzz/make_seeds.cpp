// Writes the small generated seed inputs of scripts/fuzz into a directory
// per target: OpenEXR files in every compression the reader supports
// (scan lines and tiles, with and without the render attributes and
// variance channels), and tiny OBJ meshes. The scene seeds are the shipped
// scenes themselves (scripts/fuzz copies them).
//
// Usage: make_seeds OUTPUT_DIR   (writes OUTPUT_DIR/exr/*, OUTPUT_DIR/obj/*)
#include <OpenEXR/ImfChannelList.h>
#include <OpenEXR/ImfFrameBuffer.h>
#include <OpenEXR/ImfHeader.h>
#include <OpenEXR/ImfIntAttribute.h>
#include <OpenEXR/ImfOutputFile.h>
#include <OpenEXR/ImfStringAttribute.h>
#include <OpenEXR/ImfTiledOutputFile.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

namespace {

struct ExrSeed {
    std::string name;
    int width, height;
    std::vector<std::string> channels;
    Imf::Compression compression;
    bool tiled = false;
    bool attributes = false;
};

void write_exr_seed(const std::filesystem::path& dir, const ExrSeed& seed) {
    Imf::Header header(seed.width, seed.height);
    header.compression() = seed.compression;
    if (seed.attributes) {
        header.insert("spp", Imf::IntAttribute(4));
        header.insert("seed", Imf::StringAttribute("7"));
        header.insert("integrator", Imf::StringAttribute("normals"));
        header.insert("partial", Imf::IntAttribute(1));
    }
    const size_t stride = seed.channels.size();
    std::vector<float> pixels(stride * seed.width * seed.height);
    for (size_t i = 0; i < pixels.size(); ++i) pixels[i] = 0.125f * static_cast<float>(i % 17);
    Imf::FrameBuffer frame;
    for (size_t c = 0; c < stride; ++c) {
        header.channels().insert(seed.channels[c], Imf::Channel(Imf::FLOAT));
        frame.insert(seed.channels[c], Imf::Slice(Imf::FLOAT, reinterpret_cast<char*>(pixels.data() + c),
                                                  sizeof(float) * stride, sizeof(float) * stride * seed.width));
    }
    const std::string path = (dir / (seed.name + ".exr")).string();
    if (seed.tiled) {
        header.setTileDescription(Imf::TileDescription(2, 2));
        Imf::TiledOutputFile file(path.c_str(), header);
        file.setFrameBuffer(frame);
        file.writeTiles(0, file.numXTiles() - 1, 0, file.numYTiles() - 1);
    } else {
        Imf::OutputFile file(path.c_str(), header);
        file.setFrameBuffer(frame);
        file.writePixels(seed.height);
    }
}

void write_text(const std::filesystem::path& path, const std::string& text) { std::ofstream(path) << text; }

}  // namespace

int main(int argc, char** argv) {
    if (argc != 2) return 2;
    const std::filesystem::path out = argv[1];
    std::filesystem::create_directories(out / "exr");
    std::filesystem::create_directories(out / "obj");

    const std::vector<std::string> rgb{"R", "G", "B"};
    const std::vector<std::string> render{"R", "G", "B", "variance.R", "variance.G", "variance.B", "n_eff"};
    const std::vector<std::pair<std::string, Imf::Compression>> compressions{
        {"none", Imf::NO_COMPRESSION}, {"rle", Imf::RLE_COMPRESSION},     {"zips", Imf::ZIPS_COMPRESSION},
        {"zip", Imf::ZIP_COMPRESSION}, {"piz", Imf::PIZ_COMPRESSION},     {"pxr24", Imf::PXR24_COMPRESSION},
        {"b44", Imf::B44_COMPRESSION}, {"dwaa", Imf::DWAA_COMPRESSION}};
    for (const auto& [name, compression] : compressions)
        write_exr_seed(out / "exr", {"rgb_" + name, 3, 2, rgb, compression});
    write_exr_seed(out / "exr", {"render_zip", 4, 3, render, Imf::ZIP_COMPRESSION, false, true});
    write_exr_seed(out / "exr", {"tiled", 5, 3, rgb, Imf::ZIP_COMPRESSION, true});
    write_exr_seed(out / "exr", {"one_pixel", 1, 1, {"Y"}, Imf::NO_COMPRESSION});

    write_text(out / "obj" / "triangle.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
    write_text(out / "obj" / "quad_full.obj",
               "v -1 -1 0\nv 1 -1 0\nv 1 1 0\nv -1 1 0\nvt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\nvn 0 0 1\n"
               "f 1/1/1 2/2/1 3/3/1 4/4/1\n");
    write_text(out / "obj" / "negative_indices.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nvn 0 0 1\nf -3//-1 -2//-1 -1//-1\n");
    write_text(out / "obj" / "groups.obj",
               "o a\nv 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\ng b\ns 1\nf 1 2 3\nf 1 3 4\nf 2 4 3 1\n");
    return 0;
}
