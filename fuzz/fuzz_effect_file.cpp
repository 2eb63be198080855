// libFuzzer target: the effect-file loader must refuse any byte sequence with EffectFileError,
// never crash, hang or allocate without bound. What it accepts must be a runnable effect whose
// genome compiles, and must round-trip: text -> effect -> text -> effect gives the same text.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>
#include <string_view>

#include "fx/effect.h"
#include "io/effect_file.h"
#include "net/program.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    const std::string_view text(reinterpret_cast<const char*>(data), size);
    neatfx::evo::EffectAsset f;
    try {
        f = neatfx::io::effect_from_text(text);
    } catch (const neatfx::io::EffectFileError&) {
        return 0;
    }
    if (!neatfx::fx::check_effect(f.effect.get()).empty()) std::abort();  // accepted but not runnable
    (void)neatfx::net::compile(f.effect->genome, neatfx::fx::effect_layout(f.effect.get()).io_names());
    const std::string once = neatfx::io::effect_to_text(f);
    const std::string twice = neatfx::io::effect_to_text(neatfx::io::effect_from_text(once));
    if (once != twice) std::abort();  // the round trip must be exact
    return 0;
}
