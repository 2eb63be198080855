// The shader generator: every back end's text for a checked-in effect equals its golden (text
// made by the generator itself), the literals and identifiers are always valid, settings reach
// the code, and what a back end cannot express is refused with the feature named.
//
// Goldens: tests/shader/golden/. Refresh them on purpose after a deliberate change of the
// generated code with NEATFX_UPDATE_GOLDENS=1 build/tests/shader/test_shader, then read the diff.
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <ostream>
#include <regex>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include "fx/effect.h"
#include "io/effect_file.h"
#include "neat/genome.h"
#include "neat/random.h"
#include "shader/generate.h"
#include "shader/literal.h"
#include "tests/fx/minimal_effect.h"

namespace neatfx::shader {
namespace {

const std::filesystem::path kDir = NEATFX_SHADER_TEST_DIR;

fx::CheckedEffect load(const std::string& name) { return io::load_effect(kDir / "effects" / name).effect; }

std::string read_text(const std::filesystem::path& path) {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

fx::CheckedEffect edited(const fx::CheckedEffect& effect, void (*change)(fx::Effect&)) {
    fx::Effect e = effect.edit();
    change(e);
    return fx::CheckedEffect::check_or_throw(std::move(e));
}

/// Compares `text` with golden/`name`, or rewrites it under NEATFX_UPDATE_GOLDENS.
void expect_golden(const std::string& text, const std::string& name, const std::string& what) {
    const std::filesystem::path golden = kDir / "golden" / name;
    if (std::getenv("NEATFX_UPDATE_GOLDENS") != nullptr) {
        std::ofstream(golden, std::ios::binary) << text;
        GTEST_SKIP() << "rewrote " << golden;
    }
    ASSERT_TRUE(std::filesystem::exists(golden)) << golden << " is missing (NEATFX_UPDATE_GOLDENS=1 makes it)";
    EXPECT_EQ(text, read_text(golden)) << "the generated " << what << " changed; if on purpose, refresh with "
                                       << "NEATFX_UPDATE_GOLDENS=1 and read the diff";
}

struct GoldenCase {
    Backend backend;
    const char* effect;
    const char* golden;
};

void PrintTo(const GoldenCase& c, std::ostream* os) { *os << backend_name(c.backend) << " " << c.golden; }

class ShaderGolden : public ::testing::TestWithParam<GoldenCase> {};

TEST_P(ShaderGolden, GeneratedTextEqualsItsGolden) {
    const GoldenCase c = GetParam();
    expect_golden(generate(load(c.effect), c.backend, 1), c.golden, std::string(backend_name(c.backend)) + " code");
}

INSTANTIATE_TEST_SUITE_P(Backends, ShaderGolden,
                         ::testing::Values(GoldenCase{Backend::Glsl, "evolved.neatfx", "evolved.comp"},
                                           GoldenCase{Backend::Godot, "evolved.neatfx", "evolved.shader"},
                                           GoldenCase{Backend::Godot4, "evolved.neatfx", "evolved.gdshader"},
                                           GoldenCase{Backend::VfxGraph, "evolved.neatfx", "evolved_vfxgraph.hlsl"},
                                           GoldenCase{Backend::Niagara, "evolved.neatfx", "evolved_niagara.hlsl"},
                                           GoldenCase{Backend::WebGl, "evolved.neatfx", "evolved_webgl.vert"}),
                         [](const auto& info) { return std::string(backend_name(info.param.backend)); });

// The Godot 4 draw passes (billboards and trail ribbons), which tests/export/test_godot4.sh also
// compiles in Godot 4.
TEST(ShaderGolden, Godot4DrawPassesEqualTheirGoldens) {
    expect_golden(godot4_draw_shader(fx::BlendMode::Additive, false), "godot4_draw.gdshader", "Godot 4 draw pass");
    expect_golden(godot4_draw_shader(fx::BlendMode::Alpha, true), "godot4_draw_trail_alpha.gdshader",
                  "Godot 4 trail draw pass");
}

TEST(ShaderLiteral, FloatsReadBackExactlyWithADotAndNoSuffix) {
    const float values[] = {0.0f, 1.0f, -2.5f, 0.1f, 1e-7f, 3e8f, 1.17549435e-38f, 1e-45f, 3.4028235e38f,
                            -0.0f, 123456.789f, 0.99999997565918688041f};
    for (const float x : values) {
        const std::string s = literal(x, "x");
        EXPECT_NE(s.find('.'), std::string::npos) << s;
        EXPECT_EQ(s.find(','), std::string::npos) << s;
        EXPECT_EQ(s.find_first_of("fFnNiI"), std::string::npos) << s;
        float back = 0.0f;
        const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), back);
        EXPECT_EQ(ec, std::errc()) << s;
        EXPECT_EQ(end, s.data() + s.size()) << s;
        EXPECT_EQ(back, x) << s;
    }
    EXPECT_EQ(literal(1.0f, "x"), "1.0");
    EXPECT_EQ(literal(-2.5e-7f, "x"), "-2.5e-07");
}

TEST(ShaderLiteral, NanAndInfinityAreRefusedByName) {
    for (const float x : {std::numeric_limits<float>::quiet_NaN(), std::numeric_limits<float>::infinity(),
                          -std::numeric_limits<float>::infinity()}) {
        try {
            (void)literal(x, "genome: a connection weight");
            FAIL() << "no error for " << x;
        } catch (const GenerateError& e) {
            EXPECT_STREQ(e.what(), "genome: a connection weight: not a finite number");
        }
    }
}

TEST(ShaderLiteral, IdentifiersAreAlwaysValid) {
    EXPECT_EQ(identifier("Dc"), "Dc");
    EXPECT_EQ(identifier("2x"), "_2x");
    EXPECT_EQ(identifier("shape_size.x"), "shape_size_x");
    EXPECT_EQ(identifier(""), "_");
    EXPECT_EQ(identifier("a-b c"), "a_b_c");
}

TEST(ShaderGenerate, EverySupportedBackendNamesNoNanAndUsesTheSettings) {
    const fx::CheckedEffect e = load("evolved.neatfx");
    for (int b = 0; b < kBackendCount; ++b) {
        const std::string text = generate(e, Backend(b), 1);
        // No NaN or infinity in the code (isnan() is the guard every bound starts with); comments
        // may name them.
        std::string code;
        std::istringstream lines(text);
        for (std::string line; std::getline(lines, line);) code += line.substr(0, line.find("//")) + "\n";
        const std::regex bad("(^|[^A-Za-z_])(nan|inf|infinity)([^A-Za-z_]|$)", std::regex::icase);
        EXPECT_FALSE(std::regex_search(code, bad)) << backend_name(Backend(b));
        EXPECT_NE(text.find("isnan("), std::string::npos) << backend_name(Backend(b));
        EXPECT_NE(text.find("max_speed"), std::string::npos) << backend_name(Backend(b));
    }
    // A setting's value reaches the GLSL literals (settings are literals there, parameters elsewhere).
    const fx::CheckedEffect faster = edited(e, [](fx::Effect& x) { x.settings.max_speed = 7.25f; });
    EXPECT_EQ(generate(e, Backend::Glsl).find("7.25"), std::string::npos);
    EXPECT_NE(generate(faster, Backend::Glsl).find("7.25"), std::string::npos);
    EXPECT_NE(generate(faster, Backend::Godot).find("uniform float nfx_max_speed : hint_range(0.0, 1000.0) = 7.25;"),
              std::string::npos);
    // The seed reaches the spawn draws.
    EXPECT_NE(generate(e, Backend::Glsl, 1), generate(e, Backend::Glsl, 2));
}

TEST(ShaderGenerate, TheNetworkIsWrittenFromTheProgram) {
    const fx::CheckedEffect e = load("evolved.neatfx");
    const std::string text = generate(e, Backend::Glsl);
    // A changed weight changes exactly that literal.
    const fx::CheckedEffect w = edited(e, [](fx::Effect& x) { x.genome.connections[0].weight = 1.8125f; });
    EXPECT_EQ(text.find("(1.8125)"), std::string::npos);
    EXPECT_NE(generate(w, Backend::Glsl).find("(1.8125)"), std::string::npos);
    // A disabled connection is gone.
    const fx::CheckedEffect off = edited(w, [](fx::Effect& x) { x.genome.connections[0].enabled = false; });
    EXPECT_EQ(generate(off, Backend::Glsl).find("(1.8125)"), std::string::npos);
}

TEST(ShaderGenerate, ClassesABackendCannotExpressAreRefusedByName) {
    Rng rng(3);
    const fx::CheckedEffect beam = neatfx::fixtures::minimal_effect(fx::EffectClass::Beam, rng);
    const fx::CheckedEffect plane = neatfx::fixtures::minimal_effect(fx::EffectClass::Plane, rng);
    const fx::CheckedEffect trail = neatfx::fixtures::minimal_effect(fx::EffectClass::Trail, rng);
    for (int b = 0; b < kBackendCount; ++b) {
        if (Backend(b) == Backend::WebGl) continue;  // the page steps coupled elements (below)
        EXPECT_NE(unsupported(beam, Backend(b)).find("the beam class"), std::string::npos);
        EXPECT_NE(unsupported(plane, Backend(b)).find("the plane class"), std::string::npos);
        EXPECT_THROW((void)generate(beam, Backend(b)), GenerateError);
    }
    EXPECT_EQ(unsupported(beam, Backend::WebGl), "");
    EXPECT_EQ(unsupported(plane, Backend::WebGl), "");
    EXPECT_EQ(unsupported(trail, Backend::Godot),
              "godot: the trail class (trail points dropped behind every particle): Godot 3's Particles node "
              "has no trails, ribbons or quads");
    EXPECT_EQ(unsupported(trail, Backend::VfxGraph), "");  // the heads; the engine draws the trail
    EXPECT_EQ(unsupported(trail, Backend::Godot4), "");    // the heads; trail ribbons draw the trail
    EXPECT_EQ(unsupported(trail, Backend::WebGl), "");  // the heads; the page keeps the trail points
    EXPECT_EQ(unsupported(beam, Backend::Godot4),
              "godot4: the beam class (curves through moving control points): Godot 4's GPUParticles3D has "
              "trails, but no curves or quads through coupled particles");
}

TEST(ShaderGenerate, WebGlIsOneTransformFeedbackStepInGlslEs) {
    const fx::CheckedEffect e = load("evolved.neatfx");
    const std::string es = generate(e, Backend::WebGl), gl = generate(e, Backend::Glsl);
    EXPECT_EQ(es.rfind("#version 300 es\n", 0), 0u);
    EXPECT_EQ(es.find("precise"), std::string::npos);  // GLSL ES 3.00 has no precise; GLSL 4.3 keeps it
    EXPECT_NE(gl.find("precise float"), std::string::npos);
    for (const char* name : webgl::kAttributes) EXPECT_NE(es.find(std::string("in vec4 ") + name + ";"), std::string::npos);
    for (const char* name : webgl::kOutputs) EXPECT_NE(es.find(std::string("out vec4 ") + name + ";"), std::string::npos);
    // The same network and update as the compute shader: the text between the network's comment and
    // the life curves is identical but for `precise`.
    auto update = [](std::string text) {
        for (size_t at; (at = text.find("precise ")) != std::string::npos;) text.erase(at, 8);
        const size_t a = text.find("// the network:");
        return text.substr(a, text.find("age += dt;") - a);
    };
    EXPECT_EQ(update(es), update(gl));
    EXPECT_NE(generate(e, Backend::WebGl, 1), generate(e, Backend::WebGl, 2));
}

TEST(ShaderGenerate, WebGlStepsBeamPointsAndPlaneCornersAsTheirClassesMoveThem) {
    Rng rng(5);
    fx::Effect b = neatfx::fixtures::minimal_effect(fx::EffectClass::Beam, rng).edit();
    b.settings.control_points = 7;
    b.settings.beam_pin_ends = true;
    b.settings.beam_target = {1.5f, 2.0f, -0.5f};
    const std::string beam = generate(fx::CheckedEffect::check_or_throw(std::move(b)), Backend::WebGl);
    // One vertex per control point: its beam and its index; the points along the line to the
    // target, the ends pinned there after the move; the distance input to the target.
    EXPECT_NE(beam.find("uint i = uint(gl_VertexID) / uint(7), k = uint(gl_VertexID) % uint(7);"), std::string::npos);
    EXPECT_NE(beam.find("vec3 p = vec3(1.5, 2.0, -0.5) * line_t;"), std::string::npos);
    EXPECT_NE(beam.find("if (k != uint(0) && k != uint(6)) p += jitter;"), std::string::npos);
    EXPECT_NE(beam.find("if (k == uint(6)) { p = vec3(1.5, 2.0, -0.5); v = vec3(0.0, 0.0, 0.0); }"), std::string::npos);
    EXPECT_NE(beam.find("length(p - vec3(1.5, 2.0, -0.5))"), std::string::npos);
    EXPECT_EQ(beam.find(webgl::kRecordTexture), std::string::npos);
    // A frame other than cartesian turns about the beam's axis, not the vertical.
    fx::Effect c = neatfx::fixtures::minimal_effect(fx::EffectClass::Beam, rng).edit();
    c.settings.velocity_frame = fx::VelocityFrame::Cylinder;
    c.genome = neat::minimal_genome(fx::effect_layout(c).minimal(), neat::Activation::Tanh, neat::Activation::Identity, 1.0, rng);
    EXPECT_NE(generate(fx::CheckedEffect::check_or_throw(std::move(c)), Backend::WebGl).find("vec3 axis = beam_len > 1.0e-06"),
              std::string::npos);

    fx::Effect q = neatfx::fixtures::minimal_effect(fx::EffectClass::Plane, rng).edit();
    q.settings.output_rise = true;
    q.settings.rise_speed = 0.75f;
    q.genome = neat::minimal_genome(fx::effect_layout(q).minimal(), neat::Activation::Tanh, neat::Activation::Identity, 1.0, rng);
    const std::string plane = generate(fx::CheckedEffect::check_or_throw(std::move(q)), Backend::WebGl);
    // Four vertices a quad; each reads its quad's corners from the records' texture for the
    // distance input (to the quad's centre, in the xz plane), rises at the fixed speed and by the
    // network's Vy output, and is born a corner of a square around the shape's point.
    EXPECT_NE(plane.find("uint i = uint(gl_VertexID) / uint(4), k = uint(gl_VertexID) % uint(4);"), std::string::npos);
    EXPECT_NE(plane.find(std::string("uniform highp sampler2D ") + webgl::kRecordTexture + ";"), std::string::npos);
    EXPECT_NE(plane.find("float quad_cx = ((c0.x + c1.x) + (c2.x + c3.x)) * 0.25;"), std::string::npos);
    EXPECT_NE(plane.find("length(vec2(p.x - quad_cx, p.z - quad_cz))"), std::string::npos);
    EXPECT_NE(plane.find("p.y += st * 0.75;"), std::string::npos);
    EXPECT_NE(plane.find("v.y = f_vy * "), std::string::npos);
    EXPECT_NE(plane.find("vec3 p = centre + vec3("), std::string::npos);
    EXPECT_EQ(plane.find("n1 = p.y"), std::string::npos);  // no Py input: the corners of a quad share one y
}

TEST(ShaderGenerate, Godot4SpawnsInStartAndStepsInProcess) {
    const fx::CheckedEffect e = load("evolved.neatfx");
    const std::string four = generate(e, Backend::Godot4), three = generate(e, Backend::Godot);
    const size_t start = four.find("\nvoid start() {\n"), process = four.find("\nvoid process() {\n");
    ASSERT_NE(start, std::string::npos);
    ASSERT_NE(process, std::string::npos);
    EXPECT_LT(start, process);
    // The spawn in start(), the network in process(); Godot 3's entry point and flag are gone.
    EXPECT_GT(four.find("CUSTOM = vec4(0.0, 0.0, ttl, rnd);"), start);
    EXPECT_LT(four.find("CUSTOM = vec4(0.0, 0.0, ttl, rnd);"), process);
    EXPECT_GT(four.find("// the network:"), process);
    EXPECT_EQ(four.find("RESTART)"), std::string::npos);
    EXPECT_EQ(four.find("vertex()"), std::string::npos);
    EXPECT_NE(three.find("if (RESTART) {"), std::string::npos);
    // One generator: both versions read the same settings and write the same network.
    auto network = [](const std::string& text) {
        const size_t a = text.find("// the network:");
        return text.substr(a, text.find("ACTIVE =") - a);
    };
    EXPECT_EQ(network(four), network(three));
    EXPECT_NE(four.find("uniform float nfx_max_speed : hint_range(0.0, 1000.0)"), std::string::npos);
}

TEST(ShaderGenerate, Godot4DrawPassesReadTheTextureAsAColourAndTrailsAsRibbons) {
    for (const fx::BlendMode blend : {fx::BlendMode::Additive, fx::BlendMode::Alpha}) {
        for (const bool trail : {false, true}) {
            const std::string text = godot4_draw_shader(blend, trail);
            EXPECT_NE(text.find("shader_type spatial;"), std::string::npos);
            EXPECT_NE(text.find("uniform sampler2D glow : source_color"), std::string::npos);
            EXPECT_NE(text.find(blend == fx::BlendMode::Additive ? "blend_add" : "blend_mix"), std::string::npos);
            EXPECT_EQ(text.find("particle_trails") != std::string::npos, trail);
            EXPECT_EQ(text.find("INV_VIEW_MATRIX") != std::string::npos, !trail);  // billboards only
        }
    }
}

TEST(ShaderGenerate, GodotRefusesEmissionItsParticlesNodeCannotDo) {
    const fx::CheckedEffect e = load("evolved.neatfx");
    EXPECT_EQ(unsupported(e, Backend::Godot), "");
    const fx::CheckedEffect both = edited(e, [](fx::Effect& x) {
        x.settings.emission_rate = 50.0f;
        x.settings.burst_count = 20;
    });
    EXPECT_NE(unsupported(both, Backend::Godot).find("a stream and bursts at once"), std::string::npos);
    EXPECT_EQ(unsupported(both, Backend::Glsl), "");
    const fx::CheckedEffect close = edited(e, [](fx::Effect& x) {
        x.settings.emission_rate = 0.0f;
        x.settings.burst_count = 20;
        x.settings.burst_interval = 0.5f;
        x.settings.ttl_max = 2.0f;
    });
    EXPECT_NE(unsupported(close, Backend::Godot).find("burst_interval < ttl_max"), std::string::npos);
    EXPECT_EQ(unsupported(e, Backend::Godot4), "");
    EXPECT_EQ(unsupported(both, Backend::Godot4),
              "godot4: a stream and bursts at once (emission_rate and burst_count): Godot 4's GPUParticles3D "
              "emits evenly or all at once, not both");
    EXPECT_NE(unsupported(close, Backend::Godot4).find("Godot 4 restarts every particle of a burst"), std::string::npos);
}

}  // namespace
}  // namespace neatfx::shader
