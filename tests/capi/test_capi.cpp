// The C API through its public header only, linked against libneatfx.so as a game links it.
#include <gtest/gtest.h>

#include <neatfx/neatfx.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <memory>
#include <set>
#include <cstdint>
#include <string>
#include <thread>
#include <vector>

#include "capi_test_util.h"

namespace {

namespace fs = std::filesystem;

struct EffectDeleter {
    void operator()(nfx_effect* e) const { nfx_effect_destroy(e); }
};
struct SystemDeleter {
    void operator()(nfx_system* s) const { nfx_system_destroy(s); }
};
using Effect = std::unique_ptr<nfx_effect, EffectDeleter>;
using System = std::unique_ptr<nfx_system, SystemDeleter>;

Effect random_effect(int cls, uint64_t seed) {
    nfx_effect* e = nullptr;
    char err[256];
    EXPECT_EQ(nfx_effect_random(cls, seed, &e, err, sizeof err), NFX_OK) << err;
    return Effect(e);
}

System make_system(const nfx_effect* e, uint64_t seed, float x = 0, float y = 0, float z = 0) {
    nfx_system* s = nullptr;
    char err[256];
    EXPECT_EQ(nfx_system_create(e, x, y, z, seed, &s, err, sizeof err), NFX_OK) << err;
    return System(s);
}

struct LoadResult {
    nfx_result rc;
    std::string err;
    Effect effect;
};

LoadResult load_text(const std::string& text) {
    char err[512] = "unset";
    nfx_effect* e = nullptr;
    const nfx_result rc = nfx_effect_load_memory(text.data(), text.size(), &e, err, sizeof err);
    return {rc, err, Effect(e)};
}

std::vector<nfx_particle> read_all(const nfx_system* s) {
    std::vector<nfx_particle> out(nfx_system_read_particles(s, nullptr, 0));
    out.resize(nfx_system_read_particles(s, out.data(), out.size()));
    return out;
}

void step_frames(nfx_system* s, int frames) {
    for (int i = 0; i < frames; ++i) ASSERT_EQ(nfx_system_step(s, 1.0f / 60.0f), NFX_OK);
}

void expect_finite(const std::vector<nfx_particle>& ps) {
    for (const nfx_particle& p : ps) {
        for (float v : {p.x, p.y, p.z, p.r, p.g, p.b, p.size, p.alpha}) ASSERT_TRUE(std::isfinite(v));
        for (float c : {p.r, p.g, p.b, p.alpha}) {
            ASSERT_GE(c, 0.0f);
            ASSERT_LE(c, 1.0f);
        }
        ASSERT_GE(p.size, 0.0f);
    }
}

bool same_bytes(const std::vector<nfx_particle>& a, const std::vector<nfx_particle>& b) {
    return a.size() == b.size() &&
           (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(nfx_particle)) == 0);
}

fs::path temp_dir() {
    const fs::path dir = fs::temp_directory_path() /
                         ("neatfx_capi_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) +
                          "_" + ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir);
    return dir;
}

}  // namespace

TEST(CApi, VersionAndResultStrings) {
    EXPECT_STREQ(nfx_version(), "0.1.0");
    EXPECT_GE(nfx_format_version(), 1);
    EXPECT_STREQ(nfx_result_string(NFX_OK), "ok");
    EXPECT_STREQ(nfx_result_string(99), "unknown result");
    for (int r = 0; r <= NFX_ERROR_INTERNAL + 1; ++r)
        EXPECT_NE(nfx_result_string(r), nullptr);
}

TEST(CApi, RandomEffectsOfEveryClass) {
    for (int cls = NFX_CLASS_GENERIC; cls <= NFX_CLASS_TRAIL; ++cls) {
        Effect e = random_effect(cls, 5);
        ASSERT_TRUE(e);
        EXPECT_EQ(nfx_effect_class(e.get()), cls);
        EXPECT_EQ(nfx_effect_generation(e.get()), 0u);
        EXPECT_EQ(to_text(e.get()), to_text(random_effect(cls, 5).get())) << "same seed, same effect";
    }
    nfx_effect* e = reinterpret_cast<nfx_effect*>(1);
    char err[128];
    EXPECT_EQ(nfx_effect_random(4, 1, &e, err, sizeof err), NFX_ERROR_ARGUMENT);
    EXPECT_EQ(e, nullptr);
    EXPECT_NE(std::string(err).find("class"), std::string::npos) << err;
    EXPECT_EQ(nfx_effect_random(-1, 1, &e, nullptr, 0), NFX_ERROR_ARGUMENT);
}

