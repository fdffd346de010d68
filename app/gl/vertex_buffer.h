// One VAO + VBO of interleaved float attributes (position, colour, ...).
// Uploading a million points is one glBufferData; drawing is one call.
#pragma once

#include "app/gl/gl.h"

#include <initializer_list>
#include <vector>

namespace wb::gui {

class VertexBuffer {
public:
    VertexBuffer() = default;
    ~VertexBuffer();
    VertexBuffer(const VertexBuffer&) = delete;
    VertexBuffer& operator=(const VertexBuffer&) = delete;

    // `components` lists the float count of attribute 0, 1, ...; `data`
    // holds whole vertices back to back.
    void upload(const std::vector<float>& data, std::initializer_list<int> components);
    void draw(GLenum mode) const { draw(mode, 0, count_); }
    // Vertices [first, first + count) only.
    void draw(GLenum mode, GLsizei first, GLsizei count) const;
    GLsizei vertex_count() const { return count_; }

private:
    GLuint vao_ = 0, vbo_ = 0;
    GLsizei count_ = 0;
};

}  // namespace wb::gui
