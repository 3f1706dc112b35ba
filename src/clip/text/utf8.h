#pragma once
// Minimal UTF-8 <-> code point conversion for the tokenizer's text
// cleaning. Invalid input is an ig::Error (Python would never have had
// such a str).
#include <cstdint>
#include <string>
#include <vector>

namespace ig::clip {

std::vector<char32_t> utf8_decode(const std::string& s);
std::string utf8_encode(const std::vector<char32_t>& cps);
void utf8_append(std::string& out, char32_t cp);

}  // namespace ig::clip
