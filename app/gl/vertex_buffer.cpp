#include "app/gl/vertex_buffer.h"

#include <algorithm>
#include <cstdint>

namespace wb::gui {

VertexBuffer::~VertexBuffer() {
    if (vbo_) glDeleteBuffers(1, &vbo_);
    if (vao_) glDeleteVertexArrays(1, &vao_);
}

void VertexBuffer::upload(const std::vector<float>& data, std::initializer_list<int> components) {
    if (!vao_) {
        glGenVertexArrays(1, &vao_);
        glGenBuffers(1, &vbo_);
    }
    int stride = 0;
    for (int c : components) stride += c;
    glBindVertexArray(vao_);
    glBindBuffer(GL_ARRAY_BUFFER, vbo_);
    glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(data.size() * sizeof(float)), data.data(), GL_STATIC_DRAW);
    GLuint index = 0;
    std::uintptr_t offset = 0;
    for (int c : components) {
        glEnableVertexAttribArray(index);
        glVertexAttribPointer(index, c, GL_FLOAT, GL_FALSE, stride * static_cast<GLsizei>(sizeof(float)),
                              reinterpret_cast<const void*>(offset));
        offset += static_cast<std::uintptr_t>(c) * sizeof(float);
        ++index;
    }
    glBindVertexArray(0);
    count_ = stride ? static_cast<GLsizei>(data.size() / static_cast<std::size_t>(stride)) : 0;
}

void VertexBuffer::draw(GLenum mode, GLsizei first, GLsizei count) const {
    count = std::min(count, count_ - first);
    if (count <= 0) return;
    glBindVertexArray(vao_);
    glDrawArrays(mode, first, count);
    glBindVertexArray(0);
}

}  // namespace wb::gui