TEST(CApi, LoadFromMemoryAndFileRoundTrips) {
    Effect e = random_effect(NFX_CLASS_BEAM, 11);
    const std::string text = to_text(e.get());
    LoadResult mem = load_text(text);
    ASSERT_EQ(mem.rc, NFX_OK) << mem.err;
    EXPECT_EQ(mem.err, "") << "success clears the message";
    EXPECT_EQ(to_text(mem.effect.get()), text);

    const fs::path path = temp_dir() / "beam.neatfx";
    char err[512];
    ASSERT_EQ(nfx_effect_save_file(e.get(), path.string().c_str(), err, sizeof err), NFX_OK) << err;
    nfx_effect* loaded = nullptr;
    ASSERT_EQ(nfx_effect_load_file(path.string().c_str(), &loaded, err, sizeof err), NFX_OK) << err;
    Effect owner(loaded);
    EXPECT_EQ(to_text(loaded), text);
    EXPECT_EQ(nfx_effect_class(loaded), NFX_CLASS_BEAM);
    fs::remove_all(path.parent_path());
}

TEST(CApi, SaveMemoryBufferTooSmall) {
    Effect e = random_effect(NFX_CLASS_GENERIC, 1);
    size_t len = 0;
    ASSERT_EQ(nfx_effect_save_memory(e.get(), nullptr, 0, &len, nullptr, 0), NFX_OK);
    std::string buf(len, 'x');  // one byte short (no room for the NUL)
    char err[128];
    EXPECT_EQ(nfx_effect_save_memory(e.get(), buf.data(), buf.size(), &len, err, sizeof err),
              NFX_ERROR_ARGUMENT);
    EXPECT_EQ(buf, std::string(len, 'x')) << "nothing written";
    EXPECT_NE(std::string(err).find("too small"), std::string::npos) << err;
}

TEST(CApi, GarbageBytesAreRefusedWithAMessage) {
    const char bytes[] = "\x00\xff\xfe garbage {{{";
    const std::string garbage(bytes, sizeof bytes - 1);
    LoadResult r = load_text(garbage);
    EXPECT_EQ(r.rc, NFX_ERROR_PARSE);
    EXPECT_EQ(r.effect, nullptr);
    EXPECT_FALSE(r.err.empty());
    EXPECT_EQ(load_text("").rc, NFX_ERROR_PARSE);
    EXPECT_EQ(load_text("[1, 2, 3]").rc, NFX_ERROR_PARSE);
}

TEST(CApi, TruncatedFilesAreRefused) {
    const std::string text = to_text(random_effect(NFX_CLASS_PLANE, 3).get());
    for (size_t len : {size_t{1}, text.size() / 3, text.size() / 2, text.size() - 3}) {
        LoadResult r = load_text(text.substr(0, len));
        EXPECT_EQ(r.rc, NFX_ERROR_PARSE) << "prefix of " << len << " bytes";
        EXPECT_FALSE(r.err.empty());
    }
}

TEST(CApi, BadFieldIsNamed) {
    std::string text = to_text(random_effect(NFX_CLASS_GENERIC, 3).get());
    const std::string key = "\"max_particles\": ";
    const size_t at = text.find(key);
    ASSERT_NE(at, std::string::npos) << text;
    const size_t end = text.find_first_of(",\n", at + key.size());
    text.replace(at + key.size(), end - at - key.size(), "\"many\"");
    LoadResult r = load_text(text);
    EXPECT_EQ(r.rc, NFX_ERROR_PARSE);
    EXPECT_NE(r.err.find("max_particles"), std::string::npos) << r.err;
}

TEST(CApi, NewerFormatVersionIsRefused) {
    std::string text = to_text(random_effect(NFX_CLASS_GENERIC, 3).get());
    const std::string key = "\"version\": " + std::to_string(nfx_format_version());
    const size_t at = text.find(key);
    ASSERT_NE(at, std::string::npos) << text;
    text.replace(at, key.size(), "\"version\": 999");
    LoadResult r = load_text(text);
    EXPECT_EQ(r.rc, NFX_ERROR_VERSION) << r.err;
    EXPECT_NE(r.err.find("999"), std::string::npos) << r.err;
}

TEST(CApi, MissingFileIsAnIoErrorNamingThePath) {
    nfx_effect* e = reinterpret_cast<nfx_effect*>(1);
    char err[512];
    const std::string path = "/nonexistent/neatfx/missing.neatfx";
    EXPECT_EQ(nfx_effect_load_file(path.c_str(), &e, err, sizeof err), NFX_ERROR_IO);
    EXPECT_EQ(e, nullptr);
    EXPECT_NE(std::string(err).find(path), std::string::npos) << err;
    // A folder is not an effect file either; saving into a missing folder fails cleanly.
    EXPECT_EQ(nfx_effect_load_file("/", &e, err, sizeof err), NFX_ERROR_IO);
    Effect ok = random_effect(NFX_CLASS_GENERIC, 1);
    EXPECT_EQ(nfx_effect_save_file(ok.get(), "/nonexistent/neatfx/out.neatfx", err, sizeof err),
              NFX_ERROR_IO);
    EXPECT_FALSE(std::string(err).empty());
}

