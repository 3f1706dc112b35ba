#pragma once
// The objects of a task's scene as our renderer draws them (colours from
// the MJCF in src/sim), with the few names a caption writer might use for
// each. Captions name things by what a camera sees, never by the
// simulator's ids: "the red cube", not "cubeA".
#include <map>
#include <string>
#include <vector>

#include "data/episode.h"

namespace ig::captions {

struct SceneObject {
  std::string id;                  // the Fact::object / Fact::other it stands for
  std::vector<std::string> names;  // without article, e.g. "red cube", "red block"
};

using SceneObjects = std::map<std::string, SceneObject>;

// PickCube: cube (red, 4 cm), goal (the translucent green ball).
// StackCube: cubeA (red), cubeB (green). PegInsertionSide: peg (red head,
// blue tail), hole (the square hole in the tan box). TurnFaucet: handle
// (blue, or orange for zero-shot models, named by family: lever, knob,
// cross, wheel, star, t-bar, paddle; the episode's model from reset_kwargs
// or its seed). Unknown task -> ig::Error naming `where`.
SceneObjects scene_objects(const std::string& task, const Episode& ep, const std::string& where);

// "a red cube", "an orange knob".
std::string with_indefinite_article(const std::string& name);

}  // namespace ig::captions
