// nfx_breeder (src/capi/breeder.cpp): through the public header and libneatfx.so, compared with
// iec::Session (linked from the tree: the editor's session) for the same seed and answers, and
// refusing bad arguments without changing anything.
#include <gtest/gtest.h>

#include <neatfx/neatfx.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <memory>
#include <string>
#include <vector>

#include "capi_test_util.h"
#include "iec/session.h"
#include "io/effect_file.h"

namespace {

using namespace neatfx;

struct BreederDeleter {
    void operator()(nfx_breeder* b) const { nfx_breeder_destroy(b); }
};
using Breeder = std::unique_ptr<nfx_breeder, BreederDeleter>;

Breeder make_breeder(int cls, uint64_t seed) {
    nfx_breeder* b = nullptr;
    char err[256] = "unset";
    EXPECT_EQ(nfx_breeder_create(cls, seed, &b, err, sizeof err), NFX_OK) << err;
    EXPECT_STREQ(err, "");
    return Breeder(b);
}

std::vector<std::string> shown(const nfx_breeder* b) {
    std::vector<std::string> out;
    for (size_t i = 0; i < nfx_breeder_count(b); ++i) out.push_back(to_text(nfx_breeder_candidate(b, i)));
    return out;
}

std::vector<std::string> shown(const iec::Session& s) {
    std::vector<std::string> out;
    for (const evo::EffectAsset& c : s.candidates()) out.push_back(io::effect_to_text(c));
    return out;
}

/// One answer: picks best first, rejections, the strength.
struct Answer {
    std::vector<size_t> picked, rejected;
    float strength = 1.0f;
};

/// The answer given to the session as the editor gives it: rejections clicked, picks selected in
/// order, the strength set, then a new generation.
void answer(iec::Session& s, const Answer& a) {
    s.clear_selection();
    for (size_t r : a.rejected) ASSERT_EQ(s.toggle_reject(static_cast<int>(r)), "");
    for (size_t p : a.picked) ASSERT_EQ(s.select(static_cast<int>(p), true), "");
    iec::EvolutionSettings e = s.evolution();
    e.strength = a.strength;
    ASSERT_EQ(s.set_evolution(e), "");
    ASSERT_EQ(s.new_generation(), "");
}

nfx_result answer(nfx_breeder* b, const Answer& a, std::string* err = nullptr) {
    char buf[256] = "unset";
    const nfx_result rc = nfx_breeder_choose(b, a.picked.data(), a.picked.size(), a.rejected.data(),
                                             a.rejected.size(), a.strength, buf, sizeof buf);
    if (err) *err = buf;
    return rc;
}

TEST(Breeder, ShowsTheSessionsNineForTheSameSeedAndAnswers) {
    // Five answers, so the designer model has several galleries (and the last ones are checked
    // against the model's predictions): one pick, ranked picks with rejections, another strength.
    const std::vector<Answer> answers = {
        {{4}, {}, 1.0f}, {{2, 5}, {7, 1}, 1.0f}, {{0}, {3, 6, 8}, 0.5f}, {{3, 0, 8}, {1}, 2.0f}, {{6}, {2, 4}, 1.0f}};
    for (const int cls : {NFX_CLASS_GENERIC, NFX_CLASS_TRAIL}) {
        SCOPED_TRACE(cls);
        Breeder b = make_breeder(cls, 17);
        iec::Session s(17, static_cast<fx::EffectClass>(cls));
        ASSERT_EQ(nfx_breeder_count(b.get()), 9u);
        EXPECT_EQ(shown(b.get()), shown(s)) << "the reset";
        for (size_t k = 0; k < answers.size(); ++k) {
            const std::vector<std::string> before = shown(b.get());
            std::string err;
            ASSERT_EQ(answer(b.get(), answers[k], &err), NFX_OK) << err;
            EXPECT_EQ(err, "");
            answer(s, answers[k]);
            const std::vector<std::string> now = shown(b.get());
            ASSERT_EQ(now.size(), 9u);
            EXPECT_EQ(now, shown(s)) << "after answer " << k;
            EXPECT_EQ(now[0], before[answers[k].picked[0]]) << "the first pick, unchanged, in slot 0";
        }
    }
}

/// How many of the breeder's nine name lineage id `id` among their parents.
int children_of(const nfx_breeder* b, const std::string& id) {
    int n = 0;
    for (const std::string& text : shown(b)) {
        const evo::EffectAsset e = io::effect_from_text(text);
        n += std::find(e.lineage.parents.begin(), e.lineage.parents.end(), id) != e.lineage.parents.end();
    }
    return n;
}

TEST(Breeder, EveryPickIsBredAndNothingRejected) {
    Breeder one = make_breeder(NFX_CLASS_GENERIC, 3), two = make_breeder(NFX_CLASS_GENERIC, 3);
    const std::vector<std::string> start = shown(one.get());
    std::vector<std::string> id;
    for (const std::string& text : start) id.push_back(io::effect_from_text(text).lineage.id);
    ASSERT_EQ(answer(one.get(), {{1}, {5, 7}, 1.0f}), NFX_OK);
    ASSERT_EQ(answer(two.get(), {{1, 5}, {7}, 1.0f}), NFX_OK);
    EXPECT_TRUE(shown(one.get()) != shown(two.get())) << "a second pick is heard";
    EXPECT_GT(children_of(two.get(), id[5]), 0) << "the second pick is a parent too";
    EXPECT_EQ(children_of(one.get(), id[5]), 0) << "rejected 5 is never bred";
    EXPECT_EQ(children_of(one.get(), id[7]), 0) << "rejected 7 is never bred";
    EXPECT_EQ(children_of(two.get(), id[7]), 0) << "rejected 7 is never bred";
}

TEST(Breeder, BadArgumentsChangeNothingAndSayWhy) {
    Breeder b = make_breeder(NFX_CLASS_BEAM, 5);
    const std::vector<std::string> before = shown(b.get());
    const struct {
        Answer a;
        const char* says;
    } bad[] = {
        {{{}, {}, 1.0f}, "at least one"},
        {{{9}, {}, 1.0f}, "no candidate 9"},
        {{{2}, {12}, 1.0f}, "no candidate 12"},
        {{{2, 4, 2}, {}, 1.0f}, "given twice"},
        {{{2}, {3, 3}, 1.0f}, "given twice"},
        {{{2, 4}, {4}, 1.0f}, "also picked"},
        {{{2}, {}, std::nanf("")}, "strength"},
        {{{2}, {}, -0.5f}, "strength"},
        {{{2}, {}, 101.0f}, "strength"},
    };
    for (const auto& x : bad) {
        std::string err;
        EXPECT_EQ(answer(b.get(), x.a, &err), NFX_ERROR_ARGUMENT) << x.says;
        EXPECT_NE(err.find(x.says), std::string::npos) << err;
        EXPECT_EQ(shown(b.get()), before) << x.says;
    }
    char err[256] = "unset";
    const size_t one = 1;
    EXPECT_EQ(nfx_breeder_choose(nullptr, &one, 1, nullptr, 0, 1.0f, err, sizeof err), NFX_ERROR_ARGUMENT);
    EXPECT_NE(std::string(err).find("NULL"), std::string::npos) << err;
    EXPECT_EQ(nfx_breeder_choose(b.get(), nullptr, 1, nullptr, 0, 1.0f, err, sizeof err), NFX_ERROR_ARGUMENT);
    EXPECT_NE(std::string(err).find("picked is NULL"), std::string::npos) << err;
    EXPECT_EQ(nfx_breeder_choose(b.get(), &one, 1, nullptr, 2, 1.0f, err, sizeof err), NFX_ERROR_ARGUMENT);
    EXPECT_NE(std::string(err).find("rejected is NULL"), std::string::npos) << err;
    EXPECT_EQ(shown(b.get()), before);
    // Nothing changed: the generator and the history too, so the next good answer is a fresh
    // breeder's.
    Breeder fresh = make_breeder(NFX_CLASS_BEAM, 5);
    ASSERT_EQ(answer(b.get(), {{2}, {4}, 1.0f}), NFX_OK);
    ASSERT_EQ(answer(fresh.get(), {{2}, {4}, 1.0f}), NFX_OK);
    EXPECT_EQ(shown(b.get()), shown(fresh.get()));
}

TEST(Breeder, CreateRefusesAnUnknownClassAndNullOut) {
    nfx_breeder* b = reinterpret_cast<nfx_breeder*>(&b);
    char err[256] = "unset";
    EXPECT_EQ(nfx_breeder_create(4, 1, &b, err, sizeof err), NFX_ERROR_ARGUMENT);
    EXPECT_EQ(b, nullptr);
    EXPECT_NE(std::string(err).find("unknown class 4"), std::string::npos) << err;
    EXPECT_EQ(nfx_breeder_create(NFX_CLASS_GENERIC, 1, nullptr, err, sizeof err), NFX_ERROR_ARGUMENT);
    EXPECT_EQ(nfx_breeder_count(nullptr), 0u);
    EXPECT_EQ(nfx_breeder_candidate(nullptr, 0), nullptr);
    Breeder ok = make_breeder(NFX_CLASS_PLANE, 1);
    EXPECT_EQ(nfx_breeder_candidate(ok.get(), 9), nullptr);
    EXPECT_NE(nfx_breeder_candidate(ok.get(), 8), nullptr);
    nfx_breeder_destroy(nullptr);  // ignored
}

}  // namespace
