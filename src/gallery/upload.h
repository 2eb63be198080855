// The upload path: what the server does with a POST /api/effects body before and while storing
// it. The body must pass the strict effect loader (io::effect_from_text) and the title and the
// parents the store's checks; only then is it published, byte for byte. The fuzz target
// fuzz/fuzz_upload.cpp drives this function.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "gallery/record.h"
#include "gallery/repository.h"

namespace neatfx::gallery {

inline constexpr size_t kMaxUploadBytes = 1u << 20;  ///< bytes of an uploaded file (413 above)

struct Upload {
    std::string_view body;             ///< the .neatfx file as sent
    std::string_view title;
    std::vector<std::string> parents;  ///< as given (checked here)
    std::string author;                ///< the publishing user (from the token)
    int64_t created = 0;               ///< seconds since 1970-01-01 UTC
};

struct UploadResult {
    std::optional<EffectRecord> record;     ///< set when stored
    ErrorKind kind = ErrorKind::BadInput;  ///< why not, when not stored
    bool too_large = false;                 ///< the body is over kMaxUploadBytes (413)
    std::string error;                      ///< the reason, for the answer's "error"
};

/// Checks and stores `upload`; never throws for bad input (every refusal is in the result,
/// with nothing stored).
UploadResult upload_effect(Repository& store, const Upload& upload);

}  // namespace neatfx::gallery
