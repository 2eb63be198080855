// Lineage ids (evo/asset.h).
#include "evo/asset.h"

#include <cstdio>

namespace neatfx::evo {

std::string new_effect_id(Rng& rng) {
    char buf[17];
    std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(rng.next()));
    return buf;
}

bool valid_effect_id(const std::string& id) {
    if (id.size() > kMaxIdBytes) return false;
    for (const char c : id) {
        const bool ok = (c >= '0' && c <= '9') || (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') ||
                        c == '-' || c == '_' || c == '.';
        if (!ok) return false;
    }
    return true;
}

}  // namespace neatfx::evo
