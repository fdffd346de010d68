#include "app/gl/shader.h"

#include "app/gl/embedded_shaders.h"

#include <fmt/format.h>

#include <regex>
#include <stdexcept>

namespace wb::gui {

std::string_view embedded_shader(std::string_view name) {
    for (std::size_t i = 0; i < embedded_shader_count; ++i)
        if (name == embedded_shaders[i].name) return embedded_shaders[i].source;
    throw std::runtime_error(fmt::format("no embedded shader named '{}' (is it in shaders/?)", name));
}

std::string annotate_shader_log(const std::string& log, const std::vector<std::string>& files) {
    // Mesa: "0:12(5): error: ..."; NVIDIA: "0(12) : error ...".
    static const std::regex location(R"(^(\d+)(?::(\d+)\((\d+)\)|\((\d+)\)))");
    std::string out;
    std::size_t start = 0;
    while (start < log.size()) {
        std::size_t end = log.find('\n', start);
        if (end == std::string::npos) end = log.size();
        const std::string line = log.substr(start, end - start);
        std::smatch m;
        if (std::regex_search(line, m, location)) {
            const std::size_t index = std::stoul(m[1]);
            const std::string file = index < files.size() ? files[index] : fmt::format("<source {}>", index);
            const std::string where = m[2].matched ? fmt::format("{}:{}:{}", file, m[2].str(), m[3].str())
                                                   : fmt::format("{}:{}", file, m[4].str());
            out += where + line.substr(m[0].length()) + "\n";
        } else if (!line.empty()) {
            out += line + "\n";
        }
        start = end + 1;
    }
    return out;
}

GLuint compile_shader_stage(GLenum stage, const std::vector<std::string>& files) {
    // Each file gets its own source-string number via #line so that errors
    // point at the file and line the author wrote.
    std::vector<std::string> chunks{"#version 330 core\n"};
    for (std::size_t i = 0; i < files.size(); ++i)
        chunks.push_back(fmt::format("#line 1 {}\n{}\n", i, embedded_shader(files[i])));
    std::vector<const char*> pointers;
    for (const auto& c : chunks) pointers.push_back(c.c_str());

    const GLuint shader = glCreateShader(stage);
    glShaderSource(shader, static_cast<GLsizei>(pointers.size()), pointers.data(), nullptr);
    glCompileShader(shader);
    GLint ok = 0;
    glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
    if (!ok) {
        GLint length = 0;
        glGetShaderiv(shader, GL_INFO_LOG_LENGTH, &length);
        std::string log(static_cast<std::size_t>(std::max(length, 1)), '\0');
        glGetShaderInfoLog(shader, length, nullptr, log.data());
        glDeleteShader(shader);
        throw std::runtime_error("GLSL compile error:\n" + annotate_shader_log(log.c_str(), files));
    }
    return shader;
}

static std::string join(const std::vector<std::string>& names) {
    std::string s;
    for (const auto& n : names) s += (s.empty() ? "" : "+") + n;
    return s;
}

ShaderProgram::ShaderProgram(const std::vector<std::string>& vertex_files,
                             const std::vector<std::string>& fragment_files) {
    const GLuint vs = compile_shader_stage(GL_VERTEX_SHADER, vertex_files);
    GLuint fs = 0;
    try {
        fs = compile_shader_stage(GL_FRAGMENT_SHADER, fragment_files);
    } catch (...) {
        glDeleteShader(vs);
        throw;
    }
    program_ = glCreateProgram();
    glAttachShader(program_, vs);
    glAttachShader(program_, fs);
    glLinkProgram(program_);
    glDeleteShader(vs);
    glDeleteShader(fs);
    GLint ok = 0;
    glGetProgramiv(program_, GL_LINK_STATUS, &ok);
    if (!ok) {
        char log[4096] = {};
        glGetProgramInfoLog(program_, sizeof(log), nullptr, log);
        glDeleteProgram(program_);
        throw std::runtime_error(fmt::format("GLSL link error ({} | {}):\n{}", join(vertex_files),
                                             join(fragment_files), log));
    }
}

ShaderProgram::~ShaderProgram() {
    if (program_) glDeleteProgram(program_);
}

}  // namespace wb::gui
