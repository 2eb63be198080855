// The C API (include/neatfx/neatfx.h) over the core: handles wrap evo::EffectAsset and fx::System.
// Every entry point catches every exception (guard()); nothing here keeps global mutable state.
#include "neatfx/neatfx.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <exception>
#include <filesystem>
#include <fstream>
#include <limits>
#include <memory>
#include <new>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "capi/handles.h"
#include "fx/effect.h"
#include "fx/system.h"
#include "evo/breed.h"
#include "evo/step.h"
#include "evo/variation.h"
#include "io/effect_file.h"

using namespace neatfx;

namespace {

using capi::class_or_fail;
using capi::fail;
using capi::guard;
using capi::new_effect;
using capi::require;
using capi::strength_or_fail;

/// True if `text` is JSON whose format.version is an integer newer than this build reads.
bool is_newer_version(std::string_view text) noexcept {
    try {
        const auto j = nlohmann::json::parse(text, nullptr, false);
        if (!j.is_object() || !j.contains("format") || !j["format"].is_object()) return false;
        const auto& v = j["format"].value("version", nlohmann::json());
        return v.is_number_integer() && v.get<int64_t>() > io::kEffectFormatVersion;
    } catch (...) {
        return false;
    }
}

/// Parses effect text; refusals become NFX_ERROR_PARSE (or NFX_ERROR_VERSION), prefixed.
evo::EffectAsset parse_effect(std::string_view text, const std::string& prefix) {
    try {
        return io::effect_from_text(text);
    } catch (const io::EffectFileError& e) {
        fail(is_newer_version(text) ? NFX_ERROR_VERSION : NFX_ERROR_PARSE, prefix + e.what());
    }
}

/// Reads a whole file, refusing anything but a regular file of at most kMaxEffectFileBytes.
std::string read_file(const std::filesystem::path& path) {
    const std::string name = path.string();
    std::error_code ec;
    const auto st = std::filesystem::status(path, ec);
    if (ec || !std::filesystem::exists(st)) fail(NFX_ERROR_IO, name + ": no such file");
    if (!std::filesystem::is_regular_file(st)) fail(NFX_ERROR_IO, name + ": not a regular file");
    const auto size = std::filesystem::file_size(path, ec);
    if (ec) fail(NFX_ERROR_IO, name + ": cannot read its size: " + ec.message());
    if (size > io::kMaxEffectFileBytes)
        fail(NFX_ERROR_PARSE, name + ": file too large (" + std::to_string(size) + " bytes, at most " +
                                  std::to_string(io::kMaxEffectFileBytes) + ")");
    std::ifstream in(path, std::ios::binary);
    if (!in) fail(NFX_ERROR_IO, name + ": cannot open for reading");
    std::string text(static_cast<size_t>(size), '\0');
    in.read(text.data(), static_cast<std::streamsize>(text.size()));
    if (in.gcount() != static_cast<std::streamsize>(text.size()))
        fail(NFX_ERROR_IO, name + ": read failed");
    return text;
}

nfx_particle make_point(fx::Vec3 world, float r, float g, float b, float size, float alpha) {
    return {world.x, world.y, world.z, r, g, b, size, alpha};
}

}  // namespace

