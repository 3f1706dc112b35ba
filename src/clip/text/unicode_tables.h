#pragma once
// Tables that make the tokenizer's text cleaning behave as CPython's does,
// generated from CPython's own data by scripts/gen_unicode_tables.py
// (unicode_tables.cpp says which version): html.unescape's named references, str.lower(), str.isspace().
#include <map>
#include <string>
#include <unordered_map>

namespace ig::clip {

const std::map<std::string, std::string>& html5_entities();  // name (with or without ';') -> UTF-8
const std::unordered_map<char32_t, std::u32string>& python_lower_map();  // only code points that change
bool python_isspace(char32_t c);

}  // namespace ig::clip
