#include "auth/hmac.h"

#include <openssl/crypto.h>
#include <openssl/evp.h>
#include <openssl/hmac.h>
#include <openssl/rand.h>

#include <stdexcept>
#include <vector>

namespace paprsek::auth {
namespace {

// Binds the proof to this protocol's use, so it is useless elsewhere.
constexpr std::string_view kLabel = "paprsek-auth-v1";

}  // namespace

Digest hmacSha256(std::span<const uint8_t> key, std::span<const uint8_t> data) {
  Digest out{};
  unsigned length = 0;
  static const uint8_t kEmpty = 0;
  if (!HMAC(EVP_sha256(), key.empty() ? &kEmpty : key.data(), int(key.size()),
            data.empty() ? &kEmpty : data.data(), data.size(), out.data(), &length) ||
      length != out.size())
    throw std::runtime_error("HMAC-SHA256 failed");
  return out;
}

Digest authProof(std::string_view token, std::span<const uint8_t, proto::kNonceSize> nonce) {
  std::vector<uint8_t> data(kLabel.begin(), kLabel.end());
  data.insert(data.end(), nonce.begin(), nonce.end());
  auto key = std::span(reinterpret_cast<const uint8_t*>(token.data()), token.size());
  return hmacSha256(key, data);
}

bool constantTimeEqual(std::span<const uint8_t> a, std::span<const uint8_t> b) {
  return a.size() == b.size() && CRYPTO_memcmp(a.data(), b.data(), a.size()) == 0;
}

Nonce randomNonce() {
  Nonce n{};
  if (RAND_bytes(n.data(), int(n.size())) != 1)
    throw std::runtime_error("no random bytes for the authentication nonce");
  return n;
}

}  // namespace paprsek::auth
