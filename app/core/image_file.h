// Loading the images the compare view shows: OpenEXR through the renderer's
// reader, PNG (8-bit sRGB, decoded by stb_image and linearised).
#pragma once

#include <string>
#include <vector>

namespace wb::gui {

struct LinearImage {
    std::string path;
    int width = 0, height = 0;
    std::vector<float> rgb;  // linear, rows from the top
};

// Throws wb::InputError when the file cannot be read or has no RGB channels.
LinearImage load_linear_image(const std::string& path);

}  // namespace wb::gui
