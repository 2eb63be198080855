// The GPU simulation of a generic effect: the generated GLSL 4.3 compute shader (shader/,
// Backend::Glsl) steps particle records held in a buffer, with neatfx's fixed 1/60 s step and
// emission clock. Needs a current OpenGL 4.3 context. render::Renderer draws it from the buffer
// (no read-back); `neatfx render --gpu` and `neatfx bench gpu` use it (docs/architecture.md,
// "Generated shaders").
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "fx/effect.h"
#include "fx/system.h"

namespace neatfx::render {

/// One particle read back from the GPU (tests): system space, as fx::ElementView.
struct GpuParticle {
    float x, y, z;     ///< position relative to the system, units
    float size;        ///< units
    float r, g, b, a;  ///< colour 0..1, alpha with the life curves applied
    float age, ttl;    ///< seconds
};

/// Compiles and links a compute shader (a current OpenGL 4.3 context); 0 with the compiler's log
/// in *error on failure. The caller owns the program (glDeleteProgram).
unsigned compile_compute_program(const std::string& source, std::string* error);

class GpuSystem {
public:
    /// Compiles the effect's shader and allocates max_particles records; nullopt with the reason
    /// (a class the GPU path cannot express, no OpenGL 4.3, a compile error) in *error.
    static std::optional<GpuSystem> create(const fx::CheckedEffect& effect, uint32_t seed, std::string* error);
    GpuSystem(GpuSystem&& other) noexcept;
    GpuSystem& operator=(GpuSystem&& other) noexcept;
    GpuSystem(const GpuSystem&) = delete;
    ~GpuSystem();

    /// Runs one internal step (1/60 s): emission, then every live particle's update.
    void step_fixed();
    double time() const { return time_; }  ///< seconds simulated
    /// The live particles (reads the buffer back: for tests and measurements, not for drawing).
    std::vector<GpuParticle> read_live() const;
    unsigned buffer() const { return particles_; }  ///< the GL buffer of particle records
    uint32_t capacity() const { return capacity_; }  ///< records in buffer(): max_particles
    uint64_t steps() const { return steps_; }        ///< internal steps run
    const fx::CheckedEffect& effect() const { return effect_; }

private:
    GpuSystem() = default;
    void release() noexcept;  ///< deletes the program and the buffers
    fx::CheckedEffect effect_;
    fx::EmissionClock emission_;
    unsigned program_ = 0, particles_ = 0, free_ = 0;
    uint32_t capacity_ = 0, serial_ = 0;
    double time_ = 0.0;
    uint64_t steps_ = 0;
};

}  // namespace neatfx::render
