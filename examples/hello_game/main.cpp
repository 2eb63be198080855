// hello_game: a game programmer's hello world for the neatfx runtime.
//
//   hello_game [EFFECT.neatfx]      (no argument: a random generic effect)
//
// Opens a window (GLFW, OpenGL 3.3 core, functions loaded by libepoxy), plays an effect through
// the C API (include/neatfx/neatfx.h) at the mouse cursor and draws it with its own tiny shader:
// particles, quad corners and trail points as round point sprites, beams as line strips.
// Keys: SPACE mutates the effect (in-game evolution), R resets it, ESC quits.
#include <epoxy/gl.h>  // before GLFW, so GLFW does not pull in another GL header
#include <GLFW/glfw3.h>

#include <neatfx/neatfx.h>

#include <cstdio>
#include <vector>

namespace {

// World units visible across the window's height (the view is a plain orthographic x-y view).
constexpr float kViewHeight = 12.0f;

// One shader for everything. Vertices are nfx_particle structs uploaded as they are: position
// (world units), colour, size (world units) and alpha. Point sprites fade to a soft disc.
const char* kVertexShader = R"(#version 330 core
layout(location = 0) in vec3 a_pos;
layout(location = 1) in vec3 a_color;
layout(location = 2) in float a_size;
layout(location = 3) in float a_alpha;
uniform vec2 u_scale;          // world units -> clip space
uniform float u_px_per_unit;   // world units -> pixels, for point sizes
out vec4 v_color;
void main() {
    gl_Position = vec4(a_pos.xy * u_scale, 0.0, 1.0);
    gl_PointSize = max(a_size * u_px_per_unit, 1.0);
    v_color = vec4(a_color, a_alpha);
})";
const char* kFragmentShader = R"(#version 330 core
in vec4 v_color;
uniform bool u_points;
out vec4 frag;
void main() {
    float disc = 1.0;
    if (u_points) { vec2 d = gl_PointCoord * 2.0 - 1.0; disc = max(0.0, 1.0 - dot(d, d)); }
    frag = vec4(v_color.rgb * v_color.a * disc, 1.0);  // additive blending: premultiplied rgb
})";

GLuint compile(GLenum kind, const char* source) {
    GLuint shader = glCreateShader(kind);
    glShaderSource(shader, 1, &source, nullptr);
    glCompileShader(shader);
    GLint ok = 0;
    glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
    if (!ok) {
        char log[1024];
        glGetShaderInfoLog(shader, sizeof log, nullptr, log);
        std::fprintf(stderr, "shader: %s\n", log);
    }
    return shader;
}

// Replaces *sys with a fresh system of `effect` at the same place (after a mutation or reset).
void restart(nfx_system** sys, const nfx_effect* effect, uint64_t seed) {
    float x = 0, y = 0, z = 0;
    if (*sys) nfx_system_get_position(*sys, &x, &y, &z);
    nfx_system_destroy(*sys);
    char err[256];
    if (nfx_system_create(effect, x, y, z, seed, sys, err, sizeof err) != NFX_OK)
        std::fprintf(stderr, "hello_game: %s\n", err);
}

}  // namespace