TEST(CApi, ErrorMessageIsTruncatedToTheBuffer) {
    char err[8];
    std::memset(err, 'x', sizeof err);
    nfx_effect* e = nullptr;
    EXPECT_EQ(nfx_effect_load_file("/nonexistent/long/path/to/effect.neatfx", &e, err, sizeof err),
              NFX_ERROR_IO);
    EXPECT_EQ(std::strlen(err), sizeof err - 1);
    char one[1] = {'x'};
    EXPECT_EQ(nfx_effect_load_memory("{", 1, &e, one, 1), NFX_ERROR_PARSE);
    EXPECT_EQ(one[0], '\0');
}

TEST(CApi, NullArgumentsAreRefused) {
    Effect e = random_effect(NFX_CLASS_GENERIC, 1);
    nfx_effect* out = nullptr;
    nfx_system* sys = nullptr;
    char err[128];
    EXPECT_EQ(nfx_effect_load_file(nullptr, &out, err, sizeof err), NFX_ERROR_ARGUMENT);
    EXPECT_NE(std::string(err).find("NULL"), std::string::npos) << err;
    EXPECT_EQ(nfx_effect_load_file("x", nullptr, nullptr, 0), NFX_ERROR_ARGUMENT);
    EXPECT_EQ(nfx_effect_load_memory(nullptr, 3, &out, nullptr, 0), NFX_ERROR_ARGUMENT);
    EXPECT_EQ(nfx_effect_save_file(nullptr, "x", nullptr, 0), NFX_ERROR_ARGUMENT);
    EXPECT_EQ(nfx_effect_save_file(e.get(), nullptr, nullptr, 0), NFX_ERROR_ARGUMENT);
    EXPECT_EQ(nfx_effect_save_memory(e.get(), nullptr, 0, nullptr, nullptr, 0), NFX_ERROR_ARGUMENT);
    EXPECT_EQ(nfx_effect_random(0, 1, nullptr, nullptr, 0), NFX_ERROR_ARGUMENT);
    EXPECT_EQ(nfx_effect_mutate(nullptr, 1, 1.0f, &out, nullptr, 0), NFX_ERROR_ARGUMENT);
    EXPECT_EQ(nfx_effect_mutate(e.get(), 1, 1.0f, nullptr, nullptr, 0), NFX_ERROR_ARGUMENT);
    EXPECT_EQ(nfx_effect_cross(e.get(), nullptr, 1, &out, nullptr, 0), NFX_ERROR_ARGUMENT);
    EXPECT_EQ(nfx_effect_clone(nullptr, &out, nullptr, 0), NFX_ERROR_ARGUMENT);
    EXPECT_EQ(nfx_system_create(nullptr, 0, 0, 0, 1, &sys, nullptr, 0), NFX_ERROR_ARGUMENT);
    EXPECT_EQ(nfx_system_create(e.get(), 0, 0, 0, 1, nullptr, nullptr, 0), NFX_ERROR_ARGUMENT);
    EXPECT_EQ(nfx_system_create(e.get(), NAN, 0, 0, 1, &sys, nullptr, 0), NFX_ERROR_ARGUMENT);
    EXPECT_EQ(out, nullptr);
    EXPECT_EQ(sys, nullptr);
    EXPECT_EQ(nfx_system_step(nullptr, 0.1f), NFX_ERROR_ARGUMENT);
    EXPECT_EQ(nfx_system_reset(nullptr, 1), NFX_ERROR_ARGUMENT);
    EXPECT_EQ(nfx_system_prefill(nullptr), NFX_ERROR_ARGUMENT);
    EXPECT_EQ(nfx_system_set_position(nullptr, 0, 0, 0, 0), NFX_ERROR_ARGUMENT);
    EXPECT_EQ(nfx_system_set_target(nullptr, 0, 0, 0), NFX_ERROR_ARGUMENT);
    float x;
    EXPECT_EQ(nfx_system_get_position(nullptr, &x, &x, &x), NFX_ERROR_ARGUMENT);
    EXPECT_EQ(nfx_effect_class(nullptr), -1);
    EXPECT_EQ(nfx_system_class(nullptr), -1);
    EXPECT_EQ(nfx_system_count(nullptr), 0u);
    EXPECT_EQ(nfx_system_particle_count(nullptr), 0u);
    nfx_particle p[4];
    uint32_t lengths[4];
    EXPECT_EQ(nfx_system_read_particles(nullptr, p, 4), 0u);
    EXPECT_EQ(nfx_system_read_beam_points(nullptr, 8, p, 4), 0u);
    EXPECT_EQ(nfx_system_read_plane_corners(nullptr, p, 4), 0u);
    EXPECT_EQ(nfx_system_read_trail_points(nullptr, p, 4), 0u);
    EXPECT_EQ(nfx_system_read_trail_lengths(nullptr, lengths, 4), 0u);
    nfx_effect_destroy(nullptr);
    nfx_system_destroy(nullptr);
}

