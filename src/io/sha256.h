#pragma once
/// @file sha256.h
/// SHA-256 (FIPS 180-4) of a byte string, as 64 lowercase hex digits: ties a certificate to the
/// exact bytes of the floor plan it proves.
#include <string>
#include <string_view>

namespace guardspeed {

std::string sha256_hex(std::string_view bytes);

}  // namespace guardspeed
