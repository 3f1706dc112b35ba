#pragma once
// CLIP's text cleaning before BPE (OpenAI clip/simple_tokenizer.py):
//   whitespace_clean(basic_clean(text)).lower()
// basic_clean = ftfy.fix_text, html.unescape twice, strip;
// whitespace_clean = collapse \s+ to one space, strip.
// html.unescape, str.lower and \s follow CPython exactly (tables generated
// from CPython, unicode_tables.cpp). ftfy.fix_text is NOT replicated: it
// only matters for mojibake, curly quotes, full-width forms, ligatures and
// NFD text (docs/clip.md lists the cases; none of our concept texts).
#include <string>

namespace ig::clip {

std::string html_unescape(const std::string& text);      // Python's html.unescape
std::string whitespace_clean(const std::string& text);   // \s+ -> " ", strip
std::string python_lower(const std::string& text);       // Python's str.lower
std::string clean_text(const std::string& text);         // the whole chain

}  // namespace ig::clip
