// Publishing tokens: 32 random bytes from OpenSSL's RAND_bytes written as 64 hex digits. The
// store keeps only a token's SHA-256 and finds it by the hash's first bytes, then compares the
// whole hash in constant time (CRYPTO_memcmp), so timing tells nothing about a stored token.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

namespace neatfx::gallery {

inline constexpr size_t kTokenHashBytes = 32;   ///< SHA-256
inline constexpr size_t kTokenLookupBytes = 8;  ///< the indexed prefix of a stored hash
inline constexpr size_t kMaxTokenBytes = 256;   ///< longer presented tokens are refused unhashed

/// A fresh token (64 lower-case hex digits). Throws StoreError (Storage) if the OS has no
/// randomness to give.
std::string new_token();
/// SHA-256 of the token's bytes (kTokenHashBytes raw bytes).
std::string token_hash(std::string_view token);
/// a == b in time that depends only on the lengths.
bool hashes_equal(std::string_view a, std::string_view b);
/// 64 random bits from the OS (RAND_bytes): the seed of a store's id generator.
uint64_t os_random_u64();

}  // namespace neatfx::gallery
