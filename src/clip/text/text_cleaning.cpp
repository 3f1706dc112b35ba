#include "clip/text/text_cleaning.h"

#include <cctype>

#include "clip/text/unicode_tables.h"
#include "clip/text/utf8.h"

namespace ig::clip {

namespace {

// CPython html._invalid_charrefs: C1 controls read as cp1252, as browsers do.
char32_t invalid_charref(long long num, bool& found) {
  static const char32_t cp1252[32] = {0x20AC, 0x81,   0x201A, 0x0192, 0x201E, 0x2026, 0x2020, 0x2021,
                                      0x02C6, 0x2030, 0x0160, 0x2039, 0x0152, 0x8D,   0x017D, 0x8F,
                                      0x90,   0x2018, 0x2019, 0x201C, 0x201D, 0x2022, 0x2013, 0x2014,
                                      0x02DC, 0x2122, 0x0161, 0x203A, 0x0153, 0x9D,   0x017E, 0x0178};
  found = true;
  if (num == 0x00) return 0xFFFD;
  if (num == 0x0d) return U'\r';
  if (num >= 0x80 && num <= 0x9f) return cp1252[num - 0x80];
  found = false;
  return 0;
}

// CPython html._invalid_codepoints: replaced by nothing.
bool invalid_codepoint(long long n) {
  if ((n >= 0x1 && n <= 0x8) || n == 0xb || (n >= 0xe && n <= 0x1f) || (n >= 0x7f && n <= 0x9f) ||
      (n >= 0xfdd0 && n <= 0xfdef))
    return true;
  return (n & 0xfffe) == 0xfffe && n <= 0x10ffff;
}

// One match of html's charref regex &(#[0-9]+;?|#[xX][0-9a-fA-F]+;?|[^\t\n\f <&#;]{1,32};?)
// starting at text[i] == '&'. Returns the length consumed (0: no match)
// and appends the replacement.
size_t replace_charref(const std::string& t, size_t i, std::string& out) {
  size_t j = i + 1;
  if (j < t.size() && t[j] == '#') {
    bool hex = j + 1 < t.size() && (t[j + 1] == 'x' || t[j + 1] == 'X');
    size_t k = j + (hex ? 2 : 1), start = k;
    while (k < t.size() && (hex ? std::isxdigit(static_cast<unsigned char>(t[k])) : std::isdigit(static_cast<unsigned char>(t[k]))))
      ++k;
    if (k == start) return 0;
    // Python ints are unbounded; anything past 0x10FFFF is U+FFFD anyway.
    long long num = 0;
    for (size_t d = start; d < k; ++d) {
      num = num * (hex ? 16 : 10) + (std::isdigit(static_cast<unsigned char>(t[d])) ? t[d] - '0' : (std::tolower(t[d]) - 'a' + 10));
      if (num > 0x110000) num = 0x110000;
    }
    if (k < t.size() && t[k] == ';') ++k;
    bool found;
    char32_t r = invalid_charref(num, found);
    if (found) utf8_append(out, r);
    else if ((num >= 0xD800 && num <= 0xDFFF) || num > 0x10FFFF) utf8_append(out, 0xFFFD);
    else if (!invalid_codepoint(num)) utf8_append(out, static_cast<char32_t>(num));
    return k - i;
  }
  size_t k = j;
  while (k < t.size() && k - j < 32 && t[k] != '\t' && t[k] != '\n' && t[k] != '\f' && t[k] != ' ' && t[k] != '<' &&
         t[k] != '&' && t[k] != '#' && t[k] != ';')
    ++k;
  if (k == j) return 0;
  if (k < t.size() && t[k] == ';') ++k;
  const std::string s = t.substr(j, k - j);
  const auto& table = html5_entities();
  if (auto it = table.find(s); it != table.end()) {
    out += it->second;
  } else {
    // The longest known prefix (legacy names without ';'), rest verbatim.
    bool done = false;
    for (size_t x = s.size() - 1; x > 1 && !done; --x)
      if (auto p = table.find(s.substr(0, x)); p != table.end()) {
        out += p->second + s.substr(x);
        done = true;
      }
    if (!done) out += "&" + s;
  }
  return k - i;
}

}  // namespace

std::string html_unescape(const std::string& text) {
  if (text.find('&') == std::string::npos) return text;
  std::string out;
  out.reserve(text.size());
  for (size_t i = 0; i < text.size();) {
    if (text[i] == '&') {
      if (size_t n = replace_charref(text, i, out)) {
        i += n;
        continue;
      }
    }
    out.push_back(text[i++]);
  }
  return out;
}

std::string whitespace_clean(const std::string& text) {
  std::vector<char32_t> out;
  bool pending_space = false;
  for (char32_t c : utf8_decode(text)) {
    if (python_isspace(c)) {
      pending_space = !out.empty();  // leading whitespace vanishes (strip)
      continue;
    }
    if (pending_space) out.push_back(U' ');
    pending_space = false;
    out.push_back(c);
  }
  return utf8_encode(out);  // trailing whitespace never emitted (strip)
}

std::string python_lower(const std::string& text) {
  const auto& m = python_lower_map();
  std::string out;
  out.reserve(text.size());
  for (char32_t c : utf8_decode(text)) {
    auto it = m.find(c);
    if (it == m.end()) utf8_append(out, c);
    else
      for (char32_t d : it->second) utf8_append(out, d);
  }
  return out;
}

namespace {
std::string python_strip(const std::string& text) {
  auto cps = utf8_decode(text);
  size_t a = 0, b = cps.size();
  while (a < b && python_isspace(cps[a])) ++a;
  while (b > a && python_isspace(cps[b - 1])) --b;
  return utf8_encode(std::vector<char32_t>(cps.begin() + a, cps.begin() + b));
}
}  // namespace

std::string clean_text(const std::string& text) {
  const std::string basic = python_strip(html_unescape(html_unescape(text)));
  return python_lower(whitespace_clean(basic));
}

}  // namespace ig::clip
