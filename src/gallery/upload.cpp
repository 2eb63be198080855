// The upload path (upload.h): size cap, strict loader, then one publish.
#include "gallery/upload.h"

#include "fx/settings.h"
#include "io/effect_file.h"

namespace neatfx::gallery {

UploadResult upload_effect(Repository& store, const Upload& upload) {
    UploadResult result;
    if (upload.body.size() > kMaxUploadBytes) {
        result.too_large = true;
        result.error = "the file is " + std::to_string(upload.body.size()) + " bytes; at most " +
                       std::to_string(kMaxUploadBytes) + " may be published";
        return result;
    }
    if (const std::string bad = title_problem(upload.title); !bad.empty()) {
        result.error = bad;
        return result;
    }
    Publication p;
    try {
        const evo::EffectAsset asset = io::effect_from_text(upload.body);
        p.effect_class = std::string(fx::class_name(asset.effect->cls));
    } catch (const io::EffectFileError& e) {
        result.error = std::string("not a valid effect file: ") + e.what();
        return result;
    }
    p.file = std::string(upload.body);
    p.title = std::string(upload.title);
    p.author = upload.author;
    p.parents = upload.parents;
    p.created = upload.created;
    try {
        result.record = store.publish(p);
    } catch (const StoreError& e) {
        result.kind = e.kind;
        result.error = e.what();
    }
    return result;
}

}  // namespace neatfx::gallery
