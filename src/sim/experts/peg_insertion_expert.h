#pragma once
// Scripted PegInsertionSide expert. Phases (each named for the state reached
// on entering it): start -> above_peg (TCP above the grasp point, hand x
// along the peg) -> aligned (descended, fingers around the peg) -> grasped
// (closed, is_grasped) -> tip_aligned (peg head on the hole axis just before
// the entrance, peg axis along the hole axis) -> inserted (head 1 cm inside
// the entrance); it then pushes on until success (head at the hole frame's
// x >= -0.015). Insertion steers the peg itself: every step the hand's target
// pose is the one that puts the grasped peg's head and axis on the hole axis
// (IK on the peg head), so a peg that shifted in the grasp is still aligned.
#include <array>

#include "sim/experts/expert_policy.h"
#include "sim/tasks/peg_insertion.h"

namespace ig::sim {

class PegInsertionExpert : public ExpertPolicy {
 public:
  PegInsertionExpert(PegInsertionSide& env, const ExpertStyle& style, uint64_t seed);
  std::vector<std::string> phase_names() const override { return names(); }
  static std::vector<std::string> names();

 protected:
  bool phase_done(int phase) override;
  void phase_action(int phase, float action[8]) override;

 private:
  std::array<double, 3> peg_axis() const;     // world direction tail -> head
  std::array<double, 3> grasp_target() const; // where the TCP grasps the peg
  // Move the hand so that the peg head goes to `head_target` (hole frame)
  // with the peg axis along the hole axis; returns nothing, writes action.
  void steer_peg(const std::array<double, 3>& head_target, double max_lin, float action[8]);
  std::array<double, 3> head_in_hole() const;
  std::array<double, 3> centre_in_hole() const;

  PegInsertionSide& task_;
  double grasp_yaw_ = 0, grasp_back_ = 0, lift_z_ = 0, pre_gap_ = 0;
  bool lifted_ = false;
};

}  // namespace ig::sim