TEST(CApi, StepAndReadBackWithTheSizeQueryProtocol) {
    Effect e = random_effect(NFX_CLASS_GENERIC, 21);
    System s = make_system(e.get(), 9, 1.0f, 2.0f, 3.0f);
    e.reset();  // the system does not need its effect any more
    EXPECT_EQ(nfx_system_count(s.get()), 0u);
    step_frames(s.get(), 60);
    EXPECT_NEAR(nfx_system_time(s.get()), 1.0, 1e-9);
    const size_t n = nfx_system_particle_count(s.get());
    ASSERT_GT(n, 0u);
    EXPECT_EQ(n, nfx_system_count(s.get()));
    EXPECT_LE(n, nfx_system_particle_capacity(s.get()));
    EXPECT_EQ(nfx_system_read_particles(s.get(), nullptr, 0), n);

    // Too small a buffer: at most `capacity` written, the rest untouched.
    std::vector<nfx_particle> buf(n);
    const nfx_particle sentinel{-7, -7, -7, -7, -7, -7, -7, -7};
    for (auto& p : buf) p = sentinel;
    const size_t cap = n / 2;
    EXPECT_EQ(nfx_system_read_particles(s.get(), buf.data(), cap), cap);
    for (size_t i = cap; i < n; ++i) EXPECT_EQ(std::memcmp(&buf[i], &sentinel, sizeof sentinel), 0);

    const std::vector<nfx_particle> all = read_all(s.get());
    ASSERT_EQ(all.size(), n);
    expect_finite(all);
    // World positions: around the system at (1, 2, 3), within the distance a second of flight allows.
    for (const auto& p : all) EXPECT_LT(std::hypot(p.x - 1.0f, p.y - 2.0f, p.z - 3.0f), 50.0f);
}

TEST(CApi, EveryClassReadsBackFiniteGeometry) {
    for (int cls = NFX_CLASS_GENERIC; cls <= NFX_CLASS_TRAIL; ++cls) {
        SCOPED_TRACE(cls);
        Effect e = random_effect(cls, 100 + cls);
        System s = make_system(e.get(), 3);
        step_frames(s.get(), 45);
        ASSERT_GT(nfx_system_count(s.get()), 0u);
        expect_finite(read_all(s.get()));
        const size_t owners = nfx_system_count(s.get());
        std::vector<nfx_particle> pts(4096 * 4);

        const size_t beam_n = nfx_system_read_beam_points(s.get(), 16, nullptr, 0);
        const size_t corner_n = nfx_system_read_plane_corners(s.get(), nullptr, 0);
        const size_t trail_n = nfx_system_read_trail_points(s.get(), nullptr, 0);
        EXPECT_EQ(beam_n, cls == NFX_CLASS_BEAM ? owners * 17 : 0u);
        EXPECT_EQ(corner_n, cls == NFX_CLASS_PLANE ? owners * 4 : 0u);
        EXPECT_EQ(trail_n > 0, cls == NFX_CLASS_TRAIL);
        if (cls == NFX_CLASS_BEAM) {
            pts.resize(beam_n);
            EXPECT_EQ(nfx_system_read_beam_points(s.get(), 16, pts.data(), beam_n), beam_n);
            expect_finite(pts);
            // Whole beams only: one point short of two beams writes one beam.
            EXPECT_EQ(nfx_system_read_beam_points(s.get(), 16, pts.data(), 2 * 17 - 1), 17u);
        }
        if (cls == NFX_CLASS_PLANE) {
            pts.resize(corner_n);
            EXPECT_EQ(nfx_system_read_plane_corners(s.get(), pts.data(), corner_n), corner_n);
            expect_finite(pts);
            EXPECT_EQ(nfx_system_read_plane_corners(s.get(), pts.data(), 7), 4u);
        }
        if (cls == NFX_CLASS_TRAIL) {
            pts.resize(trail_n);
            EXPECT_EQ(nfx_system_read_trail_points(s.get(), pts.data(), trail_n), trail_n);
            expect_finite(pts);
            std::vector<uint32_t> lengths(nfx_system_read_trail_lengths(s.get(), nullptr, 0));
            EXPECT_EQ(lengths.size(), owners);
            EXPECT_EQ(nfx_system_read_trail_lengths(s.get(), lengths.data(), lengths.size()), owners);
            size_t sum = 0;
            for (uint32_t l : lengths) sum += l;
            EXPECT_EQ(sum, trail_n);
            EXPECT_LE(nfx_system_read_trail_points(s.get(), pts.data(), trail_n - 1), trail_n - 1);
        }
    }
}

TEST(CApi, SameEffectAndSeedGiveIdenticalReadBacks) {
    for (int cls = NFX_CLASS_GENERIC; cls <= NFX_CLASS_TRAIL; ++cls) {
        Effect e = random_effect(cls, 7);
        System a = make_system(e.get(), 42), b = make_system(e.get(), 42), c = make_system(e.get(), 43);
        for (int f = 0; f < 90; ++f) {
            const float dt = (f % 3 + 1) / 90.0f;  // an uneven frame rate
            nfx_system_step(a.get(), dt);
            nfx_system_step(b.get(), dt);
            nfx_system_step(c.get(), dt);
        }
        EXPECT_TRUE(same_bytes(read_all(a.get()), read_all(b.get())));
        EXPECT_EQ(nfx_system_state_hash(a.get()), nfx_system_state_hash(b.get()));
        EXPECT_NE(nfx_system_state_hash(a.get()), nfx_system_state_hash(c.get())) << "seed matters";
    }
}