extern "C" {

// --- library ---------------------------------------------------------------------------------

const char* nfx_version(void) { return "0.1.0"; }

int nfx_format_version(void) { return io::kEffectFormatVersion; }

const char* nfx_result_string(int result) {
    switch (result) {
        case NFX_OK: return "ok";
        case NFX_ERROR_IO: return "i/o error";
        case NFX_ERROR_PARSE: return "invalid effect file";
        case NFX_ERROR_VERSION: return "effect file from a newer version";
        case NFX_ERROR_INVALID: return "invalid operation";
        case NFX_ERROR_ARGUMENT: return "invalid argument";
        case NFX_ERROR_OUT_OF_MEMORY: return "out of memory";
        case NFX_ERROR_INTERNAL: return "internal error";
    }
    return "unknown result";
}

// --- effects ---------------------------------------------------------------------------------

nfx_result nfx_effect_load_file(const char* path, nfx_effect** out, char* err, size_t err_size) {
    if (out) *out = nullptr;
    return guard(err, err_size, NFX_ERROR_PARSE, [&] {
        require(path != nullptr, "path is NULL");
        require(out != nullptr, "out is NULL");
        const std::filesystem::path p = std::filesystem::u8path(path);
        const std::string text = read_file(p);
        *out = new_effect(parse_effect(text, p.string() + ": "));
    });
}

nfx_result nfx_effect_load_memory(const void* data, size_t size, nfx_effect** out, char* err,
                                  size_t err_size) {
    if (out) *out = nullptr;
    return guard(err, err_size, NFX_ERROR_PARSE, [&] {
        require(data != nullptr, "data is NULL");
        require(out != nullptr, "out is NULL");
        *out = new_effect(parse_effect({static_cast<const char*>(data), size}, ""));
    });
}

nfx_result nfx_effect_save_file(const nfx_effect* effect, const char* path, char* err,
                                size_t err_size) {
    return guard(err, err_size, NFX_ERROR_IO, [&] {
        require(effect != nullptr, "effect is NULL");
        require(path != nullptr, "path is NULL");
        io::save_effect(std::filesystem::u8path(path), effect->file);
    });
}

nfx_result nfx_effect_save_memory(const nfx_effect* effect, char* buf, size_t capacity,
                                  size_t* length, char* err, size_t err_size) {
    return guard(err, err_size, NFX_ERROR_INTERNAL, [&] {
        require(effect != nullptr, "effect is NULL");
        require(length != nullptr, "length is NULL");
        const std::string text = io::effect_to_text(effect->file);
        *length = text.size();
        if (buf == nullptr) return;
        if (capacity <= text.size())
            fail(NFX_ERROR_ARGUMENT, "buffer too small: " + std::to_string(capacity) + " bytes, need " +
                                         std::to_string(text.size() + 1));
        std::memcpy(buf, text.data(), text.size());
        buf[text.size()] = '\0';
    });
}

nfx_result nfx_effect_random(int cls, uint64_t seed, nfx_effect** out, char* err, size_t err_size) {
    if (out) *out = nullptr;
    return guard(err, err_size, NFX_ERROR_INTERNAL, [&] {
        require(out != nullptr, "out is NULL");
        const fx::EffectClass c = class_or_fail(cls);
        *out = new_effect(evo::editor_reset(c, fx::default_settings(c), evo::BreedSettings{}, 1, seed)[0]);
    });
}

nfx_result nfx_effect_mutate(const nfx_effect* parent, uint64_t seed, float strength,
                             nfx_effect** out, char* err, size_t err_size) {
    if (out) *out = nullptr;
    return guard(err, err_size, NFX_ERROR_INVALID, [&] {
        require(parent != nullptr, "parent is NULL");
        require(out != nullptr, "out is NULL");
        evo::BreedSettings settings;  // the editor's defaults
        settings.strength = strength_or_fail(strength);
        *out = new_effect(evo::mutate(parent->file, settings, seed));
    });
}

nfx_result nfx_effect_cross(const nfx_effect* a, const nfx_effect* b, uint64_t seed,
                            nfx_effect** out, char* err, size_t err_size) {
    if (out) *out = nullptr;
    return guard(err, err_size, NFX_ERROR_INVALID, [&] {
        require(a != nullptr, "a is NULL");
        require(b != nullptr, "b is NULL");
        require(out != nullptr, "out is NULL");
        *out = new_effect(evo::cross(a->file, b->file, seed));
    });
}

namespace {
constexpr size_t kMaxCandidates = 1024;

/// Hands `made` to the caller's `out` (only once all of them exist, so a failure writes nothing).
void hand_out(std::vector<evo::EffectAsset>& made, nfx_effect** out) {
    std::vector<std::unique_ptr<nfx_effect>> held;
    for (auto& m : made) held.emplace_back(new_effect(std::move(m)));
    for (size_t i = 0; i < held.size(); ++i) out[i] = held[i].release();
}
}  // namespace

nfx_result nfx_effect_reset_candidates(int cls, uint64_t seed, size_t count, nfx_effect** out, char* err,
                                       size_t err_size) {
    return guard(err, err_size, NFX_ERROR_INTERNAL, [&] {
        require(out != nullptr, "out is NULL");
        const fx::EffectClass c = class_or_fail(cls);
        if (count < 1 || count > kMaxCandidates)
            fail(NFX_ERROR_ARGUMENT, "count: must be 1.." + std::to_string(kMaxCandidates) + ", got " + std::to_string(count));
        std::vector<evo::EffectAsset> made = evo::editor_reset(c, fx::default_settings(c), evo::BreedSettings{}, count, seed);
        hand_out(made, out);
    });
}

nfx_result nfx_effect_offspring(const nfx_effect* const* parents, size_t parent_count, size_t count, uint64_t seed,
                                float strength, nfx_effect** out, char* err, size_t err_size) {
    return nfx_effect_offspring_steered(parents, parent_count, count, seed, strength, NFX_STEER_AS_SET, out, err,
                                        err_size);
}

nfx_result nfx_effect_offspring_steered(const nfx_effect* const* parents, size_t parent_count, size_t count,
                                        uint64_t seed, float strength, int steer, nfx_effect** out, char* err,
                                        size_t err_size) {
    return guard(err, err_size, NFX_ERROR_INVALID, [&] {
        require(parents != nullptr, "parents is NULL");
        require(out != nullptr, "out is NULL");
        if (parent_count < 1 || parent_count > kMaxCandidates)
            fail(NFX_ERROR_ARGUMENT, "parent_count: must be 1.." + std::to_string(kMaxCandidates) + ", got " +
                                         std::to_string(parent_count));
        if (count < 1 || count > kMaxCandidates)
            fail(NFX_ERROR_ARGUMENT, "count: must be 1.." + std::to_string(kMaxCandidates) + ", got " + std::to_string(count));
        evo::BreedSettings settings;  // the editor's defaults
        settings.strength = strength_or_fail(strength);
        if (steer < 0 || steer >= evo::kSteerCount)
            fail(NFX_ERROR_ARGUMENT, "unknown steer " + std::to_string(steer) +
                                         " (0..3: as set, fine-tune, more like this, surprise me)");
        std::vector<evo::EffectAsset> ps;
        for (size_t i = 0; i < parent_count; ++i) {
            if (parents[i] == nullptr) fail(NFX_ERROR_ARGUMENT, "parents[" + std::to_string(i) + "] is NULL");
            ps.push_back(parents[i]->file);
        }
        settings = evo::with_step(settings, evo::step_of(settings).steered(static_cast<evo::Steer>(steer)));
        std::vector<evo::EffectAsset> made = evo::editor_offspring(ps, count, settings, seed);
        hand_out(made, out);
    });
}

nfx_result nfx_effect_clone(const nfx_effect* effect, nfx_effect** out, char* err, size_t err_size) {
    if (out) *out = nullptr;
    return guard(err, err_size, NFX_ERROR_INTERNAL, [&] {
        require(effect != nullptr, "effect is NULL");
        require(out != nullptr, "out is NULL");
        *out = new_effect(effect->file);
    });
}

void nfx_effect_destroy(nfx_effect* effect) { delete effect; }

int nfx_effect_class(const nfx_effect* effect) {
    return effect ? static_cast<int>(effect->file.effect->cls) : -1;
}

uint64_t nfx_effect_generation(const nfx_effect* effect) {
    return effect ? effect->file.lineage.generation : 0;
}

// --- systems ---------------------------------------------------------------------------------

nfx_result nfx_system_create(const nfx_effect* effect, float x, float y, float z, uint64_t seed,
                             nfx_system** out, char* err, size_t err_size) {
    if (out) *out = nullptr;
    return guard(err, err_size, NFX_ERROR_INVALID, [&] {
        require(effect != nullptr, "effect is NULL");
        require(out != nullptr, "out is NULL");
        require(std::isfinite(x) && std::isfinite(y) && std::isfinite(z), "position: not finite");
        *out = new nfx_system{fx::System(effect->file.effect, seed, fx::Vec3{x, y, z})};
    });
}

void nfx_system_destroy(nfx_system* sys) { delete sys; }

nfx_result nfx_system_set_position(nfx_system* sys, float x, float y, float z, int carry_particles) {
    if (sys == nullptr) return NFX_ERROR_ARGUMENT;
    if (!std::isfinite(x) || !std::isfinite(y) || !std::isfinite(z)) return NFX_ERROR_ARGUMENT;
    sys->system.set_position({x, y, z}, carry_particles != 0);
    return NFX_OK;
}

nfx_result nfx_system_get_position(const nfx_system* sys, float* x, float* y, float* z) {
    if (sys == nullptr || x == nullptr || y == nullptr || z == nullptr) return NFX_ERROR_ARGUMENT;
    const fx::Vec3 p = sys->system.position();
    *x = p.x;
    *y = p.y;
    *z = p.z;
    return NFX_OK;
}

nfx_result nfx_system_set_target(nfx_system* sys, float dx, float dy, float dz) {
    if (sys == nullptr) return NFX_ERROR_ARGUMENT;
    for (const float v : {dx, dy, dz})
        if (!std::isfinite(v) || std::fabs(v) > 1000.0f) return NFX_ERROR_ARGUMENT;
    sys->system.set_beam_target({dx, dy, dz});
    return NFX_OK;
}

nfx_result nfx_system_step(nfx_system* sys, float dt_seconds) {
    if (sys == nullptr) return NFX_ERROR_ARGUMENT;
    return guard(nullptr, 0, NFX_ERROR_INTERNAL, [&] { sys->system.step(dt_seconds); });
}

nfx_result nfx_system_reset(nfx_system* sys, uint64_t seed) {
    if (sys == nullptr) return NFX_ERROR_ARGUMENT;
    return guard(nullptr, 0, NFX_ERROR_INTERNAL, [&] { sys->system.restart(seed); });
}

nfx_result nfx_system_prefill(nfx_system* sys) {
    if (sys == nullptr) return NFX_ERROR_ARGUMENT;
    return guard(nullptr, 0, NFX_ERROR_INTERNAL, [&] { sys->system.prefill(); });
}

int nfx_system_class(const nfx_system* sys) {
    return sys ? static_cast<int>(sys->system.effect_class()) : -1;
}

double nfx_system_time(const nfx_system* sys) { return sys ? sys->system.time() : 0.0; }

size_t nfx_system_count(const nfx_system* sys) { return sys ? sys->system.count() : 0; }

size_t nfx_system_capacity(const nfx_system* sys) { return sys ? sys->system.capacity() : 0; }

uint64_t nfx_system_state_hash(const nfx_system* sys) { return sys ? sys->system.state_hash() : 0; }

// --- read-back -------------------------------------------------------------------------------

size_t nfx_system_particle_count(const nfx_system* sys) {
    return sys ? sys->system.element_count() : 0;
}

size_t nfx_system_particle_capacity(const nfx_system* sys) {
    return sys ? sys->system.capacity() * sys->system.elements_per_owner() : 0;
}

size_t nfx_system_read_particles(const nfx_system* sys, nfx_particle* buf, size_t capacity) {
    if (sys == nullptr) return 0;
    const fx::System& s = sys->system;
    const size_t n = s.element_count();
    if (buf == nullptr || capacity == 0) return n;
    const fx::ElementView v = s.elements();
    const fx::Vec3 p = s.position();
    const size_t m = std::min(n, capacity);
    for (size_t i = 0; i < m; ++i)
        buf[i] = make_point(p + fx::Vec3{v.px[i], v.py[i], v.pz[i]}, v.r[i], v.g[i], v.b[i],
                            v.size[i], v.alpha[i]);
    return m;
}

size_t nfx_system_read_beam_points(const nfx_system* sys, size_t segments_per_beam,
                                   nfx_particle* buf, size_t capacity) {
    if (sys == nullptr || sys->system.class_info().geometry != fx::Geometry::Curves) return 0;
    const fx::System& s = sys->system;
    const size_t segments = std::clamp<size_t>(segments_per_beam, 1, 4096);
    const size_t per_beam = segments + 1;
    const size_t beams = s.count();
    if (buf == nullptr || capacity == 0) return beams * per_beam;
    const fx::Vec3 origin = s.position();
    const size_t fit = std::min(beams, capacity / per_beam);
    size_t written = 0;
    for (size_t beam = 0; beam < fit; ++beam) {
        for (size_t i = 0; i < per_beam; ++i) {
            const fx::BeamSample b = s.beam_sample(beam, static_cast<float>(i) / static_cast<float>(segments));
            buf[written++] = make_point(origin + b.position, b.r, b.g, b.b, b.size, b.alpha);
        }
    }
    return written;
}

size_t nfx_system_read_plane_corners(const nfx_system* sys, nfx_particle* buf, size_t capacity) {
    if (sys == nullptr || sys->system.class_info().geometry != fx::Geometry::Quads) return 0;
    const fx::System& s = sys->system;
    const size_t n = s.count() * 4;
    if (buf == nullptr || capacity == 0) return n;
    // Corners are the elements, quad after quad, in corner order: read_particles, whole quads.
    return nfx_system_read_particles(sys, buf, std::min(n, capacity / 4 * 4));
}

size_t nfx_system_read_trail_points(const nfx_system* sys, nfx_particle* buf, size_t capacity) {
    if (sys == nullptr || !sys->system.class_info().trails) return 0;
    const fx::System& s = sys->system;
    const size_t particles = s.count();
    if (buf == nullptr || capacity == 0) {
        size_t total = 0;
        for (size_t i = 0; i < particles; ++i) total += s.trail_count(i);
        return total;
    }
    const fx::Vec3 origin = s.position();
    size_t written = 0;
    for (size_t i = 0; i < particles; ++i) {
        const size_t len = s.trail_count(i);
        if (written + len > capacity) break;  // whole trails only
        for (size_t k = 0; k < len; ++k) {
            const fx::TrailPoint t = s.trail_point(i, k);
            buf[written++] = make_point(origin + t.position, t.r, t.g, t.b, t.size, t.alpha);
        }
    }
    return written;
}

size_t nfx_system_read_trail_lengths(const nfx_system* sys, uint32_t* buf, size_t capacity) {
    if (sys == nullptr || !sys->system.class_info().trails) return 0;
    const fx::System& s = sys->system;
    const size_t particles = s.count();
    if (buf == nullptr || capacity == 0) return particles;
    const size_t m = std::min(particles, capacity);
    for (size_t i = 0; i < m; ++i) buf[i] = static_cast<uint32_t>(s.trail_count(i));
    return m;
}

}  // extern "C"
