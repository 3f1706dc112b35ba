#include "captions/scene_objects.h"

#include "core/error.h"
#include "sim/tasks/episode_faucet.h"

namespace ig::captions {

namespace {

// What a faucet family's handle looks like, in the words people use.
std::vector<std::string> handle_nouns(const std::string& family) {
  if (family == "lever") return {"lever handle", "faucet lever", "tap lever"};
  if (family == "knob") return {"knob", "faucet knob", "round tap handle"};
  if (family == "cross") return {"cross handle", "faucet cross handle", "spoked tap handle"};
  if (family == "wheel") return {"wheel handle", "faucet wheel", "handwheel"};
  if (family == "star") return {"star handle", "five-armed faucet handle", "star-shaped tap handle"};
  if (family == "tbar") return {"t-bar handle", "faucet t-bar", "t-shaped tap handle"};
  if (family == "paddle") return {"paddle handle", "flat faucet paddle", "paddle tap handle"};
  return {"faucet handle", "tap handle", "handle"};
}

SceneObject faucet_handle(const Episode& ep, const std::string& where) {
  const auto& m = sim::faucet_model_of_reset(ep.reset_kwargs, static_cast<uint64_t>(ep.episode_seed),
                                             where + ": episode " + std::to_string(ep.episode_id) + ": reset_kwargs");
  // sim/tasks/faucet_models.cpp: blue handles for training models, orange for zero-shot.
  const std::string colour = m.zero_shot ? "orange" : "blue";
  SceneObject o{"handle", {}};
  for (const auto& n : handle_nouns(m.family)) o.names.push_back(colour + " " + n);
  return o;
}

}  // namespace

SceneObjects scene_objects(const std::string& task, const Episode& ep, const std::string& where) {
  auto add = [](SceneObjects& s, SceneObject o) { s[o.id] = std::move(o); };
  SceneObjects s;
  if (task == "PickCube") {
    add(s, {"cube", {"red cube", "red block", "small red cube"}});
    add(s, {"goal", {"green ball", "green marker", "translucent green sphere"}});
  } else if (task == "StackCube") {
    add(s, {"cubeA", {"red cube", "red block"}});
    add(s, {"cubeB", {"green cube", "green block"}});
  } else if (task == "PegInsertionSide") {
    add(s, {"peg", {"red and blue peg", "red-tipped peg", "two-tone peg"}});
    add(s, {"hole", {"square hole in the box", "hole in the tan box", "box's square hole"}});
  } else if (task == "TurnFaucet") {
    add(s, faucet_handle(ep, where));
  } else {
    fail(where, "env_info.env_id", "no caption scene for task '" + task + "'");
  }
  return s;
}

std::string with_indefinite_article(const std::string& name) {
  const bool vowel = !name.empty() && std::string("aeio").find(name[0]) != std::string::npos;
  return (vowel ? "an " : "a ") + name;
}

}  // namespace ig::captions
