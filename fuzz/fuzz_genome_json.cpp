// libFuzzer target: the genome JSON loader must refuse any byte sequence with GenomeJsonError or
// a JSON parse error, never crash, hang or allocate without bound; what it accepts must compile.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include <nlohmann/json.hpp>

#include "io/genome_json.h"
#include "net/program.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    const std::string_view text(reinterpret_cast<const char*>(data), size);
    const nlohmann::json j = nlohmann::json::parse(text, nullptr, /*allow_exceptions=*/false);
    if (j.is_discarded()) return 0;
    try {
        const auto genome = neatfx::io::genome_from_json(j, "genome", /*feed_forward=*/false);
        (void)neatfx::net::compile(genome);
    } catch (const neatfx::io::GenomeJsonError&) {
    }
    return 0;
}
