#pragma once
// The machinery shared by every scripted expert: an explicit phase machine
// (a phase advances when its goal is reached, at most one phase per control
// step, never backwards) and TCP motion through differential IK turned into
// pd_joint_delta_pos actions, shaped by an ExpertStyle.
#include <array>
#include <random>
#include <string>
#include <vector>

#include "sim/experts/expert_style.h"
#include "sim/world/mujoco_env.h"

namespace ig::sim {

class ExpertPolicy {
 public:
  ExpertPolicy(MujocoEnv& env, const ExpertStyle& style, uint64_t seed);
  virtual ~ExpertPolicy() = default;

  // Advances the phase if the current one's goal holds in the current
  // state (at most once per control step), then writes the 8-D action for
  // the (possibly new) phase.
  void act(float action[8]);
  // Just the phase update of act(), e.g. to see whether the expert would
  // now be in its last phase; act() then does not advance again.
  void advance_phase();
  int phase() const { return phase_; }
  bool in_last_phase() const { return phase_ + 1 == static_cast<int>(phase_names().size()); }
  virtual std::vector<std::string> phase_names() const = 0;

 protected:
  virtual bool phase_done(int phase) = 0;
  virtual void phase_action(int phase, float action[8]) = 0;

  // Move the TCP toward `target` with the hand pointing down at `yaw`;
  // gripper in [-1, 1] (1 open, -1 squeeze). Speed follows the style:
  // min(speed, gain * distance) per step, at least 2 mm. `noisy` adds the
  // style's seeded action noise (off while grasping or holding still).
  void move_tcp(const std::array<double, 3>& target, double yaw, double gripper, bool noisy, float action[8],
                double speed_scale = 1.0);
  // Like move_tcp, but once the TCP has stalled short of the target for a
  // few steps in this phase (a target at the edge of the top-down
  // workspace), the hand may tilt about the fingers' closing axis.
  void reach_tcp(const std::array<double, 3>& target, double yaw, double gripper, bool noisy, float action[8],
                 double speed_scale = 1.0);

  std::array<double, 3> tcp() const;
  std::array<double, 3> body_pos(int body) const;
  double body_yaw(int body) const;
  // The grasp yaw among the object's four symmetries (yaw + k pi/2): sorted
  // by rotation needed from the hand's current yaw, skipping ones that
  // would push joint 7 near its limits and, when `neighbour` (xy) lies
  // within 10 cm of `object` (xy), ones whose open fingers would point
  // within 45 deg of it (they would hit it); the style picks the rank.
  double choose_grasp_yaw(double object_yaw) const;
  double choose_grasp_yaw(double object_yaw, const std::array<double, 3>& object,
                          const std::array<double, 3>& neighbour) const;
  // The symmetry of object_yaw closest to a previously chosen grasp yaw
  // (keeps the choice while the object turns a little).
  static double follow_grasp_yaw(double chosen, double object_yaw);
  double yaw_error(double yaw) const;
  int steps_in_phase() const { return steps_in_phase_; }
  static double dist(const std::array<double, 3>& a, const std::array<double, 3>& b);

  MujocoEnv& env_;
  const ExpertStyle& style_;
  std::mt19937_64 rng_;

 private:
  void drive(const std::array<double, 3>& target, double yaw, double gripper, bool noisy, bool tilt, float action[8],
             double speed_scale);
  int phase_ = 0, steps_in_phase_ = 0;
  int stalled_steps_ = 0;  // consecutive reach_tcp steps without progress (this phase)
  double last_remaining_ = 1e9;
  bool tilting_ = false;
  bool advanced_ = false;  // advance_phase() ran since the last action
};

}  // namespace ig::sim
