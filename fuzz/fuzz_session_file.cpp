// libFuzzer target: the session-file loader must refuse any byte sequence with SessionFileError,
// never crash, hang or allocate without bound. What it accepts must round-trip exactly (text ->
// session -> text gives the same text), must survive the editor's actions, and the autosave's
// SessionTextCache must give the same bytes as session_to_text all along.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>
#include <string_view>

#include "fx/effect.h"
#include "iec/session.h"
#include "iec/session_file.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    using namespace neatfx::iec;
    const std::string_view text(reinterpret_cast<const char*>(data), size);
    std::string once;
    try {
        once = session_to_text(session_from_text(text));
    } catch (const SessionFileError&) {
        return 0;
    }
    Session s = session_from_text(once);
    if (session_to_text(s) != once) std::abort();  // the round trip must be exact
    // The autosave's incremental text is the whole text, byte for byte, as the session changes.
    SessionTextCache cache;
    if (cache.text(s) != once) std::abort();
    // Accepted sessions stay valid under every action.
    s.select(0);
    s.toggle_select(8);
    (void)s.new_generation();
    if (cache.text(s) != session_to_text(s)) std::abort();
    (void)s.undo();
    (void)s.redo();
    (void)s.go_to(0);
    (void)s.reset();
    if (cache.text(s) != session_to_text(s)) std::abort();
    for (const auto& c : s.candidates())
        if (!neatfx::fx::check_effect(c.effect.get()).empty()) std::abort();
    std::string err;
    if (!Session::restored(s.state(), &err)) std::abort();
    return 0;
}