std::vector<nfx_particle> read_trails(const nfx_system* s) {
    std::vector<nfx_particle> out(nfx_system_read_trail_points(s, nullptr, 0));
    out.resize(nfx_system_read_trail_points(s, out.data(), out.size()));
    return out;
}

TEST(CApi, ResetReplaysTheSameAnimation) {
    for (int cls : {NFX_CLASS_GENERIC, NFX_CLASS_TRAIL}) {
        Effect e = random_effect(cls, 8);
        System s = make_system(e.get(), 5);
        step_frames(s.get(), 30);
        const auto first = read_all(s.get());
        const auto first_trails = read_trails(s.get());
        const uint64_t hash = nfx_system_state_hash(s.get());
        step_frames(s.get(), 30);
        ASSERT_EQ(nfx_system_reset(s.get(), 5), NFX_OK);
        EXPECT_EQ(nfx_system_time(s.get()), 0.0);
        EXPECT_EQ(nfx_system_count(s.get()), 0u);
        step_frames(s.get(), 30);
        EXPECT_TRUE(same_bytes(read_all(s.get()), first));
        EXPECT_TRUE(same_bytes(read_trails(s.get()), first_trails));
        // (Trail systems keep stale ring slots after a reset, which state_hash covers: compare
        // the hash for generic only.)
        if (cls == NFX_CLASS_GENERIC) {
            EXPECT_EQ(nfx_system_state_hash(s.get()), hash);
        }
        ASSERT_EQ(nfx_system_prefill(s.get()), NFX_OK);
        EXPECT_GT(nfx_system_count(s.get()), 0u);
    }
}

TEST(CApi, SetPositionMovesOrLeavesParticles) {
    Effect e = random_effect(NFX_CLASS_GENERIC, 2);
    System s = make_system(e.get(), 1);
    step_frames(s.get(), 20);
    const auto before = read_all(s.get());
    ASSERT_EQ(nfx_system_set_position(s.get(), 5.0f, 0.0f, 0.0f, 0), NFX_OK);
    const auto left = read_all(s.get());
    ASSERT_EQ(left.size(), before.size());
    for (size_t i = 0; i < left.size(); ++i) EXPECT_NEAR(left[i].x, before[i].x, 1e-4f);
    ASSERT_EQ(nfx_system_set_position(s.get(), 8.0f, 0.0f, 0.0f, 1), NFX_OK);
    const auto carried = read_all(s.get());
    for (size_t i = 0; i < carried.size(); ++i) EXPECT_NEAR(carried[i].x, before[i].x + 3.0f, 1e-4f);
    float x, y, z;
    ASSERT_EQ(nfx_system_get_position(s.get(), &x, &y, &z), NFX_OK);
    EXPECT_EQ(x, 8.0f);
    EXPECT_EQ(nfx_system_set_position(s.get(), INFINITY, 0, 0, 0), NFX_ERROR_ARGUMENT);
}

TEST(CApi, SetTargetSteersBeams) {
    Effect e = random_effect(NFX_CLASS_BEAM, 4);
    System a = make_system(e.get(), 1), b = make_system(e.get(), 1);
    ASSERT_EQ(nfx_system_set_target(b.get(), -6.0f, 2.0f, 0.0f), NFX_OK);
    step_frames(a.get(), 30);
    step_frames(b.get(), 30);
    EXPECT_NE(nfx_system_state_hash(a.get()), nfx_system_state_hash(b.get()));
    expect_finite(read_all(b.get()));
    EXPECT_EQ(nfx_system_set_target(b.get(), NAN, 0, 0), NFX_ERROR_ARGUMENT);
    EXPECT_EQ(nfx_system_set_target(b.get(), 1e6f, 0, 0), NFX_ERROR_ARGUMENT);
}

