// A 2D texture of float data (one or three channels) or of RGBA8 pixels.
#pragma once

#include "app/gl/gl.h"

namespace wb::gui {

class Texture {
public:
    Texture() = default;
    ~Texture();
    Texture(const Texture&) = delete;
    Texture& operator=(const Texture&) = delete;

    // `channels` is 1 (R32F) or 3 (RGB32F); rows from the top.
    void upload_float(int width, int height, int channels, const float* data, bool linear_filter = false);

    void bind(int unit) const;
    GLuint id() const { return id_; }
    int width() const { return width_; }
    int height() const { return height_; }
    bool empty() const { return width_ == 0; }

private:
    GLuint id_ = 0;
    int width_ = 0, height_ = 0;
};

}  // namespace wb::gui
