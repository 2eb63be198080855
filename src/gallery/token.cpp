// Tokens, their hashes and the constant-time comparison, on OpenSSL (token.h).
#include "gallery/token.h"

#include <array>

#include <openssl/crypto.h>
#include <openssl/evp.h>
#include <openssl/rand.h>

#include "gallery/repository.h"

namespace neatfx::gallery {

namespace {

void random_bytes(unsigned char* out, int n) {
    if (RAND_bytes(out, n) != 1) throw StoreError(ErrorKind::Storage, "no randomness from the OS (RAND_bytes failed)");
}

}  // namespace

std::string new_token() {
    std::array<unsigned char, 32> bytes{};
    random_bytes(bytes.data(), static_cast<int>(bytes.size()));
    static constexpr char kHex[] = "0123456789abcdef";
    std::string token;
    for (const unsigned char b : bytes) {
        token += kHex[b >> 4];
        token += kHex[b & 15];
    }
    return token;
}

std::string token_hash(std::string_view token) {
    std::array<unsigned char, EVP_MAX_MD_SIZE> digest{};
    unsigned int length = 0;
    if (EVP_Digest(token.data(), token.size(), digest.data(), &length, EVP_sha256(), nullptr) != 1 ||
        length != kTokenHashBytes) {
        throw StoreError(ErrorKind::Storage, "SHA-256 failed (OpenSSL)");
    }
    return std::string(reinterpret_cast<const char*>(digest.data()), length);
}

bool hashes_equal(std::string_view a, std::string_view b) {
    return a.size() == b.size() && CRYPTO_memcmp(a.data(), b.data(), a.size()) == 0;
}

uint64_t os_random_u64() {
    std::array<unsigned char, 8> bytes{};
    random_bytes(bytes.data(), static_cast<int>(bytes.size()));
    uint64_t value = 0;
    for (const unsigned char b : bytes) value = (value << 8) | b;
    return value;
}

}  // namespace neatfx::gallery
