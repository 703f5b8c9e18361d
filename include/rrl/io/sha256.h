#pragma once
/// \file
/// SHA-256 (FIPS 180-4), for the digests and checksums of unit files (io/unit_file.h): a study's
/// digest names it across programs and machines, a unit's checksum detects a file changed after
/// it was written. Python's hashlib computes the same (scripts/merge_units.py verifies with it).

#include <string>

namespace rrl::io {

/// The SHA-256 digest of `bytes` as 64 lowercase hexadecimal digits.
std::string sha256_hex(const std::string& bytes);

}  // namespace rrl::io
