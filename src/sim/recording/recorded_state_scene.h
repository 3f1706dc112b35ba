#pragma once
// ManiSkill3 recordings put back into our matching MuJoCo scene, one
// recorded state at a time: the Panda's joints from
// env_states/articulations/<robot> [13 root pose+velocity, 9 qpos, 9 qvel],
// the objects from env_states/actors/<name> [7 pose (xyz, quat wxyz), 6
// velocity]. From there our scene gives what the file does not store: the
// TCP pose (our Panda kinematics), contacts (first grasp), a state
// observation in the environment's own layout (data/obs_layout.h) and
// rendered frames (docs/outside-demos.md).
//
// Known: PickCube-v1, StackCube-v1 (4 cm cubes, as ours), PegInsertionSide-v1
// (the peg and hole of each episode redrawn from its episode_seed as
// ManiSkill3 drew them, sim/recording/maniskill3_peg_draw.h, and checked against the
// recorded reset poses). Refused with one line: an unknown environment, a
// robot other than the Panda, a missing actor, a Panda base that is not
// where ours stands, peg sizes that do not fit the recorded reset.
#include <array>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "data/demo_file.h"
#include "sim/world/mujoco_env.h"

namespace ig::sim {

class PegInsertionSide;
class RecordedStateScene;

// One recorded episode with what our scene derives from its states: `obs`
// in the environment's layout, the flags (infos/<flag>[t] describes row
// t+1; `success` copied from the file's own), the TCP-to-object distance per
// row, and frames if `render` is given. Call scene.use(layout) first.
struct DerivedEpisode {
  Episode episode;
  std::vector<double> tcp_to_object;  // [T+1], metres
};
DerivedEpisode derive_recorded_episode(RecordedStateScene& scene, const Episode& recorded, const RenderOptions* render);

// The recorded grasp, as the file shows it without contacts: the first row
// after the gripper has been commanded closed for two actions at which both
// recorded finger joints have stopped moving (< 0.1 mm per step) short of
// closed (> 1 mm: something holds them apart). -1 if none.
int64_t recorded_grasp_row(const RecordedStateScene& scene, const Episode& recorded);

class RecordedStateScene {
 public:
  // env_id and the trajectory layout come from the DemoReader; `file` names
  // the demo file in errors.
  RecordedStateScene(const std::string& env_id, const TrajectoryLayout& layout, const std::string& file);
  ~RecordedStateScene();
  // Switches to another trajectory's layout (same environment), checking it
  // fits as the constructor does: call before set() on that trajectory.
  void use(const TrajectoryLayout& layout);

  // Puts row t of ep.env_states (columns as in `layout`) into the scene.
  // The finger servos get the gripper target of the action that led to row t
  // (ManiSkill3's pd_joint_pos gripper: -1 -> -0.01 m, +1 -> 0.04 m), so
  // closed fingers press on what they hold and contacts carry force.
  void set(const Episode& ep, int64_t t);

  // The environment's flat state observation (data/obs_layout.h field
  // names), from the recorded joints and poses plus our TCP and contacts.
  std::vector<float> observation() const;
  // grasp_flag() (both fingers in contact with the object, each contact
  // force within ManiSkill3's 85 degree angle rule), for
  // StackCube "is_cubeA_on_cubeB" (ManiSkill3's geometric test on the
  // recorded poses), for PegInsertionSide "pre_inserted" (ManiSkill2's rule).
  std::map<std::string, bool> flags() const;
  std::string grasp_flag() const;  // "is_grasped" (PickCube), "is_cubeA_grasped" (StackCube)
  double tcp_to_object() const;  // metres, TCP to the cube (StackCube: cube A; the peg: its axis)
  // The environment's own success test in our scene (PegInsertionSide: the
  // peg head in the hole, which checks the redrawn hole offset against the
  // file's success flags).
  bool success_in_scene() const;
  Array<uint8_t> render(const RenderOptions& opt);

  std::string robot() const { return robot_; }
  // The recorded finger joints (metres) at row t of ep.
  std::array<float, 2> recorded_fingers(const Episode& ep, int64_t t) const;
  static std::vector<std::string> known_env_ids();

 private:
  std::string env_id_, file_, robot_;
  std::vector<std::string> actors_;  // ManiSkill3 actor names this environment needs
  std::unique_ptr<MujocoEnv> env_;
  int64_t robot_col_ = -1;
  std::map<std::string, int64_t> actor_col_;  // actor name -> first column
  std::map<std::string, int> actor_body_;     // actor name -> our body (objects we place)
  std::vector<float> row_;                    // the recorded state now set
  std::array<double, 7> actor_pose(const std::string& name) const;  // recorded xyz + quat wxyz
  std::string object_actor() const;  // the object grasped: cube, cubeA, peg
  const PegInsertionSide& peg_env() const;  // PegInsertionSide-v1 only
  void build_peg_scene(const Episode& ep);
  int64_t built_episode_ = -1;  // PegInsertionSide: the episode whose peg and hole the scene holds
};

}  // namespace ig::sim
