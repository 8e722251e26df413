#include "auth/hmac.h"

#include <gtest/gtest.h>

#include <string>

namespace paprsek::auth {
namespace {

std::string hex(const Digest& d) {
  static const char* digits = "0123456789abcdef";
  std::string s;
  for (uint8_t b : d) s += {digits[b >> 4], digits[b & 15]};
  return s;
}

std::span<const uint8_t> bytes(const std::string& s) {
  return {reinterpret_cast<const uint8_t*>(s.data()), s.size()};
}

TEST(Hmac, Rfc4231TestCase2) {
  EXPECT_EQ(hex(hmacSha256(bytes("Jefe"), bytes("what do ya want for nothing?"))),
            "5bdcc146bf60754e6a042426089575c75a003f089d2739839dec58b964ec3843");
}

TEST(Hmac, Rfc4231TestCase1) {
  std::string key(20, '\x0b');
  EXPECT_EQ(hex(hmacSha256(bytes(key), bytes("Hi There"))),
            "b0344c61d8db38535ca8afceaf0bf12b881dc200c9833da726e9376c2e32cff7");
}

TEST(Hmac, ProofDependsOnTokenAndNonce) {
  Nonce a{}, b{};
  b[0] = 1;
  EXPECT_EQ(authProof("secret", a), authProof("secret", a));
  EXPECT_NE(authProof("secret", a), authProof("Secret", a));
  EXPECT_NE(authProof("secret", a), authProof("secret", b));
}

TEST(Hmac, ConstantTimeEqual) {
  Digest x{}, y{};
  EXPECT_TRUE(constantTimeEqual(x, y));
  y[31] = 1;
  EXPECT_FALSE(constantTimeEqual(x, y));
  EXPECT_FALSE(constantTimeEqual(std::span(x).first(16), y));
}

TEST(Hmac, NoncesDiffer) { EXPECT_NE(randomNonce(), randomNonce()); }

}  // namespace
}  // namespace paprsek::auth
