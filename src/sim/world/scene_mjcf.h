#pragma once
// Assembles a complete MJCF scene: physics options, shared defaults, a
// table plane at z = 0, lights, the two cameras, the Panda and a task's
// own bodies. Tasks pass only what is theirs (objects, goal markers).
#include <array>
#include <string>

namespace ig::sim {

struct CameraSpec {
  std::string name;
  std::array<double, 3> eye, target;
  double fovy_deg;
};

// ManiSkill2's cameras for tabletop tasks: base_camera looks from
// (0.3, 0, 0.6) at (-0.1, 0, 0.1) with a 90 deg field of view (arm,
// objects and goal in view); side_camera is its render camera, from
// (1.0, 1.0, 0.8) at (0, 0, 0.35).
CameraSpec base_camera();
CameraSpec side_camera();
// Ours, for learning from pixels (issue 13, docs/clip.md "Training"):
// "workspace_camera" frames where the task happens -- the cubes' sampling
// square and the air above it (PickCube, StackCube), the peg's and the
// box's regions (PegInsertionSide), the faucet (TurnFaucet) -- so that at
// 64 px a 4 cm cube is ~5 px wide in PickCube (whose goal may be 0.5 m up)
// and ~7 in StackCube (base_camera: ~2.5, side_camera: ~1.5).
// Every scene has it; unknown task names get the PickCube framing.
CameraSpec workspace_camera(const std::string& task);

// A <camera> element looking from eye at target (world z up).
std::string camera_xml(const CameraSpec& cam);

// task_bodies go into <worldbody> next to the robot. Geom classes
// available to tasks: "object" (a dynamic, colliding object with the
// friction used for grasping) and "marker" (visual only, no collision).
std::string scene_xml(const std::string& model_name, const std::string& task_bodies);

}  // namespace ig::sim
