#pragma once
// One fact about one frame of a demonstration, read from the simulator's
// state (docs/captions.md): what kind of fact, which object(s) it is
// about, its value in words, and the number the value was read from.
// Facts are what a caption says; phrasings turn them into text
// (captions/phrasings.h).
#include <string>

namespace ig::captions {

struct Fact {
  // gripper, relation, height, goal, stack, peg_hole, handle_turn, scene.
  std::string kind;
  // The object it is about (a SceneObject id: cube, cubeA, peg, handle, ...);
  // empty for the gripper and the scene.
  std::string object;
  // The second object of a relation between objects (goal, cubeB, hole).
  std::string other;
  // The fact's value in words, one of a fixed set per kind (docs/captions.md):
  // gripper open|closed, relation holding|touching|around|above|near|away, ...
  std::string value;
  // What the value was read from, in metres or radians per kind (opening
  // width, distance, height above the table, head depth, angle turned);
  // some phrasings say it ("about 8 cm above the table").
  double measure = 0;

  // "gripper", "relation(cube)", "stack(cubeA,cubeB)": unique within a frame.
  std::string key() const {
    if (object.empty()) return kind;
    return kind + "(" + object + (other.empty() ? "" : "," + other) + ")";
  }
};

}  // namespace ig::captions
