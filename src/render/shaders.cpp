#include "render/shaders.h"

#include <utility>
#include <vector>

#include <epoxy/gl.h>

namespace neatfx::render {

const char* const kBillboardVertexShader = R"glsl(
#version 330 core
layout(location = 0) in vec2 a_corner;
layout(location = 1) in vec3 i_pos;
layout(location = 2) in vec4 i_colour;
layout(location = 3) in float i_size;
uniform mat4 u_view;
uniform mat4 u_proj;
uniform vec3 u_origin;
out vec3 v_uvq;
out vec4 v_colour;
void main() {
    // The camera's right and up axes are the first two rows of the view matrix's rotation.
    vec3 right = vec3(u_view[0][0], u_view[1][0], u_view[2][0]);
    vec3 up = vec3(u_view[0][1], u_view[1][1], u_view[2][1]);
    vec3 world = u_origin + i_pos + (right * a_corner.x + up * a_corner.y) * i_size;
    gl_Position = u_proj * u_view * vec4(world, 1.0);
    v_uvq = vec3(a_corner + 0.5, 1.0);
    v_colour = i_colour;
}
)glsl";

const char* const kMeshVertexShader = R"glsl(
#version 330 core
layout(location = 0) in vec3 a_pos;
layout(location = 1) in vec4 a_colour;
layout(location = 2) in vec2 a_uv;
layout(location = 3) in float a_q;
uniform mat4 u_view;
uniform mat4 u_proj;
out vec3 v_uvq;
out vec4 v_colour;
void main() {
    gl_Position = u_proj * u_view * vec4(a_pos, 1.0);
    v_uvq = vec3(a_uv * a_q, a_q);
    v_colour = a_colour * a_q;
}
)glsl";

const char* const kParticleFragmentShader = R"glsl(
#version 330 core
in vec3 v_uvq;     // (u, v) * q and q: projective interpolation (q is 1 but on plane quads)
in vec4 v_colour;  // colour * q
uniform sampler2D u_texture;
uniform bool u_textured;
uniform float u_intensity;
out vec4 o_colour;
void main() {
    vec2 uv = v_uvq.xy / v_uvq.z;
    vec4 colour = v_colour / v_uvq.z;
    vec4 t = u_textured ? texture(u_texture, uv) : vec4(1.0);  // premultiplied
    float a = colour.a * u_intensity;
    o_colour = vec4(t.rgb * colour.rgb * a, t.a * min(a, 1.0));
}
)glsl";

const char* const kToneMapVertexShader = R"glsl(
#version 330 core
out vec2 v_uv;
void main() {
    vec2 p = vec2(float((gl_VertexID << 1) & 2), float(gl_VertexID & 2));  // 0,0  2,0  0,2
    v_uv = p;
    gl_Position = vec4(p * 2.0 - 1.0, 0.0, 1.0);
}
)glsl";

const char* const kToneMapFragmentShader = R"glsl(
#version 330 core
in vec2 v_uv;
uniform sampler2D u_hdr;
uniform float u_knee;
out vec4 o_colour;
void main() {
    vec4 c = texture(u_hdr, v_uv);
    float m = max(c.r, max(c.g, c.b));
    float t = m <= u_knee ? m : u_knee + (1.0 - u_knee) * (1.0 - exp(-(m - u_knee) / (1.0 - u_knee)));
    vec3 rgb = m > 0.0 ? c.rgb * (t / m) : vec3(0.0);
    o_colour = vec4(rgb, min(c.a, 1.0));  // rgb <= t <= min(m, 1) <= min(alpha, 1): premultiplied
}
)glsl";

namespace {

unsigned compile(GLenum type, const char* source, std::string* error) {
    const GLuint shader = glCreateShader(type);
    glShaderSource(shader, 1, &source, nullptr);
    glCompileShader(shader);
    GLint ok = 0;
    glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
    if (!ok) {
        GLint length = 0;
        glGetShaderiv(shader, GL_INFO_LOG_LENGTH, &length);
        std::vector<char> log(size_t(length > 0 ? length : 1), '\0');
        glGetShaderInfoLog(shader, GLsizei(log.size()), nullptr, log.data());
        if (error != nullptr) {
            *error = std::string(type == GL_VERTEX_SHADER ? "vertex" : "fragment") +
                     " shader: " + log.data();
        }
        glDeleteShader(shader);
        return 0;
    }
    return shader;
}

}  // namespace

ShaderProgram::ShaderProgram(ShaderProgram&& other) noexcept
    : id_(std::exchange(other.id_, 0u)) {}

ShaderProgram& ShaderProgram::operator=(ShaderProgram&& other) noexcept {
    if (this != &other) {
        if (id_ != 0) glDeleteProgram(id_);
        id_ = std::exchange(other.id_, 0u);
    }
    return *this;
}

ShaderProgram::~ShaderProgram() {
    if (id_ != 0) glDeleteProgram(id_);
}

ShaderProgram ShaderProgram::build(const char* vertex, const char* fragment, std::string* error) {
    ShaderProgram p;
    const unsigned vs = compile(GL_VERTEX_SHADER, vertex, error);
    if (vs == 0) return p;
    const unsigned fs = compile(GL_FRAGMENT_SHADER, fragment, error);
    if (fs == 0) {
        glDeleteShader(vs);
        return p;
    }
    const GLuint program = glCreateProgram();
    glAttachShader(program, vs);
    glAttachShader(program, fs);
    glLinkProgram(program);
    glDeleteShader(vs);
    glDeleteShader(fs);
    GLint ok = 0;
    glGetProgramiv(program, GL_LINK_STATUS, &ok);
    if (!ok) {
        char log[2048] = {};
        glGetProgramInfoLog(program, sizeof log, nullptr, log);
        if (error != nullptr) *error = std::string("shader link: ") + log;
        glDeleteProgram(program);
        return p;
    }
    p.id_ = program;
    return p;
}

int ShaderProgram::uniform(const char* name) const {
    return id_ != 0 ? glGetUniformLocation(id_, name) : -1;
}

}  // namespace neatfx::render
