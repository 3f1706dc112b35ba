#pragma once
// SHA-256 (OpenSSL's libcrypto) as lowercase hex: content fingerprints that
// tie files together (a demo .h5 to its .json, scores to their concept
// spec). Not a security boundary; a stable, collision-free-in-practice id.
#include <string>

namespace ig {
std::string sha256_hex(const std::string& bytes);
}  // namespace ig
