#pragma once
// Token authentication without the token crossing the network: the server
// sends a random nonce, the client answers HMAC-SHA256(token, label||nonce),
// the server compares in constant time (OpenSSL libcrypto).

#include <array>
#include <cstdint>
#include <span>
#include <string_view>

#include "protocol/limits.h"

namespace paprsek::auth {

using Digest = std::array<uint8_t, 32>;
using Nonce = std::array<uint8_t, proto::kNonceSize>;

Digest hmacSha256(std::span<const uint8_t> key, std::span<const uint8_t> data);

/// The client's answer to a challenge (docs/PROTOCOL.md, "Authentication").
Digest authProof(std::string_view token, std::span<const uint8_t, proto::kNonceSize> nonce);

/// Equal sizes and bytes; time independent of where they differ.
bool constantTimeEqual(std::span<const uint8_t> a, std::span<const uint8_t> b);

/// Cryptographically random bytes; throws std::runtime_error on failure.
Nonce randomNonce();

}  // namespace paprsek::auth
