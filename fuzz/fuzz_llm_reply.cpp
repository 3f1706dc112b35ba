// A language model's reply (any bytes) through the lenient JSON parser and
// the step / paraphrase reply parsers.
#include <string>

#include "concepts/lenient_json.h"
#include "concepts/llm_replies.h"
#include "core/error.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string reply(reinterpret_cast<const char*>(data), size);
  try {
    ig::parse_lenient_json(reply);
  } catch (const ig::ReplyError&) {
  }
  try {
    ig::parse_steps_reply(reply, 5);
  } catch (const ig::ReplyError&) {
  }
  try {
    ig::parse_paraphrases_reply(reply, {"Robotic arm is above the cube.", "Gripper has grasped the cube."}, 3);
  } catch (const ig::ReplyError&) {
  }
  return 0;
}
