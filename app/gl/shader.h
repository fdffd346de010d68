// A linked GLSL program built from embedded shader files.
#pragma once

#include "app/gl/gl.h"

#include <Eigen/Core>

#include <string>
#include <vector>

namespace wb::gui {

class ShaderProgram {
public:
    // Each stage is a list of embedded file names concatenated in order (so a
    // fragment shader can be preceded by colormap.glsl). Compile and link
    // errors throw std::runtime_error naming the file and its line.
    ShaderProgram(const std::vector<std::string>& vertex_files, const std::vector<std::string>& fragment_files);
    ~ShaderProgram();
    ShaderProgram(const ShaderProgram&) = delete;
    ShaderProgram& operator=(const ShaderProgram&) = delete;

    void use() const { glUseProgram(program_); }
    GLint uniform(const char* name) const { return glGetUniformLocation(program_, name); }

    void set(const char* name, int v) const { glUniform1i(uniform(name), v); }
    void set(const char* name, float v) const { glUniform1f(uniform(name), v); }
    void set(const char* name, const Eigen::Vector2f& v) const { glUniform2f(uniform(name), v.x(), v.y()); }
    void set(const char* name, const Eigen::Vector3f& v) const { glUniform3f(uniform(name), v.x(), v.y(), v.z()); }
    void set(const char* name, const Eigen::Vector4f& v) const { glUniform4f(uniform(name), v.x(), v.y(), v.z(), v.w()); }
    void set(const char* name, const Eigen::Matrix4f& m) const { glUniformMatrix4fv(uniform(name), 1, GL_FALSE, m.data()); }

private:
    GLuint program_ = 0;
};

// Compiles one stage; exposed for the shader tests. `files` as above.
GLuint compile_shader_stage(GLenum stage, const std::vector<std::string>& files);

// Rewrites Mesa/NVIDIA style "0:12(5): error" locations in a GLSL info log as
// "file.glsl:12:5: error", using the #line source numbers we insert per file.
std::string annotate_shader_log(const std::string& log, const std::vector<std::string>& files);

}  // namespace wb::gui