TEST(CApi, MutateAndCrossGiveEffectsThatSaveAndLoad) {
    Effect a = random_effect(NFX_CLASS_GENERIC, 1), b = random_effect(NFX_CLASS_GENERIC, 2);
    char err[512];
    nfx_effect* raw = nullptr;
    ASSERT_EQ(nfx_effect_mutate(a.get(), 77, 2.0f, &raw, err, sizeof err), NFX_OK) << err;
    Effect child(raw);
    EXPECT_EQ(nfx_effect_generation(child.get()), 1u);
    ASSERT_EQ(nfx_effect_cross(child.get(), b.get(), 78, &raw, err, sizeof err), NFX_OK) << err;
    Effect crossed(raw);
    EXPECT_EQ(nfx_effect_generation(crossed.get()), 2u);
    ASSERT_EQ(nfx_effect_clone(crossed.get(), &raw, err, sizeof err), NFX_OK) << err;
    Effect cloned(raw);
    EXPECT_EQ(to_text(cloned.get()), to_text(crossed.get()));

    const fs::path dir = temp_dir();
    for (const nfx_effect* e : {child.get(), crossed.get()}) {
        const std::string path = (dir / "child.neatfx").string();
        ASSERT_EQ(nfx_effect_save_file(e, path.c_str(), err, sizeof err), NFX_OK) << err;
        ASSERT_EQ(nfx_effect_load_file(path.c_str(), &raw, err, sizeof err), NFX_OK) << err;
        Effect loaded(raw);
        EXPECT_EQ(to_text(loaded.get()), to_text(e));
        System s = make_system(loaded.get(), 3);
        step_frames(s.get(), 30);
        expect_finite(read_all(s.get()));
    }
    fs::remove_all(dir);

    // Same seed, same child; bad strength and mismatched classes are refused.
    ASSERT_EQ(nfx_effect_mutate(a.get(), 77, 2.0f, &raw, nullptr, 0), NFX_OK);
    EXPECT_EQ(to_text(Effect(raw).get()), to_text(child.get()));
    EXPECT_EQ(nfx_effect_mutate(a.get(), 1, -1.0f, &raw, err, sizeof err), NFX_ERROR_ARGUMENT);
    EXPECT_EQ(nfx_effect_mutate(a.get(), 1, NAN, &raw, err, sizeof err), NFX_ERROR_ARGUMENT);
    EXPECT_NE(std::string(err).find("strength"), std::string::npos) << err;
    Effect beam = random_effect(NFX_CLASS_BEAM, 3);
    EXPECT_EQ(nfx_effect_cross(a.get(), beam.get(), 1, &raw, err, sizeof err), NFX_ERROR_INVALID);
    EXPECT_EQ(raw, nullptr);
    EXPECT_FALSE(std::string(err).empty());
}

TEST(CApi, SystemsOnTwoThreadsMatchSequentialRuns) {
    // Four systems (one per class) from shared effects; run them sequentially, then two threads
    // at once with two systems each, reading the same effects concurrently to create them.
    std::vector<Effect> effects;
    for (int cls = NFX_CLASS_GENERIC; cls <= NFX_CLASS_TRAIL; ++cls) effects.push_back(random_effect(cls, 60 + cls));
    auto run = [&](int cls, std::vector<uint64_t>& hashes, std::vector<nfx_particle>& last) {
        nfx_system* s = nullptr;
        if (nfx_system_create(effects[cls].get(), 0, 0, 0, 99, &s, nullptr, 0) != NFX_OK) return;
        for (int f = 0; f < 120; ++f) {
            nfx_system_step(s, 1.0f / 60.0f);
            hashes.push_back(nfx_system_state_hash(s));
        }
        last = read_all(s);
        nfx_system_destroy(s);
    };
    std::vector<uint64_t> seq_hash[4], par_hash[2][4];
    std::vector<nfx_particle> seq_last[4], par_last[2][4];
    for (int cls = 0; cls < 4; ++cls) run(cls, seq_hash[cls], seq_last[cls]);
    // Each thread runs every class, in opposite orders: the same effect is read by both at once.
    std::thread t1([&] { for (int c = 0; c < 4; ++c) run(c, par_hash[0][c], par_last[0][c]); });
    std::thread t2([&] { for (int c = 3; c >= 0; --c) run(c, par_hash[1][c], par_last[1][c]); });
    t1.join();
    t2.join();
    for (int t = 0; t < 2; ++t)
        for (int cls = 0; cls < 4; ++cls) {
            ASSERT_EQ(seq_hash[cls].size(), 120u);
            EXPECT_EQ(seq_hash[cls], par_hash[t][cls]) << "thread " << t << ", class " << cls;
            EXPECT_TRUE(same_bytes(seq_last[cls], par_last[t][cls])) << "thread " << t << ", class " << cls;
        }
}