int main(int argc, char** argv) {
    // 1. The effect: from a file, or random. Every call reports errors as a code + message.
    char err[512];
    nfx_effect* effect = nullptr;
    nfx_result rc = argc > 1 ? nfx_effect_load_file(argv[1], &effect, err, sizeof err)
                             : nfx_effect_random(NFX_CLASS_GENERIC, 1, &effect, err, sizeof err);
    if (rc != NFX_OK) {
        std::fprintf(stderr, "hello_game: %s: %s\n", nfx_result_string(rc), err);
        return 1;
    }

    // 2. A window with an OpenGL 3.3 core context.
    if (!glfwInit()) return 1;
    glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
    glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
    glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
    glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GL_TRUE);
    GLFWwindow* window = glfwCreateWindow(1280, 720, "hello neatfx", nullptr, nullptr);
    if (!window) { glfwTerminate(); return 1; }
    glfwMakeContextCurrent(window);
    glfwSwapInterval(1);

    // 3. GL objects: one program, one vertex buffer laid out as nfx_particle.
    GLuint program = glCreateProgram();
    glAttachShader(program, compile(GL_VERTEX_SHADER, kVertexShader));
    glAttachShader(program, compile(GL_FRAGMENT_SHADER, kFragmentShader));
    glLinkProgram(program);
    GLuint vao = 0, vbo = 0;
    glGenVertexArrays(1, &vao);
    glGenBuffers(1, &vbo);
    glBindVertexArray(vao);
    glBindBuffer(GL_ARRAY_BUFFER, vbo);
    const GLsizei stride = sizeof(nfx_particle);
    glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, stride, (void*)offsetof(nfx_particle, x));
    glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, stride, (void*)offsetof(nfx_particle, r));
    glVertexAttribPointer(2, 1, GL_FLOAT, GL_FALSE, stride, (void*)offsetof(nfx_particle, size));
    glVertexAttribPointer(3, 1, GL_FLOAT, GL_FALSE, stride, (void*)offsetof(nfx_particle, alpha));
    for (GLuint i = 0; i < 4; ++i) glEnableVertexAttribArray(i);
    glEnable(GL_PROGRAM_POINT_SIZE);
    glEnable(GL_BLEND);
    glBlendFunc(GL_ONE, GL_ONE);  // additive, the paper's look

    // 4. The system. Beams aim at a target 4 units to the right of the system.
    nfx_system* sys = nullptr;
    restart(&sys, effect, 7);
    if (!sys) return 1;
    nfx_system_set_target(sys, 4.0f, 0.0f, 0.0f);

    std::vector<nfx_particle> points;  // grows to the largest frame, then never allocates
    uint64_t seed = 100;
    bool space_was_down = false;
    double last = glfwGetTime();
    while (!glfwWindowShouldClose(window)) {
        glfwPollEvents();
        if (glfwGetKey(window, GLFW_KEY_ESCAPE) == GLFW_PRESS) glfwSetWindowShouldClose(window, 1);

        // SPACE: replace the effect by a mutated child (in-game evolution), keep the old on error.
        const bool space = glfwGetKey(window, GLFW_KEY_SPACE) == GLFW_PRESS;
        nfx_effect* child = nullptr;
        if (space && !space_was_down &&
            nfx_effect_mutate(effect, seed++, 1.0f, &child, err, sizeof err) == NFX_OK) {
            nfx_effect_destroy(effect);
            effect = child;
            restart(&sys, effect, seed);
        }
        space_was_down = space;
        if (glfwGetKey(window, GLFW_KEY_R) == GLFW_PRESS) nfx_system_reset(sys, seed);

        // The mouse moves the system: window pixels -> world units (y up, origin at the centre).
        int w = 1, h = 1;
        glfwGetFramebufferSize(window, &w, &h);
        int ww = 1, wh = 1;
        glfwGetWindowSize(window, &ww, &wh);
        double mx = 0, my = 0;
        glfwGetCursorPos(window, &mx, &my);
        const float aspect = float(w) / float(h > 0 ? h : 1);
        const float wx = float(mx / ww * 2.0 - 1.0) * kViewHeight * 0.5f * aspect;
        const float wy = float(1.0 - my / wh * 2.0) * kViewHeight * 0.5f;
        nfx_system_set_position(sys, wx, wy, 0.0f, 0);  // particles already out stay behind

        // Step by the real frame time; the runtime turns it into fixed 1/60 s steps.
        const double now = glfwGetTime();
        nfx_system_step(sys, float(now - last));
        last = now;

        glViewport(0, 0, w, h);
        glClearColor(0.02f, 0.02f, 0.04f, 1.0f);
        glClear(GL_COLOR_BUFFER_BIT);
        glUseProgram(program);
        glUniform2f(glGetUniformLocation(program, "u_scale"), 2.0f / (kViewHeight * aspect),
                    2.0f / kViewHeight);
        glUniform1f(glGetUniformLocation(program, "u_px_per_unit"), float(h) / kViewHeight);

        // Read back what to draw: size query (NULL buffer), then fill, then upload.
        auto draw = [&](auto read, GLenum mode, GLsizei strip) {
            const size_t n = read(nullptr, 0);
            if (n == 0) return;
            if (points.size() < n) points.resize(n);
            const size_t got = read(points.data(), n);
            glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(got * sizeof(nfx_particle)), points.data(),
                         GL_STREAM_DRAW);
            glUniform1i(glGetUniformLocation(program, "u_points"), mode == GL_POINTS);
            if (mode == GL_POINTS) { glDrawArrays(GL_POINTS, 0, GLsizei(got)); return; }
            for (GLsizei first = 0; first + strip <= GLsizei(got); first += strip)
                glDrawArrays(mode, first, strip);  // one strip per beam / loop per quad
        };
        const int segments = 32;  // beam curve resolution
        switch (nfx_system_class(sys)) {
            case NFX_CLASS_BEAM:
                draw([&](nfx_particle* b, size_t c) { return nfx_system_read_beam_points(sys, segments, b, c); },
                     GL_LINE_STRIP, segments + 1);
                break;
            case NFX_CLASS_PLANE:
                draw([&](nfx_particle* b, size_t c) { return nfx_system_read_plane_corners(sys, b, c); },
                     GL_LINE_LOOP, 4);
                break;
            case NFX_CLASS_TRAIL:
                draw([&](nfx_particle* b, size_t c) { return nfx_system_read_trail_points(sys, b, c); },
                     GL_POINTS, 1);
                [[fallthrough]];
            default:
                draw([&](nfx_particle* b, size_t c) { return nfx_system_read_particles(sys, b, c); },
                     GL_POINTS, 1);
        }
        glfwSwapBuffers(window);
    }

    // 5. Clean up: handles are freed explicitly; nothing global to shut down.
    nfx_system_destroy(sys);
    nfx_effect_destroy(effect);
    glfwDestroyWindow(window);
    glfwTerminate();
    return 0;
}
