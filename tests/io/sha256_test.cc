// SHA-256 (rrl/io/sha256.h) against the standard's examples.

#include "rrl/io/sha256.h"

#include <gtest/gtest.h>

#include <string>

#include "test_util.h"

namespace rrl::io {
namespace {

using testing::has;
using testing::refusal;

// FIPS 180-2's examples (appendix B) and the padding's edge (55 and 56 bytes: one or two
// blocks of tail).
TEST(Sha256, GivesTheStandardsDigests) {
  EXPECT_EQ(sha256_hex("abc"), "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
  EXPECT_EQ(sha256_hex(""), "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
  EXPECT_EQ(sha256_hex("abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq"),
            "248d6a61d20638b8e5c026930c3e6039a33ce45964ff2167f6ecedd419db06c1");
  EXPECT_EQ(sha256_hex(std::string(1000000, 'a')),
            "cdc76e5c9914fb9281a1c7e284d73e67f1809a48a497200e046d39ccc7112cd0");
  EXPECT_NE(sha256_hex(std::string(55, 'a')), sha256_hex(std::string(56, 'a')));
}

}  // namespace
}  // namespace rrl::io
