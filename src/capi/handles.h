// What the C API's files share (not installed): the handles behind include/neatfx/neatfx.h and
// guard(), which turns every exception into a result code and a message for the caller's buffer.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstring>
#include <exception>
#include <new>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>

#include "neatfx/neatfx.h"
#include "evo/asset.h"
#include "evo/breed.h"
#include "fx/system.h"
#include "io/effect_file.h"

struct nfx_effect {
    neatfx::evo::EffectAsset file;
};

struct nfx_system {
    neatfx::fx::System system;
};

namespace neatfx::capi {

/// Copies `msg` into the caller's buffer (truncated, always NUL-terminated); nothing if none.
inline void write_err(char* err, size_t err_size, std::string_view msg) noexcept {
    if (err == nullptr || err_size == 0) return;
    const size_t n = std::min(msg.size(), err_size - 1);
    std::memcpy(err, msg.data(), n);
    err[n] = '\0';
}

/// A failure with its code, thrown inside the library and turned into a result by guard().
struct Failure {
    nfx_result code;
    std::string message;
};

[[noreturn]] inline void fail(nfx_result code, std::string message) { throw Failure{code, std::move(message)}; }

/// Runs `body` (which returns nothing and reports failures by throwing), mapping every exception
/// to a result code and message. io::EffectFileError maps to `file_error` (parse or I/O).
template <class F>
nfx_result guard(char* err, size_t err_size, nfx_result file_error, F&& body) noexcept {
    try {
        body();
        write_err(err, err_size, "");
        return NFX_OK;
    } catch (const Failure& f) {
        write_err(err, err_size, f.message);
        return f.code;
    } catch (const io::EffectFileError& e) {
        write_err(err, err_size, e.what());
        return file_error;
    } catch (const std::bad_alloc&) {
        write_err(err, err_size, "out of memory");
        return NFX_ERROR_OUT_OF_MEMORY;
    } catch (const std::invalid_argument& e) {
        write_err(err, err_size, e.what());
        return NFX_ERROR_INVALID;
    } catch (const std::exception& e) {
        write_err(err, err_size, std::string("internal error: ") + e.what());
        return NFX_ERROR_INTERNAL;
    } catch (...) {
        write_err(err, err_size, "internal error: unknown exception");
        return NFX_ERROR_INTERNAL;
    }
}

inline void require(bool ok, const char* what) {
    if (!ok) fail(NFX_ERROR_ARGUMENT, what);
}

/// `cls` as an effect class, or NFX_ERROR_ARGUMENT naming it.
inline fx::EffectClass class_or_fail(int cls) {
    if (cls < 0 || cls >= fx::kEffectClassCount)
        fail(NFX_ERROR_ARGUMENT, "unknown class " + std::to_string(cls) + " (0..3: generic, beam, plane, trail)");
    return static_cast<fx::EffectClass>(cls);
}

/// `strength` checked as nfx_effect_mutate and nfx_effect_offspring check it (finite, in
/// [0, evo::kMaxStrength]).
inline double strength_or_fail(float strength) {
    if (!std::isfinite(strength) || strength < 0.0f || strength > evo::kMaxStrength)
        fail(NFX_ERROR_ARGUMENT, "strength: must be finite and in [0, 100], got " + std::to_string(strength));
    return strength;
}

inline nfx_effect* new_effect(evo::EffectAsset file) { return new nfx_effect{std::move(file)}; }

}  // namespace neatfx::capi
