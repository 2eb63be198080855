// Draws a running fx::System into the current framebuffer with OpenGL 3.3 core, as the paper does
// (III-D): billboards, beam ribbons, plane quads, trails, premultiplied blending with no depth
// writes and a stable draw order (docs/architecture.md, "Rendering").
#pragma once

#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "fx/system.h"
#include "render/camera.h"
#include "render/gpu_system.h"
#include "render/shaders.h"
#include "render/texture.h"

namespace neatfx::render {

/// How to draw (beyond what the effect's settings say).
struct RenderStyle {
    std::optional<fx::BlendMode> blend;  ///< overrides settings().blend when set
    int beam_segments = 64;      ///< tessellation of each beam curve, 1..4096 segments
    float beam_width = 0.0f;     ///< ribbon width, units; <= 0: settings().particle_size * 2
    bool trail_ribbon = false;   ///< trails as connected ribbons instead of billboards
    float intensity = 1.0f;      ///< multiplies every alpha (additive: brightness), 0..16
    bool ground_grid = false;    ///< lines on the xz plane at the system's y
    float grid_spacing = 1.0f;   ///< units between grid lines
    int grid_half_lines = 8;     ///< lines on each side of the centre, 0..1000
    glm::vec4 grid_colour{0.5f, 0.55f, 0.6f, 0.35f};  ///< rgb 0..1, alpha 0..1
    /// Folder the effect's texture path is relative to (the effect file's folder).
    std::filesystem::path texture_dir;
    /// Additive effects are drawn into a float buffer and tone-mapped (tone_curve), so dense
    /// areas keep their colour instead of clipping to white. false: drawn straight into the target.
    bool tone_map = true;
};

/// The ribbon width of `settings`' beams drawn in `style`, units: style.beam_width, or
/// particle_size * 2 when that is <= 0.
float beam_width(const RenderStyle& style, const fx::EffectSettings& settings);

/// Where the tone curve leaves the identity, 0..1 of full brightness.
inline constexpr float kToneKnee = 0.6f;

/// The tone curve applied to the largest channel m of an additive effect's summed light (each
/// pixel's colour is scaled by T(m) / m, keeping its hue): T(m) = m up to kToneKnee, then
/// k + (1 - k)(1 - e^{-(m - k)/(1 - k)}), continuous with slope 1 and approaching 1. Engines
/// exporting an effect apply the same (docs/architecture.md, "Rendering").
float tone_curve(float m);

class Renderer {
public:
    /// Compiles the shaders and makes the buffers; needs a current GL 3.3 core context (which
    /// must outlive the Renderer). nullopt with *error on failure.
    static std::optional<Renderer> create(std::string* error = nullptr);

    Renderer(Renderer&&) noexcept;
    Renderer& operator=(Renderer&&) noexcept;
    ~Renderer();

    /// Clears the bound framebuffer to `background` (rgb 0..1 and alpha 0..1; alpha 0 for a
    /// transparent export) and sets the blend state.
    void clear(const glm::vec4& background) const;

    /// Draws `system` seen by `camera` into the bound framebuffer, whose aspect ratio is
    /// width / height (pixels; the viewport is the caller's). Texture problems are reported
    /// through warnings(), never thrown.
    void draw(const fx::System& system, const OrbitCamera& camera, const RenderStyle& style,
              int width, int height);
    /// Draws a GPU simulation straight from its particle buffer, with no read-back: billboards
    /// as for a generic System, unsorted (alpha blending draws in slot order), then tone-mapped.
    void draw(const GpuSystem& system, const OrbitCamera& camera, const RenderStyle& style, int width,
              int height);

    /// Warnings since the last call (e.g. a missing texture that fell back to the glow), each
    /// texture's once; the list is emptied.
    std::vector<std::string> take_warnings();

    /// Draw calls of the effect's geometry in the last draw() (for tests: billboards are one call
    /// per system; the tone-mapping pass is not counted).
    int last_draw_calls() const { return draw_calls_; }

private:
    Renderer() = default;
    struct Gl;
    struct Pass;
    struct TextureEntry {
        Texture texture;
        bool builtin = false;  ///< the procedural glow (fallback included)
    };
    /// The texture of an effect's `texture` setting (relative to style.texture_dir); "" = the glow.
    const TextureEntry& texture_for(const std::string& name, const RenderStyle& style);
    /// The grid, the blend and the HDR buffer (for additive light) of one draw, its texture bound.
    Pass begin_pass(const glm::vec3& origin, fx::BlendMode settings_blend, const std::string& texture,
                    const OrbitCamera& camera, const RenderStyle& style, int width, int height);
    void draw_mesh(const Pass& pass, unsigned mode, bool textured);  ///< Gl::vertices as `mode`
    void draw_billboards(const Pass& pass, unsigned vao, size_t count);  ///< `count` instances of `vao`
    void end_pass(const Pass& pass);  ///< tone-maps the HDR light onto the caller's target

    std::unique_ptr<Gl> gl_;
    std::map<std::string, TextureEntry> textures_;  ///< by resolved path; "" = the glow
    std::vector<std::string> warnings_;
    int draw_calls_ = 0;
    bool texture_builtin_ = false;  ///< the bound texture is the glow (beams draw a cross-section then)
};

}  // namespace neatfx::render
