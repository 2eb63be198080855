// The generated network on the GPU (Mesa llvmpipe through EGL here): shader::glsl_network_kernel
// of a program, run as a GLSL 4.3 compute shader over the same input arrays as net's reference
// evaluator, matches it within kTolerance, for every activation, with hidden nodes. Why the
// tolerance holds: docs/architecture.md ("Generated shaders").
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include <epoxy/gl.h>
#include <gtest/gtest.h>

#include "evo/breed.h"
#include "neat/random.h"
#include "net/reference.h"
#include "render/gpu_system.h"
#include "render_test_util.h"
#include "shader/generate.h"
#include "tests/fx/minimal_effect.h"

namespace neatfx::render::test {
namespace {

constexpr float kTolerance = 2e-4f;   ///< largest |GPU - CPU| of an output
constexpr size_t kSamples = 8192;

/// The program's outputs for `in` (num_inputs floats per sample) from the generated kernel.
std::vector<float> run_on_gpu(const net::Program& program, const std::vector<float>& in, std::string* log) {
    const GLuint p = compile_compute_program(shader::glsl_network_kernel(program), log);
    if (p == 0) return {};
    const size_t n = in.size() / program.num_inputs;
    GLuint buf[2];
    glGenBuffers(2, buf);
    glBindBuffer(GL_SHADER_STORAGE_BUFFER, buf[0]);
    glBufferData(GL_SHADER_STORAGE_BUFFER, GLsizeiptr(in.size() * sizeof(float)), in.data(), GL_STATIC_DRAW);
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 0, buf[0]);
    glBindBuffer(GL_SHADER_STORAGE_BUFFER, buf[1]);
    glBufferData(GL_SHADER_STORAGE_BUFFER, GLsizeiptr(n * program.num_outputs * sizeof(float)), nullptr,
                 GL_DYNAMIC_READ);
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 1, buf[1]);
    glUseProgram(p);
    glUniform1ui(glGetUniformLocation(p, "u_count"), GLuint(n));
    glDispatchCompute(GLuint((n + shader::glsl::kLocalSize - 1) / shader::glsl::kLocalSize), 1, 1);
    glMemoryBarrier(GL_BUFFER_UPDATE_BARRIER_BIT);
    std::vector<float> out(n * program.num_outputs);
    glGetBufferSubData(GL_SHADER_STORAGE_BUFFER, 0, GLsizeiptr(out.size() * sizeof(float)), out.data());
    glUseProgram(0);
    glDeleteBuffers(2, buf);
    glDeleteProgram(p);
    if (const GLenum e = glGetError(); e != GL_NO_ERROR) *log = "GL error " + std::to_string(e);
    return out;
}

/// A generic effect with hidden activation `a` (also at the outputs), mutated hard so that it
/// has hidden nodes.
net::Program program_for(neat::Activation a, uint64_t seed) {
    Rng rng(seed);
    fx::Effect e = neatfx::fixtures::minimal_effect(fx::EffectClass::Generic, rng, a).edit();
    e.genome.output_activation = a;
    evo::EffectAsset asset;
    asset.effect = fx::CheckedEffect::check_or_throw(std::move(e));
    evo::BreedSettings settings;
    settings.strength = 6.0;
    for (uint64_t k = 0; k < 6; ++k) asset = evo::mutate(asset, settings, seed * 100 + k);
    return net::compile(asset.effect->genome, fx::effect_layout(asset.effect.get()).io_names());
}

TEST(GpuNetwork, GeneratedKernelMatchesTheReferenceEvaluatorForEveryActivation) {
    NEATFX_REQUIRE_GL();
    ASSERT_GE(epoxy_gl_version(), 43) << "compute shaders need OpenGL 4.3";
    for (int ai = 0; ai < neat::kActivationCount; ++ai) {
        const auto a = static_cast<neat::Activation>(ai);
        const net::Program program = program_for(a, 7 + uint64_t(ai));
        // Inputs over the range particles see (positions and distances within +-6 units, ages and
        // the random constant within [-1, 1]) and beyond, to the +-64 clamp.
        Rng rng(99);
        std::vector<float> in(kSamples * program.num_inputs);
        for (size_t i = 0; i < in.size(); ++i)
            in[i] = i < in.size() / 2 ? float(rng.uniform(-6.0, 6.0)) : float(rng.uniform(-80.0, 80.0));
        std::string log;
        const std::vector<float> gpu = run_on_gpu(program, in, &log);
        ASSERT_EQ(gpu.size(), kSamples * program.num_outputs) << neat::activation_name(a) << ": " << log;
        // The reference, on the same samples (columns).
        std::vector<std::vector<float>> cols(program.num_inputs, std::vector<float>(kSamples));
        std::vector<std::vector<float>> outs(program.num_outputs, std::vector<float>(kSamples));
        for (size_t s = 0; s < kSamples; ++s)
            for (size_t k = 0; k < program.num_inputs; ++k) cols[k][s] = in[s * program.num_inputs + k];
        std::vector<const float*> ip;
        std::vector<float*> op;
        for (auto& c : cols) ip.push_back(c.data());
        for (auto& c : outs) op.push_back(c.data());
        net::reference_evaluate(program, net::BatchIO{ip, op, {}}, kSamples);
        // Step and tangent jump: a sum within float rounding of a jump may land on either side.
        // Every other activation must match everywhere; those two at all but a few samples.
        const bool jumps = a == neat::Activation::Step || a == neat::Activation::Tangent;
        size_t off = 0;
        float worst = 0.0f;
        for (size_t s = 0; s < kSamples; ++s) {
            for (size_t k = 0; k < program.num_outputs; ++k) {
                const float d = std::fabs(gpu[s * program.num_outputs + k] - outs[k][s]);
                if (!(d <= kTolerance)) ++off;
                else worst = std::max(worst, d);
            }
        }
        EXPECT_GT(program.nodes.size(), program.num_outputs) << neat::activation_name(a) << ": no hidden node";
        if (jumps) EXPECT_LE(off, kSamples * program.num_outputs / 200) << neat::activation_name(a);
        else EXPECT_EQ(off, 0u) << neat::activation_name(a);
        EXPECT_LE(worst, kTolerance) << neat::activation_name(a);
        std::printf("%-16s %zu nodes: max |GPU - CPU| %.3g, %zu of %zu outputs beyond %.1g\n",
                    std::string(neat::activation_name(a)).c_str(), program.nodes.size(), double(worst), off,
                    kSamples * program.num_outputs, double(kTolerance));
    }
}

}  // namespace
}  // namespace neatfx::render::test
