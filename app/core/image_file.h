// Loading the images the compare view shows: OpenEXR through the renderer's
// reader (every channel, so that variance reaches the z-test), PNG and other
// 8-bit sRGB files decoded by stb_image and linearised.
#pragma once

#include "renderer/image/image.h"

#include <string>

namespace wb::gui {

// Throws wb::InputError when the file cannot be read or is not an image.
Image load_image_file(const std::string& path);

}  // namespace wb::gui
