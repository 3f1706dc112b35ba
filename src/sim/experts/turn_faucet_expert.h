#pragma once
// Scripted TurnFaucet expert: pushes the handle round with the closed
// fingers. Phases (each named for the state reached on entering it):
// start -> near (TCP at the approach point, on the handle's free side along
// the joint axis, beside the grip point) -> aligned (moved in along the axis
// to the push point, just behind the handle on its circle) -> contacted (a
// finger touches the handle) -> ready_to_turn (the handle turns under the
// push, 0.05 rad past its start); it then pushes on until the handle passes
// the target angle (success). Every step re-plans the push point: the grip
// point's current position turned a little further about the joint axis,
// backed off along the tangent of its circle.
#include <array>

#include "sim/experts/expert_policy.h"
#include "sim/tasks/turn_faucet.h"

namespace ig::sim {

class TurnFaucetExpert : public ExpertPolicy {
 public:
  TurnFaucetExpert(TurnFaucet& env, const ExpertStyle& style, uint64_t seed);
  std::vector<std::string> phase_names() const override { return names(); }
  static std::vector<std::string> names();

 protected:
  bool phase_done(int phase) override;
  void phase_action(int phase, float action[8]) override;

 private:
  // Where the TCP touches the handle from behind, with the grip point
  // turned `ahead` rad further about the axis, `press` m closer to it.
  std::array<double, 3> push_point(double ahead, double press = 0) const;
  std::array<double, 3> approach_point() const;
  TurnFaucet& task_;
  double yaw_ = 0, start_angle_ = 0, standoff_ = 0;
  int via_ = 0;  // start phase: 0 rising, 1 crossing over, 2 to the approach point
};

}  // namespace ig::sim
