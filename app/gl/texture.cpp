#include "app/gl/texture.h"

#include <stdexcept>

namespace wb::gui {

Texture::~Texture() {
    if (id_) glDeleteTextures(1, &id_);
}

void Texture::upload_float(int width, int height, int channels, const float* data, bool linear_filter) {
    if (channels != 1 && channels != 3) throw std::invalid_argument("Texture: 1 or 3 channels");
    if (!id_) glGenTextures(1, &id_);
    width_ = width;
    height_ = height;
    glBindTexture(GL_TEXTURE_2D, id_);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    const GLint internal = channels == 1 ? GL_R32F : GL_RGB32F;
    const GLenum format = channels == 1 ? GL_RED : GL_RGB;
    glTexImage2D(GL_TEXTURE_2D, 0, internal, width, height, 0, format, GL_FLOAT, data);
    const GLint filter = linear_filter ? GL_LINEAR : GL_NEAREST;
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, filter);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, filter);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
}

void Texture::bind(int unit) const {
    glActiveTexture(GL_TEXTURE0 + unit);
    glBindTexture(GL_TEXTURE_2D, id_);
}

}  // namespace wb::gui
