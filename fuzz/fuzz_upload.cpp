// libFuzzer target: the gallery's upload path (gallery::upload_effect) on an in-memory SQLite
// store. The input is [flags][title length][title][body]: flags bit 0 names a stored effect as
// parent, bit 1 a parent made of the next 16 bytes. A refusal must store nothing; an accepted
// upload must read back byte for byte, with the parents and title as given.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <memory>
#include <string>
#include <string_view>

#include "evo/asset.h"
#include "fx/effect.h"
#include "gallery/repository.h"
#include "gallery/upload.h"
#include "io/effect_file.h"

namespace {

struct Store {
    Store() : repo(neatfx::gallery::open_repository("sqlite::memory:", 1)) {
        repo->add_user("fuzz");
        neatfx::gallery::Publication p;
        p.file = neatfx::io::effect_to_text(neatfx::evo::EffectAsset{});
        p.title = "seed";
        p.author = "fuzz";
        p.effect_class = "generic";
        seed_id = repo->publish(p).id;
    }
    std::unique_ptr<neatfx::gallery::Repository> repo;
    std::string seed_id;
};

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    static Store store;
    if (size < 2) return 0;
    const uint8_t flags = data[0];
    std::string_view rest(reinterpret_cast<const char*>(data) + 2, size - 2);
    const size_t title_len = std::min<size_t>(data[1], rest.size());
    neatfx::gallery::Upload u;
    u.title = rest.substr(0, title_len);
    rest.remove_prefix(title_len);
    if ((flags & 1) != 0) u.parents.push_back(store.seed_id);
    if ((flags & 2) != 0 && rest.size() >= 16) {
        u.parents.emplace_back(rest.substr(0, 16));
        rest.remove_prefix(16);
    }
    u.body = rest;
    u.author = "fuzz";
    u.created = 1;
    const int64_t before = store.repo->effect_count();
    const neatfx::gallery::UploadResult result = neatfx::gallery::upload_effect(*store.repo, u);
    const int64_t after = store.repo->effect_count();
    if (!result.record) {
        if (after != before || result.error.empty()) std::abort();  // a refusal stored something, or said nothing
        return 0;
    }
    if (after != before + 1) std::abort();
    if (store.repo->file(result.record->id) != std::string(u.body)) std::abort();
    const auto back = store.repo->record(result.record->id);
    if (!back || back->title != u.title || back->parents != u.parents) std::abort();
    return 0;
}