namespace {

TEST(CApi, AGamesMutateAndCrossAreTheEditorsAndTheClis) {
    // The game's child is the CLI's child for the same parent and seed, and the CLI's is the
    // editor's (tests/iec/test_session_breeding.cpp): one operator at the editor's defaults.
    Effect parent = random_effect(NFX_CLASS_PLANE, 5), other = random_effect(NFX_CLASS_PLANE, 6);
    const fs::path dir = temp_dir();
    char err[512];
    const std::string p = (dir / "p.neatfx").string(), q = (dir / "q.neatfx").string();
    ASSERT_EQ(nfx_effect_save_file(parent.get(), p.c_str(), err, sizeof err), NFX_OK) << err;
    ASSERT_EQ(nfx_effect_save_file(other.get(), q.c_str(), err, sizeof err), NFX_OK) << err;
    auto cli = [&](const std::string& args, const std::string& out) {
        const std::string cmd = std::string(NEATFX_BINARY) + " " + args + " -o " + out + " > /dev/null";
        return std::system(cmd.c_str());
    };
    ASSERT_EQ(cli("mutate " + p + " --seed 41", (dir / "m.neatfx").string()), 0);
    ASSERT_EQ(cli("cross " + p + " " + q + " --seed 42", (dir / "c.neatfx").string()), 0);
    nfx_effect* raw = nullptr;
    ASSERT_EQ(nfx_effect_mutate(parent.get(), 41, 1.0f, &raw, err, sizeof err), NFX_OK) << err;
    Effect mutated(raw);
    ASSERT_EQ(nfx_effect_cross(parent.get(), other.get(), 42, &raw, err, sizeof err), NFX_OK) << err;
    Effect crossed(raw);
    std::ifstream m(dir / "m.neatfx"), c(dir / "c.neatfx");
    const std::string cli_mutated((std::istreambuf_iterator<char>(m)), {}), cli_crossed((std::istreambuf_iterator<char>(c)), {});
    EXPECT_EQ(to_text(mutated.get()), cli_mutated);
    EXPECT_EQ(to_text(crossed.get()), cli_crossed);
    fs::remove_all(dir);
}

std::string file_text(const fs::path& path) {
    std::ifstream in(path);
    return std::string((std::istreambuf_iterator<char>(in)), {});
}

TEST(CApi, AGamesOffspringAreTheClisAndSoTheEditors) {
    // nfx_effect_offspring is `neatfx offspring`, which is the editor's new generation
    // (tests/iec/test_session_breeding.cpp): one operator everywhere.
    Effect a = random_effect(NFX_CLASS_GENERIC, 7), b = random_effect(NFX_CLASS_GENERIC, 8);
    const fs::path dir = temp_dir();
    char err[512];
    const std::string pa = (dir / "a.neatfx").string(), pb = (dir / "b.neatfx").string();
    ASSERT_EQ(nfx_effect_save_file(a.get(), pa.c_str(), err, sizeof err), NFX_OK) << err;
    ASSERT_EQ(nfx_effect_save_file(b.get(), pb.c_str(), err, sizeof err), NFX_OK) << err;
    const std::string cmd = std::string(NEATFX_BINARY) + " offspring " + pa + " " + pb +
                            " --count 4 --seed 43 --strength 0.5 -o " + (dir / "kids").string() + " > /dev/null";
    ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
    const nfx_effect* parents[] = {a.get(), b.get()};
    nfx_effect* out[4] = {};
    ASSERT_EQ(nfx_effect_offspring(parents, 2, 4, 43, 0.5f, out, err, sizeof err), NFX_OK) << err;
    std::set<std::string> distinct;
    for (int k = 0; k < 4; ++k) {
        Effect kid(out[k]);
        ASSERT_NE(kid, nullptr);
        EXPECT_EQ(to_text(kid.get()), file_text(dir / "kids" / ("offspring_" + std::to_string(k + 1) + ".neatfx")));
        distinct.insert(to_text(kid.get()));
    }
    EXPECT_EQ(distinct.size(), 4u);
    fs::remove_all(dir);
}

TEST(CApi, SteeredOffspringAreTheClisSteeredOffspring) {
    Effect a = random_effect(NFX_CLASS_TRAIL, 9);
    const fs::path dir = temp_dir();
    char err[512];
    const std::string pa = (dir / "a.neatfx").string();
    ASSERT_EQ(nfx_effect_save_file(a.get(), pa.c_str(), err, sizeof err), NFX_OK) << err;
    const nfx_effect* parents[] = {a.get()};
    std::set<std::string> all;
    const struct {
        int steer;
        const char* name;
    } steers[] = {{NFX_STEER_AS_SET, "as-set"}, {NFX_STEER_FINE_TUNE, "fine-tune"},
                  {NFX_STEER_MORE_LIKE_THIS, "more-like-this"}, {NFX_STEER_SURPRISE_ME, "surprise-me"}};
    for (const auto& st : steers) {
        const fs::path kids = dir / st.name;
        const std::string cmd = std::string(NEATFX_BINARY) + " offspring " + pa + " --count 2 --seed 5 --steer " +
                                st.name + " -o " + kids.string() + " > /dev/null";
        ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
        nfx_effect* out[2] = {};
        ASSERT_EQ(nfx_effect_offspring_steered(parents, 1, 2, 5, 1.0f, st.steer, out, err, sizeof err), NFX_OK) << err;
        for (int k = 0; k < 2; ++k) {
            Effect kid(out[k]);
            EXPECT_EQ(to_text(kid.get()), file_text(kids / ("offspring_" + std::to_string(k + 1) + ".neatfx"))) << st.name;
            all.insert(to_text(kid.get()));
        }
        if (st.steer == NFX_STEER_AS_SET) {
            nfx_effect* plain[2] = {};
            ASSERT_EQ(nfx_effect_offspring(parents, 1, 2, 5, 1.0f, plain, err, sizeof err), NFX_OK) << err;
            for (int k = 0; k < 2; ++k) {
                Effect p(plain[k]);
                EXPECT_EQ(all.count(to_text(p.get())), 1u) << "as set is nfx_effect_offspring";
            }
        }
    }
    EXPECT_EQ(all.size(), 8u) << "each steer breeds other offspring";
    nfx_effect* out[2] = {};
    EXPECT_EQ(nfx_effect_offspring_steered(parents, 1, 2, 5, 1.0f, 4, out, err, sizeof err), NFX_ERROR_ARGUMENT);
    EXPECT_NE(std::string(err).find("unknown steer 4"), std::string::npos) << err;
    EXPECT_EQ(out[0], nullptr);
    fs::remove_all(dir);
}

TEST(CApi, ARandomEffectIsTheEditorsResetOfOneAndTheClis) {
    const fs::path dir = temp_dir();
    char err[512];
    for (int cls = NFX_CLASS_GENERIC; cls <= NFX_CLASS_TRAIL; ++cls) {
        Effect e = random_effect(cls, 31);
        nfx_effect* reset[1] = {};
        ASSERT_EQ(nfx_effect_reset_candidates(cls, 31, 1, reset, err, sizeof err), NFX_OK) << err;
        Effect r(reset[0]);
        EXPECT_EQ(to_text(e.get()), to_text(r.get())) << cls;
        static const char* const kNames[] = {"generic", "beam", "plane", "trail"};
        const std::string path = (dir / (std::string(kNames[cls]) + ".neatfx")).string();
        const std::string cmd =
            std::string(NEATFX_BINARY) + " random --class " + kNames[cls] + " --seed 31 -o " + path + " > /dev/null";
        ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
        EXPECT_EQ(to_text(e.get()), file_text(path)) << cls;
    }
    fs::remove_all(dir);
}

TEST(CApi, ResetCandidatesAreOfTheClassDeterministicAndDistinct) {
    char err[512];
    nfx_effect* first[9] = {};
    nfx_effect* again[9] = {};
    ASSERT_EQ(nfx_effect_reset_candidates(NFX_CLASS_TRAIL, 12, 9, first, err, sizeof err), NFX_OK) << err;
    ASSERT_EQ(nfx_effect_reset_candidates(NFX_CLASS_TRAIL, 12, 9, again, err, sizeof err), NFX_OK) << err;
    std::set<std::string> distinct;
    for (int k = 0; k < 9; ++k) {
        Effect x(first[k]), y(again[k]);
        EXPECT_EQ(to_text(x.get()), to_text(y.get()));
        EXPECT_NE(to_text(x.get()).find("\"class\": \"trail\""), std::string::npos);
        distinct.insert(to_text(x.get()));
    }
    EXPECT_EQ(distinct.size(), 9u);
}

TEST(CApi, OffspringAndResetRefuseBadArgumentsAndWriteNothing) {
    Effect a = random_effect(NFX_CLASS_GENERIC, 1), beam = random_effect(NFX_CLASS_BEAM, 2);
    nfx_effect* sentinel = reinterpret_cast<nfx_effect*>(uintptr_t{0x1});
    nfx_effect* out[2] = {sentinel, sentinel};
    char err[512];
    const nfx_effect* one[] = {a.get()};
    const nfx_effect* mixed[] = {a.get(), beam.get()};
    const nfx_effect* with_null[] = {a.get(), nullptr};
    EXPECT_EQ(nfx_effect_offspring(one, 1, 2, 1, NAN, out, err, sizeof err), NFX_ERROR_ARGUMENT);
    EXPECT_NE(std::string(err).find("strength"), std::string::npos) << err;
    EXPECT_EQ(nfx_effect_offspring(one, 1, 2, 1, -0.5f, out, err, sizeof err), NFX_ERROR_ARGUMENT);
    EXPECT_EQ(nfx_effect_offspring(one, 1, 0, 1, 1.0f, out, err, sizeof err), NFX_ERROR_ARGUMENT);
    EXPECT_EQ(nfx_effect_offspring(one, 1, size_t{1} << 40, 1, 1.0f, out, err, sizeof err), NFX_ERROR_ARGUMENT);
    EXPECT_EQ(nfx_effect_offspring(with_null, 2, 2, 1, 1.0f, out, err, sizeof err), NFX_ERROR_ARGUMENT);
    EXPECT_EQ(nfx_effect_offspring(nullptr, 1, 2, 1, 1.0f, out, err, sizeof err), NFX_ERROR_ARGUMENT);
    EXPECT_EQ(nfx_effect_offspring(mixed, 2, 2, 1, 1.0f, out, err, sizeof err), NFX_ERROR_INVALID);
    EXPECT_NE(std::string(err).find("class"), std::string::npos) << err;
    EXPECT_EQ(nfx_effect_reset_candidates(9, 1, 2, out, err, sizeof err), NFX_ERROR_ARGUMENT);
    EXPECT_EQ(nfx_effect_reset_candidates(NFX_CLASS_BEAM, 1, 0, out, err, sizeof err), NFX_ERROR_ARGUMENT);
    EXPECT_EQ(nfx_effect_reset_candidates(NFX_CLASS_BEAM, 1, 2, nullptr, err, sizeof err), NFX_ERROR_ARGUMENT);
    EXPECT_EQ(out[0], sentinel);
    EXPECT_EQ(out[1], sentinel);
}

}  // namespace
