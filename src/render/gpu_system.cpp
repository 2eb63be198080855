// The GPU simulation (render/gpu_system.h): buffers and passes as shader::glsl lays them out.
#include "render/gpu_system.h"

#include <epoxy/gl.h>

#include <numeric>
#include <utility>

#include "shader/generate.h"

namespace neatfx::render {

unsigned compile_compute_program(const std::string& source, std::string* error) {
    const GLuint sh = glCreateShader(GL_COMPUTE_SHADER);
    const char* text = source.c_str();
    glShaderSource(sh, 1, &text, nullptr);
    glCompileShader(sh);
    GLint ok = 0;
    char log[4096] = {};
    glGetShaderiv(sh, GL_COMPILE_STATUS, &ok);
    if (!ok) {
        glGetShaderInfoLog(sh, sizeof log, nullptr, log);
        glDeleteShader(sh);
        *error = std::string("the generated compute shader does not compile: ") + log;
        return 0;
    }
    const GLuint p = glCreateProgram();
    glAttachShader(p, sh);
    glLinkProgram(p);
    glDeleteShader(sh);
    glGetProgramiv(p, GL_LINK_STATUS, &ok);
    if (!ok) {
        glGetProgramInfoLog(p, sizeof log, nullptr, log);
        glDeleteProgram(p);
        *error = std::string("the generated compute shader does not link: ") + log;
        return 0;
    }
    return p;
}

std::optional<GpuSystem> GpuSystem::create(const fx::CheckedEffect& effect, uint32_t seed, std::string* error) {
    std::string why;
    if (epoxy_gl_version() < 43) {
        why = "the GPU path needs OpenGL 4.3 compute shaders";
    } else if (why = shader::unsupported(effect, shader::Backend::Glsl); why.empty()) {
        GpuSystem g;
        g.effect_ = effect;
        g.capacity_ = effect->settings.max_particles;
        g.program_ = compile_compute_program(shader::generate(effect, shader::Backend::Glsl, seed), &why);
        if (g.program_ != 0) {
            std::vector<float> records(size_t(g.capacity_) * shader::glsl::kRecordFloats, 0.0f);  // all dead
            std::vector<uint32_t> free(size_t(g.capacity_) + 1);
            free[0] = g.capacity_;
            std::iota(free.begin() + 1, free.end(), 0u);
            GLuint b[2];
            glGenBuffers(2, b);
            g.particles_ = b[0];
            g.free_ = b[1];
            glBindBuffer(GL_SHADER_STORAGE_BUFFER, g.particles_);
            glBufferData(GL_SHADER_STORAGE_BUFFER, GLsizeiptr(records.size() * sizeof(float)), records.data(), GL_DYNAMIC_COPY);
            glBindBuffer(GL_SHADER_STORAGE_BUFFER, g.free_);
            glBufferData(GL_SHADER_STORAGE_BUFFER, GLsizeiptr(free.size() * sizeof(uint32_t)), free.data(), GL_DYNAMIC_COPY);
            glBindBuffer(GL_SHADER_STORAGE_BUFFER, 0);
            if (const GLenum e = glGetError(); e == GL_NO_ERROR) return std::optional<GpuSystem>(std::move(g));
            why = "OpenGL error " + std::to_string(glGetError()) + " while allocating the particle buffers";
        }
    }
    if (error != nullptr) *error = why;
    return std::nullopt;
}

GpuSystem::GpuSystem(GpuSystem&& o) noexcept
    : effect_(o.effect_), emission_(o.emission_), program_(std::exchange(o.program_, 0)),
      particles_(std::exchange(o.particles_, 0)), free_(std::exchange(o.free_, 0)), capacity_(o.capacity_),
      serial_(o.serial_), time_(o.time_), steps_(o.steps_) {}

GpuSystem& GpuSystem::operator=(GpuSystem&& o) noexcept {
    if (this != &o) {
        release();
        effect_ = o.effect_;
        emission_ = o.emission_;
        program_ = std::exchange(o.program_, 0);
        particles_ = std::exchange(o.particles_, 0);
        free_ = std::exchange(o.free_, 0);
        capacity_ = o.capacity_;
        serial_ = o.serial_;
        time_ = o.time_;
        steps_ = o.steps_;
    }
    return *this;
}

GpuSystem::~GpuSystem() { release(); }

void GpuSystem::release() noexcept {
    if (program_ != 0) glDeleteProgram(program_);
    const GLuint b[2] = {particles_, free_};
    if (particles_ != 0) glDeleteBuffers(2, b);
    program_ = particles_ = free_ = 0;
}

void GpuSystem::step_fixed() {
    const uint32_t due = static_cast<uint32_t>(std::min<size_t>(emission_.due(effect_->settings, time_), capacity_));
    glUseProgram(program_);
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, shader::glsl::kParticleBinding, particles_);
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, shader::glsl::kFreeBinding, free_);
    glUniform1ui(glGetUniformLocation(program_, "u_capacity"), capacity_);
    glUniform1ui(glGetUniformLocation(program_, "u_emit"), due);
    glUniform1ui(glGetUniformLocation(program_, "u_serial"), serial_);
    glUniform1f(glGetUniformLocation(program_, "u_time"), float(time_));
    const GLint pass = glGetUniformLocation(program_, "u_pass");
    const auto groups = [](uint32_t n) { return (n + shader::glsl::kLocalSize - 1) / shader::glsl::kLocalSize; };
    if (due > 0) {  // emit into free slots, then take them off the list
        glUniform1i(pass, shader::glsl::kPassEmit);
        glDispatchCompute(groups(due), 1, 1);
        glMemoryBarrier(GL_SHADER_STORAGE_BARRIER_BIT);
        glUniform1i(pass, shader::glsl::kPassCommit);
        glDispatchCompute(1, 1, 1);
        glMemoryBarrier(GL_SHADER_STORAGE_BARRIER_BIT);
    }
    glUniform1i(pass, shader::glsl::kPassUpdate);
    glDispatchCompute(groups(capacity_), 1, 1);
    glMemoryBarrier(GL_SHADER_STORAGE_BARRIER_BIT | GL_VERTEX_ATTRIB_ARRAY_BARRIER_BIT | GL_BUFFER_UPDATE_BARRIER_BIT);
    glUseProgram(0);
    serial_ += due;
    ++steps_;
    time_ = double(steps_) * fx::kFixedStep;
}

std::vector<GpuParticle> GpuSystem::read_live() const {
    std::vector<float> rec(size_t(capacity_) * shader::glsl::kRecordFloats);
    glBindBuffer(GL_SHADER_STORAGE_BUFFER, particles_);
    glGetBufferSubData(GL_SHADER_STORAGE_BUFFER, 0, GLsizeiptr(rec.size() * sizeof(float)), rec.data());
    glBindBuffer(GL_SHADER_STORAGE_BUFFER, 0);
    std::vector<GpuParticle> out;
    for (size_t i = 0; i < capacity_; ++i) {
        const float* q = &rec[i * shader::glsl::kRecordFloats];
        if (q[14] < 0.5f) continue;  // life.z: alive
        out.push_back({q[0], q[1], q[2], q[3], q[4], q[5], q[6], q[7], q[11], q[12]});
    }
    return out;
}

}  // namespace neatfx::render
