#include "app/views/workbench.h"

namespace wb::gui {

void Programs::create() {
    colored = std::make_unique<ShaderProgram>(std::vector<std::string>{"colored.vert.glsl"},
                                              std::vector<std::string>{"colored.frag.glsl"});
    points = std::make_unique<ShaderProgram>(std::vector<std::string>{"colormap.glsl", "points.vert.glsl"},
                                             std::vector<std::string>{"colored.frag.glsl"});
    heatmap = std::make_unique<ShaderProgram>(std::vector<std::string>{"quad.vert.glsl"},
                                              std::vector<std::string>{"colormap.glsl", "heatmap.frag.glsl"});
    image = std::make_unique<ShaderProgram>(std::vector<std::string>{"quad.vert.glsl"},
                                            std::vector<std::string>{"colormap.glsl", "image.frag.glsl"});
    glGenVertexArrays(1, &empty_vao);
}

void Programs::destroy() {
    colored.reset();
    points.reset();
    heatmap.reset();
    image.reset();
    if (empty_vao) glDeleteVertexArrays(1, &empty_vao);
    empty_vao = 0;
}

void Programs::draw_quad() const {
    glBindVertexArray(empty_vao);
    glDrawArrays(GL_TRIANGLE_STRIP, 0, 4);
    glBindVertexArray(0);
}

}  // namespace wb::gui
