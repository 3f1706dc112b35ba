#include "concepts/lenient_json.h"

#include <algorithm>
#include <cctype>
#include <regex>
#include <vector>

namespace ig {
namespace {

// JSON text of j; bytes that are not UTF-8 (a model's reply can hold any)
// become U+FFFD instead of nlohmann's type_error 316 escaping the parser.
template <class Json>
std::string dump_lenient(const Json& j) {
  return j.dump(-1, ' ', false, Json::error_handler_t::replace);
}

// A line that starts like a numbered member: `"Step 1":`, `'2':`, `3:`,
// `Step 4 :`. Used to find JSON whose outer braces the model left out.
bool is_key_like_line(const std::string& line) {
  // Typographic quotes are spelled out as alternatives: they are several
  // bytes in UTF-8, so they cannot go inside [...].
  static const std::regex re("^\\s*(?:\"|'|\u201C|\u2018)?\\s*(step\\s*)?\\d+\\s*(?:\"|'|\u201D|\u2019)?\\s*:",
                             std::regex::icase);
  return std::regex_search(line, re);
}

// Offset of the first key-like line in `s`, or npos.
size_t first_key_like_line(const std::string& s) {
  size_t pos = 0;
  while (pos < s.size()) {
    size_t eol = s.find('\n', pos);
    if (eol == std::string::npos) eol = s.size();
    if (is_key_like_line(s.substr(pos, eol - pos))) return pos;
    pos = eol + 1;
  }
  return std::string::npos;
}

// A model that ignored the format and wrote a numbered list ("1. ...",
// "2) ...", "**Step 3.** ...", "- 4. ...") said the same thing: the list as
// {"1": "...", ...}, or "" if there is no such list.
std::string numbered_list_as_json(const std::string& s) {
  static const std::regex item(R"(^\s*(?:[-*]\s+)?(?:\*\*)?(?:step\s*)?(\d+)\s*[.)]\s*(?:\*\*)?\s+(\S.*?)\s*$)",
                               std::regex::icase);
  nlohmann::ordered_json out = nlohmann::ordered_json::object();
  size_t pos = 0;
  while (pos < s.size()) {
    size_t eol = s.find('\n', pos);
    if (eol == std::string::npos) eol = s.size();
    const std::string line = s.substr(pos, eol - pos);
    std::smatch m;
    if (std::regex_match(line, m, item)) {
      std::string text = m[2].str();
      for (size_t b; (b = text.find("**")) != std::string::npos;) text.erase(b, 2);  // markdown bold
      out[m[1].str()] = text;
    }
    pos = eol + 1;
  }
  return out.empty() ? "" : dump_lenient(out);
}

bool looks_like_json(const std::string& s) {
  return s.find_first_of("{[") != std::string::npos || first_key_like_line(s) != std::string::npos;
}

// The contents of ``` fenced blocks, in order (an unclosed last fence runs to
// the end: the model was cut off).
std::vector<std::string> fenced_blocks(const std::string& s) {
  std::vector<std::string> blocks;
  size_t pos = 0;
  while (true) {
    size_t open = s.find("```", pos);
    if (open == std::string::npos) break;
    size_t body = s.find('\n', open + 3);  // skip the language tag (```json)
    if (body == std::string::npos) break;
    ++body;
    size_t close = s.find("```", body);
    blocks.push_back(s.substr(body, close == std::string::npos ? std::string::npos : close - body));
    if (close == std::string::npos) break;
    pos = close + 3;
  }
  return blocks;
}

std::string excerpt(const std::string& s) {
  std::string e;
  for (char c : s.substr(0, 80)) e += (c == '\n' || c == '\r' || c == '\t') ? ' ' : c;
  return s.size() > 80 ? e + "..." : e;
}

// ---- repair: a forgiving lexer, then a parser that re-emits strict JSON ----

enum class Tok { LBrace, RBrace, LBracket, RBracket, Colon, Comma, String, Number, Literal, Word, End };

struct Token {
  Tok kind;
  std::string text;             // JSON text for String/Number/Literal, raw text for Word
  bool newline_before = false;  // a line break separates it from the previous token
};

bool is_space(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\f' || c == '\v'; }

class Lexer {
 public:
  explicit Lexer(const std::string& s) : s_(s) {}

  std::vector<Token> run() {
    std::vector<Token> out;
    while (true) {
      bool nl = skip_space_and_comments();
      if (i_ >= s_.size()) break;
      Token t = next();
      t.newline_before = nl;
      out.push_back(std::move(t));
    }
    out.push_back({Tok::End, "", true});
    return out;
  }

 private:
  bool starts(const char* lit, size_t at) const { return s_.compare(at, std::char_traits<char>::length(lit), lit) == 0; }

  // Returns whether a line break was skipped.
  bool skip_space_and_comments() {
    bool nl = false;
    while (i_ < s_.size()) {
      if (is_space(s_[i_])) {
        nl |= s_[i_] == '\n';
        ++i_;
      } else if (starts("//", i_) || s_[i_] == '#') {  // JS and Python line comments
        while (i_ < s_.size() && s_[i_] != '\n') ++i_;
      } else if (starts("/*", i_)) {
        size_t e = s_.find("*/", i_ + 2);
        i_ = e == std::string::npos ? s_.size() : e + 2;
      } else {
        break;
      }
    }
    return nl;
  }

  Token next() {
    const char c = s_[i_];
    switch (c) {
      case '{': ++i_; return {Tok::LBrace, "{"};
      case '}': ++i_; return {Tok::RBrace, "}"};
      case '[': ++i_; return {Tok::LBracket, "["};
      case ']': ++i_; return {Tok::RBracket, "]"};
      case ':': ++i_; return {Tok::Colon, ":"};
      case ',': ++i_; return {Tok::Comma, ","};
      case '"': return quoted(1, "\"");
      case '\'': return quoted(1, "'");
      default: break;
    }
    if (starts("\u201C", i_)) return quoted(3, "\u201D");  // “typographic”
    if (starts("\u2018", i_)) return quoted(3, "\u2019");  // ‘typographic’
    return word();
  }

  // Where a quote may end a string: what follows is the next separator, the
  // end, or (after a line break) the next quoted item with its comma
  // missing. So "arm's" inside 'Robotic arm's gripper' does not end it, nor
  // do the inner quotes of "The "red" cube". In valid JSON every closing
  // quote is followed by a separator, so valid JSON reads as it should.
  bool closes_here(size_t after) const {
    size_t j = after;
    bool nl = false;
    while (j < s_.size() && is_space(s_[j])) nl |= s_[j++] == '\n';
    if (j >= s_.size()) return true;
    const char c = s_[j];
    if (c == ',' || c == ':' || c == '}' || c == ']') return true;
    return nl && (c == '"' || c == '\'');
  }

  // A string opened by `open_len` bytes and closed by `close` where
  // closes_here(); re-emitted as a JSON string literal.
  Token quoted(size_t open_len, const std::string& close) {
    const size_t start = i_ + open_len;
    size_t end = std::string::npos;  // offset of the closing quote
    for (size_t j = start; j < s_.size(); ++j) {
      if (s_[j] == '\\') {
        ++j;
        continue;
      }
      if (s_.compare(j, close.size(), close) == 0 && closes_here(j + close.size())) {
        end = j;
        break;
      }
    }
    if (end == std::string::npos) {
      // No quote is followed by a separator: take the first one not inside a
      // word (the model wrote something odd after the string).
      for (size_t j = start; j < s_.size(); ++j) {
        if (s_.compare(j, close.size(), close) != 0) continue;
        const bool letter_before = j > start && std::isalpha(static_cast<unsigned char>(s_[j - 1]));
        const size_t a = j + close.size();
        const bool letter_after = a < s_.size() && std::isalpha(static_cast<unsigned char>(s_[a]));
        if (!(letter_before && letter_after)) {
          end = j;
          break;
        }
      }
    }
    const size_t stop = end == std::string::npos ? s_.size() : end;  // unclosed: the reply was cut off
    i_ = end == std::string::npos ? s_.size() : end + close.size();
    return {Tok::String, to_json_literal(s_.substr(start, stop - start))};
  }

  // Body of a quoted string -> a valid JSON string literal: keeps valid
  // escapes, unescapes \', escapes lone backslashes and bare ", and turns raw
  // line breaks and tabs (a wrapped line) into spaces.
  static std::string to_json_literal(const std::string& body) {
    std::string out = "\"";
    for (size_t j = 0; j < body.size(); ++j) {
      const char c = body[j];
      if (c == '\\' && j + 1 < body.size()) {
        const char e = body[j + 1];
        if (e == '\'') {
          out += '\'';
          ++j;
        } else if (std::string("\"\\/bfnrt").find(e) != std::string::npos) {
          out += c;
          out += e;
          ++j;
        } else if (e == 'u' && j + 6 <= body.size() &&
                   std::all_of(body.begin() + j + 2, body.begin() + j + 6,
                               [](char h) { return std::isxdigit(static_cast<unsigned char>(h)) != 0; })) {
          out += "\\u";
          ++j;
        } else {
          out += "\\\\";
        }
      } else if (c == '\\') {
        out += "\\\\";
      } else if (c == '"') {
        out += "\\\"";
      } else if (c == '\n' || c == '\r' || c == '\t') {
        out += ' ';
      } else if (static_cast<unsigned char>(c) < 0x20) {
        // other control characters carry no meaning in a description
      } else {
        out += c;
      }
    }
    return out + "\"";
  }

  Token word() {
    const size_t start = i_;
    while (i_ < s_.size() && !is_space(s_[i_]) && std::string("{}[]:,\"").find(s_[i_]) == std::string::npos) ++i_;
    if (i_ == start) ++i_;  // cannot happen for the characters next() routes here; never loop
    const std::string w = s_.substr(start, i_ - start);
    static const std::regex number(R"(-?\d+(\.\d+)?([eE][+-]?\d+)?)");
    if (std::regex_match(w, number)) return {Tok::Number, w};
    if (w == "true" || w == "True") return {Tok::Literal, "true"};
    if (w == "false" || w == "False") return {Tok::Literal, "false"};
    if (w == "null" || w == "None") return {Tok::Literal, "null"};
    return {Tok::Word, w};
  }

  const std::string& s_;
  size_t i_ = 0;
};

class Repairer {
 public:
  explicit Repairer(std::vector<Token> t) : t_(std::move(t)) {}

  std::string run() {
    const Tok k = peek().kind;
    if (k == Tok::LBrace || k == Tok::LBracket) {
      value();
    } else if (key_ahead()) {
      object(/*implicit=*/true);  // members without their braces
    } else if (k == Tok::String) {
      value();
    } else {
      throw ReplyError("the reply contains no JSON object or list");
    }
    return out_;  // anything after the first complete value is prose: ignored
  }

 private:
  const Token& peek(size_t ahead = 0) const { return t_[std::min(p_ + ahead, t_.size() - 1)]; }
  bool at(Tok k) const { return peek().kind == k; }

  // A key: a string or number, or a few bare words (Step 1), then ':'.
  bool key_ahead(size_t from = 0) const {
    const Tok k = peek(from).kind;
    if (k == Tok::String || k == Tok::Number) return peek(from + 1).kind == Tok::Colon;
    if (k != Tok::Word) return false;
    for (size_t a = from + 1; a < from + 6; ++a) {
      const Token& t = peek(a);
      if (t.kind == Tok::Colon) return true;
      if ((t.kind != Tok::Word && t.kind != Tok::Number) || t.newline_before) return false;
    }
    return false;
  }

  std::string take_key() {  // precondition: key_ahead()
    std::string key;
    if (at(Tok::String)) {
      key = peek().text;
      ++p_;
    } else {
      std::string raw;
      while (!at(Tok::Colon)) {
        raw += (raw.empty() ? "" : " ") + peek().text;
        ++p_;
      }
      key = dump_lenient(nlohmann::json(raw));
    }
    ++p_;  // the ':'
    return key;
  }

  void object(bool implicit) {
    out_ += '{';
    bool first = true;
    int redundant_opens = 0;  // `{ {` where a key belongs: the model doubled the brace
    while (true) {
      while (at(Tok::Comma)) ++p_;  // trailing, doubled or leading commas
      const Tok k = peek().kind;
      if (k == Tok::End) break;  // cut off: close what is open
      if (k == Tok::RBrace) {
        ++p_;
        if (redundant_opens > 0) {
          --redundant_opens;
          continue;
        }
        break;
      }
      if (k == Tok::RBracket) {  // mismatched closer: it closes us
        ++p_;
        break;
      }
      if (k == Tok::LBrace) {
        ++p_;
        ++redundant_opens;
        continue;
      }
      if (!key_ahead()) {
        if (implicit) break;  // prose after brace-less members
        throw ReplyError("expected a key before ':' in a JSON object, found '" + peek().text + "'");
      }
      const std::string key = take_key();
      out_ += (first ? "" : ",") + key + ":";
      value();
      first = false;
    }
    out_ += '}';
  }

  void array() {
    out_ += '[';
    bool first = true;
    while (true) {
      while (at(Tok::Comma)) ++p_;
      const Tok k = peek().kind;
      if (k == Tok::End) break;
      if (k == Tok::RBracket || k == Tok::RBrace) {
        ++p_;
        break;
      }
      if (key_ahead()) take_key();  // ["Step 1": "..."]: the key adds nothing to a list
      out_ += first ? "" : ",";
      value();
      first = false;
    }
    out_ += ']';
  }

  void value() {
    // Real answers nest two or three levels; a runaway one must not overflow the stack.
    if (++depth_ > 200) throw ReplyError("the reply's JSON is nested more than 200 levels deep");
    struct Leave {
      int& d;
      ~Leave() { --d; }
    } leave{depth_};
    const Token& t = peek();
    switch (t.kind) {
      case Tok::LBrace: ++p_; object(false); return;
      case Tok::LBracket: ++p_; array(); return;
      case Tok::String:
      case Tok::Number:
      case Tok::Literal: out_ += t.text; ++p_; return;
      case Tok::Word: {  // unquoted text: the words up to the end of the line or the next member
        std::string raw = t.text;
        ++p_;
        auto is_text = [&](size_t a) {
          const Tok k = peek(a).kind;
          return (k == Tok::Word || k == Tok::Number || k == Tok::Literal) && !peek(a).newline_before;
        };
        while (true) {
          if (is_text(0)) {
            raw += " " + peek().text;
            ++p_;
          } else if (at(Tok::Comma) && is_text(1) && !key_ahead(1)) {  // "lifted, holding the cube"
            raw += ",";
            ++p_;
          } else {
            break;
          }
        }
        out_ += dump_lenient(nlohmann::json(raw));
        return;
      }
      case Tok::Colon: ++p_; value(); return;  // a stray ':' (`[: "x"]`, `"1":: "x"`): skip it
      default: out_ += "null"; return;        // a key with no value (`"1": ,`); the closer is the caller's
    }
  }

  std::vector<Token> t_;
  size_t p_ = 0;
  int depth_ = 0;
  std::string out_;
};

}  // namespace

std::string extract_json_text(const std::string& completion) {
  std::string s = completion;
  // Reasoning models (DeepSeek-R1, Qwen3, ...) think aloud first.
  const size_t think = s.rfind("</think>");
  if (think != std::string::npos) s = s.substr(think + 8);

  bool picked = false;
  for (const auto& b : fenced_blocks(s)) {
    if (looks_like_json(b)) {
      s = b;
      picked = true;
      break;
    }
  }
  if (!picked) {  // stray fence markers are not JSON
    for (size_t f; (f = s.find("```")) != std::string::npos;) s.erase(f, 3);
  }
  const size_t bracket = s.find_first_of("{[");
  const size_t key_line = first_key_like_line(s);
  const size_t start = std::min(bracket, key_line);
  if (start != std::string::npos) return s.substr(start);
  const std::string listed = numbered_list_as_json(s);
  if (!listed.empty()) return listed;
  throw ReplyError("the reply contains no JSON (it begins \"" + excerpt(completion) + "\")");
}

std::string repair_json_text(const std::string& text) { return Repairer(Lexer(text).run()).run(); }

nlohmann::ordered_json parse_lenient_json(const std::string& completion) {
  const std::string repaired = repair_json_text(extract_json_text(completion));
  try {
    return nlohmann::ordered_json::parse(repaired);
  } catch (const nlohmann::json::exception& e) {
    // Repair emits well-formed structure, so this is bad text inside a string
    // (e.g. invalid UTF-8).
    throw ReplyError(std::string("the reply's JSON is not valid even after repair: ") + e.what());
  }
}

}  // namespace ig
