#include <catch2/catch.hpp>

#include <string>

#include "duet/base/sha256.h"
#include "duet/base/version.h"

TEST_CASE("SHA-256 of the FIPS 180-4 example messages", "[base]") {
  // FIPS 180-4 / NIST example values: "abc", the empty message, the two-block
  // 448-bit message, and a million 'a's.
  CHECK(duet::sha256Hex("abc") == "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
  CHECK(duet::sha256Hex("") == "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
  CHECK(duet::sha256Hex("abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq") ==
        "248d6a61d20638b8e5c026930c3e6039a33ce45964ff2167f6ecedd419db06c1");
  CHECK(duet::sha256Hex(std::string(1000000, 'a')) ==
        "cdc76e5c9914fb9281a1c7e284d73e67f1809a48a497200e046d39ccc7112cd0");
  // Lengths around the padding boundary (55, 56, 63, 64 bytes) differ from each other.
  CHECK(duet::sha256Hex(std::string(55, 'x')) != duet::sha256Hex(std::string(56, 'x')));
  CHECK(duet::sha256Hex(std::string(63, 'x')) != duet::sha256Hex(std::string(64, 'x')));
}

TEST_CASE("the version line names the release and the build", "[base]") {
  const std::string line = duet::versionLine();
  CHECK(line.rfind(std::string("duet ") + duet::version(), 0) == 0);
  CHECK(line.find(duet::buildDescription()) != std::string::npos);
  CHECK(std::string(duet::buildDescription()).size() > 0);
}
