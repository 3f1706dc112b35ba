#pragma once
// Pulls the JSON a language model meant to write out of what it actually
// wrote, repairs it, and parses it with nlohmann-json.
//
// Models wrap JSON in prose and code fences, quote with ' (while also writing
// "arm's" inside those strings), leave keys unquoted ({1: ..., Step 2: ...}),
// leave trailing or missing commas, add // comments, drop the outer braces,
// or stop mid-object. Repair never invents content: it only re-quotes,
// re-punctuates and closes what is there. docs/concepts-llm.md lists every
// repair with an example.
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>

namespace ig {

// A completion we could not turn into usable JSON, or whose JSON does not
// have the shape asked for. The message is written for both the user and the
// model (it is fed back to the model on the one retry), so it never quotes
// more than a short excerpt of the completion.
class ReplyError : public std::runtime_error {
 public:
  explicit ReplyError(const std::string& msg) : std::runtime_error(msg) {}
};

// Step 1: the part of the completion that holds the JSON. Drops <think>
// blocks, prefers the first ``` fenced block that looks like JSON, then cuts
// from the first '{' or '[' (or, without brackets, the first line that looks
// like a numbered key such as `'Step 1':` or `1:`). A reply that is only a
// numbered list ("1. ...", "2) ...") comes back as {"1": "...", ...}.
// Throws ReplyError when nothing JSON-like is present.
std::string extract_json_text(const std::string& completion);

// Step 2: rewrites the extracted text as strict JSON text (see the header
// comment). Throws ReplyError when the text has no JSON structure at all.
std::string repair_json_text(const std::string& text);

// Steps 1, 2 and the final nlohmann-json parse. Ordered, so keys keep the
// order the model wrote them in.
nlohmann::ordered_json parse_lenient_json(const std::string& completion);

}  // namespace ig
