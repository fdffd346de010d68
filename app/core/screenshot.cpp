#include "app/core/screenshot.h"

#include "app/gl/gl.h"

#include <stb_image_write.h>

#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <vector>

namespace wb::gui {

namespace fs = std::filesystem;

static void rename_into_place(const fs::path& temp, const fs::path& path) {
    std::error_code ec;
    fs::rename(temp, path, ec);
    if (ec) {
        fs::remove(temp, ec);
        throw std::runtime_error("cannot write " + path.string());
    }
}

void write_back_buffer_png(const std::string& path, int width, int height) {
    std::vector<unsigned char> pixels(static_cast<std::size_t>(width) * height * 4);
    glBindFramebuffer(GL_READ_FRAMEBUFFER, 0);
    glReadBuffer(GL_BACK);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE, pixels.data());
    // GL rows start at the bottom; PNG rows at the top. Drop alpha (opaque).
    std::vector<unsigned char> rgb(static_cast<std::size_t>(width) * height * 3);
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x)
            for (int c = 0; c < 3; ++c)
                rgb[(static_cast<std::size_t>(y) * width + x) * 3 + c] =
                    pixels[(static_cast<std::size_t>(height - 1 - y) * width + x) * 4 + c];
    const fs::path temp = path + ".tmp.png";
    if (!stbi_write_png(temp.c_str(), width, height, 3, rgb.data(), width * 3))
        throw std::runtime_error("cannot write " + temp.string());
    rename_into_place(temp, path);
}

Regions& Regions::instance() {
    static Regions regions;
    return regions;
}

void Regions::add(const std::string& name, float x, float y, float width, float height) {
    regions_[name] = {{"x", x}, {"y", y}, {"width", width}, {"height", height}};
}

void Regions::write(const std::string& path) const {
    const fs::path temp = path + ".tmp";
    {
        std::ofstream out(temp);
        if (!out) throw std::runtime_error("cannot write " + temp.string());
        out << regions_.dump(2) << "\n";
    }
    rename_into_place(temp, path);
}

}  // namespace wb::gui
