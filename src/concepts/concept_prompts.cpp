#include "concepts/concept_prompts.h"

#include <nlohmann/json.hpp>

namespace ig {
namespace {

const char* kSystem =
    "You plan robot manipulation tasks. You describe the physical states a task passes through, "
    "and you always answer with a single JSON value and nothing else.";

// The steps as the model should see them: {"1": "...", ...}.
std::string numbered_json(const std::vector<std::string>& steps) {
  nlohmann::ordered_json j = nlohmann::ordered_json::object();
  for (size_t k = 0; k < steps.size(); ++k) j[std::to_string(k + 1)] = steps[k];
  return j.dump(2);
}

}  // namespace

std::vector<ChatMessage> steps_prompt(const std::string& task_text, const std::string& success_text, int K) {
  const std::string k = std::to_string(K);
  std::string u;
  u += "A robot arm with a two-finger gripper has to carry out a task.\n";
  u += "Task objective: " + task_text + "\n";
  u += "Success metric: " + success_text + "\n\n";
  u += "Name the " + k + " intermediate states the scene must pass through, in order, for the task to succeed.\n\n";
  u += "Rules:\n";
  u += "1. Each state is critical and necessary: the task cannot succeed without passing through it.\n";
  u += "2. Each state is a static physical arrangement of the robot and the objects, not an action or a motion.\n";
  u += "3. Each state can be recognised by looking at one picture of the scene; no abstract ideas.\n";
  u += "4. Keep descriptions general: no coordinates, distances, angles or forces.\n";
  u += "5. Each description has fewer than 20 words.\n";
  u += "6. Answer with one JSON object that maps the step number to its description, {\"1\": \"...\", \"2\": \"...\", "
       "...}, with exactly " + k + " entries and nothing before or after it.\n\n";
  u += "Example. For a task in which the robot picks up a cube and carries it to a goal position, a good answer "
       "with five states is:\n";
  u += "{\"1\": \"The open gripper is directly above the cube.\", "
       "\"2\": \"The gripper fingers are on both sides of the cube.\", "
       "\"3\": \"The gripper is closed firmly around the cube.\", "
       "\"4\": \"The cube is held in the air above the table.\", "
       "\"5\": \"The held cube is above the goal position.\"}\n";
  if (K != 5) u += "(The example has five states; your answer must have exactly " + k + ".)\n";
  return {{"system", kSystem}, {"user", u}};
}

std::vector<ChatMessage> paraphrases_prompt(const std::vector<std::string>& steps, int M) {
  const std::string m = std::to_string(M);
  std::string u;
  u += "These are the intermediate states of a robot manipulation task, in order:\n";
  u += numbered_json(steps) + "\n\n";
  u += "For each state, write " + m + " different descriptions of the same physical state: the same meaning in "
       "other words.\n";
  u += "Rules:\n";
  u += "1. Each description is a static state that can be seen in a picture, not an action.\n";
  u += "2. Each description has fewer than 20 words.\n";
  u += "3. No two descriptions of a state are the same, and none repeats the original wording.\n";
  u += "4. Answer with one JSON object that maps each step number to a list of exactly " + m +
       " strings, {\"1\": [\"...\", ...], \"2\": [...], ...}, and nothing before or after it.\n";
  return {{"system", kSystem}, {"user", u}};
}

std::vector<ChatMessage> with_feedback(std::vector<ChatMessage> conversation, const std::string& reply,
                                       const std::string& problem) {
  conversation.push_back({"assistant", reply});
  conversation.push_back({"user", "Your answer could not be used: " + problem +
                                      ". Answer again, following every rule, with only the JSON object."});
  return conversation;
}

}  // namespace ig
