// The C API's breeder (nfx_breeder_*, include/neatfx/neatfx.h): a breeding session like the
// editor's, over the evo functions iec::Session uses (editor_reset to start; for each answer
// the designer model's listen_to and editor_generation), its generator drawn as the session's.
#include <algorithm>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "capi/handles.h"
#include "evo/designer_model.h"
#include "evo/variation.h"
#include "fx/settings.h"
#include "neat/random.h"

using namespace neatfx;

inline constexpr size_t kBreederCandidates = 9;  // a 3x3 gallery, as the editor's (iec::kCandidates)

struct nfx_breeder {
    Rng rng;                            // one draw per reset or generation, as iec::Session's
    std::vector<nfx_effect> shown;      // the nine on show
    std::vector<evo::Gallery> history;  // the last evo::kModelHistory answers, oldest first
};

namespace {

using capi::class_or_fail;
using capi::fail;
using capi::guard;
using capi::require;
using capi::strength_or_fail;

/// `count` indices into the nine at `at` (named `what`), each in range and not twice.
std::vector<size_t> indices_or_fail(const size_t* at, size_t count, const char* what) {
    if (count > 0 && at == nullptr) fail(NFX_ERROR_ARGUMENT, std::string(what) + " is NULL");
    if (count > kBreederCandidates)
        fail(NFX_ERROR_ARGUMENT, std::string(what) + "_count: at most " + std::to_string(kBreederCandidates) +
                                     ", got " + std::to_string(count));
    std::vector<size_t> out(at, at + count);
    for (size_t k = 0; k < out.size(); ++k) {
        const std::string name = std::string(what) + "[" + std::to_string(k) + "]";
        if (out[k] >= kBreederCandidates)
            fail(NFX_ERROR_ARGUMENT, name + ": no candidate " + std::to_string(out[k]) + " (0..8)");
        if (std::find(out.begin(), out.begin() + static_cast<std::ptrdiff_t>(k), out[k]) != out.begin() + static_cast<std::ptrdiff_t>(k))
            fail(NFX_ERROR_ARGUMENT, name + ": candidate " + std::to_string(out[k]) + " given twice");
    }
    return out;
}

}  // namespace

extern "C" {

nfx_result nfx_breeder_create(int cls, uint64_t seed, nfx_breeder** out, char* err, size_t err_size) {
    if (out) *out = nullptr;
    return guard(err, err_size, NFX_ERROR_INTERNAL, [&] {
        require(out != nullptr, "out is NULL");
        const fx::EffectClass c = class_or_fail(cls);
        auto b = std::make_unique<nfx_breeder>();
        b->rng.reseed(seed);
        for (evo::EffectAsset& e :
             evo::editor_reset(c, fx::default_settings(c), evo::BreedSettings{}, kBreederCandidates, b->rng.next()))
            b->shown.push_back(nfx_effect{std::move(e)});
        *out = b.release();
    });
}

void nfx_breeder_destroy(nfx_breeder* b) { delete b; }

size_t nfx_breeder_count(const nfx_breeder* b) { return b ? b->shown.size() : 0; }

const nfx_effect* nfx_breeder_candidate(const nfx_breeder* b, size_t index) {
    return b && index < b->shown.size() ? &b->shown[index] : nullptr;
}

nfx_result nfx_breeder_choose(nfx_breeder* b, const size_t* picked, size_t picked_count, const size_t* rejected,
                              size_t rejected_count, float strength, char* err, size_t err_size) {
    return guard(err, err_size, NFX_ERROR_INVALID, [&] {
        require(b != nullptr, "breeder is NULL");
        if (picked_count == 0) fail(NFX_ERROR_ARGUMENT, "picked_count: pick at least one candidate");
        const std::vector<size_t> picks = indices_or_fail(picked, picked_count, "picked");
        const std::vector<size_t> rejects = indices_or_fail(rejected, rejected_count, "rejected");
        for (size_t r : rejects)
            if (std::find(picks.begin(), picks.end(), r) != picks.end())
                fail(NFX_ERROR_ARGUMENT, "rejected: candidate " + std::to_string(r) + " is also picked");
        evo::BreedSettings breed;  // the editor's defaults, as a new session's
        breed.strength = strength_or_fail(strength);
        // Everything on copies: a failure leaves the breeder as it was.
        std::vector<evo::Gallery> history = b->history;
        evo::Gallery& now = history.emplace_back();
        for (const nfx_effect& e : b->shown) now.shown.push_back(evo::describe(e.file.effect));
        now.picked = picks;
        now.rejected = rejects;
        if (history.size() > evo::kModelHistory) history.erase(history.begin());
        const evo::Listening listening = evo::listen_to(history);
        std::vector<evo::EffectAsset> parents;
        for (size_t p : picks) parents.push_back(b->shown[p].file);
        Rng rng = b->rng;
        std::vector<evo::EffectAsset> nine = evo::editor_generation(parents, kBreederCandidates, true, breed,
                                                                    evo::Steer::AsSet, rng.next(), nullptr, &listening);
        std::vector<nfx_effect> shown;
        for (evo::EffectAsset& e : nine) shown.push_back(nfx_effect{std::move(e)});
        b->shown = std::move(shown);
        b->history = std::move(history);
        b->rng = rng;
    });
}

}  // extern "C"
