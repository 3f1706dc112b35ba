#include "concepts/llm_replies.h"

#include <algorithm>
#include <cctype>
#include <regex>
#include <set>
#include <sstream>

#include "concepts/lenient_json.h"

namespace ig {
namespace {

using ojson = nlohmann::ordered_json;

// "Step 3" -> 3, "3" -> 3, "step_3" -> 3; -1 without a number.
int key_number(const std::string& key) {
  const auto b = std::find_if(key.begin(), key.end(), [](char c) { return std::isdigit(static_cast<unsigned char>(c)); });
  if (b == key.end()) return -1;
  const auto e = std::find_if(b, key.end(), [](char c) { return !std::isdigit(static_cast<unsigned char>(c)); });
  const std::string digits(b, e);
  return digits.size() > 6 ? -1 : std::stoi(digits);
}

std::string type_name(const ojson& j) {
  if (j.is_object()) return "an object";
  if (j.is_array()) return "a list";
  if (j.is_string()) return "a string";
  if (j.is_null()) return "null";
  return "a " + std::string(j.type_name());
}

std::string quote_excerpt(const std::string& s) {
  return "\"" + (s.size() > 60 ? s.substr(0, 60) + "..." : s) + "\"";
}

struct Entry {
  int number;
  ojson value;
};

// The reply's numbered items, sorted by number, checked to run 1..N (or 0..N-1).
// `what` names the items in errors ("steps", "paraphrase lists").
std::vector<Entry> numbered_entries(ojson j) {
  // {"steps": {...}} or {"paraphrases": [...]}: a wrapper the prompt did not ask for.
  while (j.is_object() && j.size() == 1 && key_number(j.begin().key()) < 0 &&
         (j.begin()->is_object() || j.begin()->is_array())) {
    ojson inner = *j.begin();
    j = std::move(inner);
  }
  std::vector<Entry> out;
  if (j.is_object()) {
    for (auto it = j.begin(); it != j.end(); ++it) {
      const int n = key_number(it.key());
      if (n < 0) throw ReplyError("key " + quote_excerpt(it.key()) + " is not a step number (use \"1\", \"2\", ...)");
      out.push_back({n, it.value()});
    }
  } else if (j.is_array()) {
    for (size_t i = 0; i < j.size(); ++i) {
      int n = static_cast<int>(i) + 1;
      if (j[i].is_object())  // [{"step": 1, "description": "..."}]
        for (const char* f : {"step", "number", "id", "index"})
          if (j[i].contains(f) && j[i][f].is_number_integer()) n = j[i][f].get<int>();
      out.push_back({n, j[i]});
    }
  } else {
    throw ReplyError("expected a JSON object mapping step numbers to text, found " + type_name(j));
  }
  std::stable_sort(out.begin(), out.end(), [](const Entry& a, const Entry& b) { return a.number < b.number; });
  for (size_t i = 0; i < out.size(); ++i) {
    const int first = out.front().number;
    if ((first != 0 && first != 1) || out[i].number != first + static_cast<int>(i)) {
      std::string nums;
      for (const auto& e : out) nums += (nums.empty() ? "" : ", ") + std::to_string(e.number);
      throw ReplyError("steps are numbered " + nums + "; number them 1, 2, 3, ... without gaps or repeats");
    }
  }
  return out;
}

// One step's text: "...", ["..."] (the paper's {1: [text]}), or {"description": "..."}.
std::string step_text(const ojson& v, int k) {
  if (v.is_string()) return v.get<std::string>();
  if (v.is_null()) return "";
  if (v.is_array() && v.size() == 1 && v[0].is_string()) return v[0].get<std::string>();
  if (v.is_object())
    for (const char* f : {"description", "state", "text", "content", "step"})
      if (v.contains(f) && v[f].is_string()) return v[f].get<std::string>();
  throw ReplyError("step " + std::to_string(k) + " is " + type_name(v) + "; give each step as one string");
}

// One step's paraphrases: ["...", ...], {"1": "...", ...} or {"paraphrases": [...]}.
std::vector<std::string> paraphrase_texts(const ojson& v, int k) {
  const ojson* list = &v;
  if (v.is_object() && v.contains("paraphrases")) list = &v["paraphrases"];
  std::vector<std::string> out;
  if (list->is_array() || list->is_object()) {
    for (const auto& p : *list) {
      if (!p.is_string())
        throw ReplyError("a paraphrase of step " + std::to_string(k) + " is " + type_name(p) + "; give strings");
      out.push_back(p.get<std::string>());
    }
    return out;
  }
  if (list->is_string()) return {list->get<std::string>()};
  throw ReplyError("the paraphrases of step " + std::to_string(k) + " are " + type_name(*list) +
                   "; give a list of strings");
}

// For spotting repeats: lower case, letters and digits only.
std::string comparable(const std::string& s) {
  std::string out;
  for (char c : s) {
    if (std::isalnum(static_cast<unsigned char>(c))) out += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    else if (!out.empty() && out.back() != ' ') out += ' ';
  }
  while (!out.empty() && out.back() == ' ') out.pop_back();
  return out;
}

}  // namespace

int count_words(const std::string& s) {
  std::istringstream in(s);
  int n = 0;
  for (std::string w; in >> w;) ++n;
  return n;
}

std::string clean_description(const std::string& s) {
  std::string out;
  std::istringstream in(s);
  for (std::string w; in >> w;) out += (out.empty() ? "" : " ") + w;
  // The label needs a space after it, so "1.5 cm above" keeps its number.
  static const std::regex label(R"(^(step\s*)?\d+\s*[:.)\-]\s+)", std::regex::icase);
  out = std::regex_replace(out, label, "", std::regex_constants::format_first_only);
  if (out.size() >= 2 && (out.front() == '"' || out.front() == '\'') && out.back() == out.front())
    out = out.substr(1, out.size() - 2);
  return out;
}

std::vector<std::string> parse_steps_reply(const std::string& completion, int K) {
  const auto entries = numbered_entries(parse_lenient_json(completion));
  if (static_cast<int>(entries.size()) != K)
    throw ReplyError("expected exactly " + std::to_string(K) + " steps, found " + std::to_string(entries.size()));
  std::vector<std::string> steps;
  for (int k = 0; k < K; ++k) {
    const std::string d = clean_description(step_text(entries[k].value, k + 1));
    if (d.empty()) throw ReplyError("step " + std::to_string(k + 1) + " is empty");
    const int w = count_words(d);
    if (w >= kMaxDescriptionWords)
      throw ReplyError("step " + std::to_string(k + 1) + " has " + std::to_string(w) + " words (" + quote_excerpt(d) +
                       "); each step must have fewer than " + std::to_string(kMaxDescriptionWords) + " words");
    steps.push_back(d);
  }
  return steps;
}

std::vector<std::vector<std::string>> parse_paraphrases_reply(const std::string& completion,
                                                              const std::vector<std::string>& steps, int M) {
  const int K = static_cast<int>(steps.size());
  const auto entries = numbered_entries(parse_lenient_json(completion));
  if (static_cast<int>(entries.size()) != K)
    throw ReplyError("expected paraphrases for exactly " + std::to_string(K) + " steps, found " +
                     std::to_string(entries.size()));
  std::vector<std::vector<std::string>> out;
  for (int k = 0; k < K; ++k) {
    std::set<std::string> seen = {comparable(steps[k])};
    std::vector<std::string> kept;
    int empty = 0, long_ones = 0, repeats = 0;
    for (const auto& raw : paraphrase_texts(entries[k].value, k + 1)) {
      const std::string p = clean_description(raw);
      if (p.empty()) ++empty;
      else if (count_words(p) >= kMaxDescriptionWords) ++long_ones;
      else if (!seen.insert(comparable(p)).second) ++repeats;
      else kept.push_back(p);
    }
    if (static_cast<int>(kept.size()) < M) {
      std::string why;
      if (repeats) why += ", " + std::to_string(repeats) + " repeated or identical to the step";
      if (long_ones) why += ", " + std::to_string(long_ones) + " with " + std::to_string(kMaxDescriptionWords) + " or more words";
      if (empty) why += ", " + std::to_string(empty) + " empty";
      throw ReplyError("step " + std::to_string(k + 1) + " has " + std::to_string(kept.size()) +
                       " usable paraphrases, " + std::to_string(M) + " are needed" +
                       (why.empty() ? "" : " (dropped" + why.substr(1) + ")"));
    }
    kept.resize(M);
    out.push_back(std::move(kept));
  }
  return out;
}

}  // namespace ig
