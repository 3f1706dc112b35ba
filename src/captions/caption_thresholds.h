#pragma once
// The distances and angles that turn state into words (docs/captions.md,
// "Facts and thresholds"). Chosen from what our scripted experts' phases
// look like (the numbers in the comments are measured on their demos), and
// kept apart from the concepts' ground-truth predicates where those exist,
// so captions describe the scene, not the key states.
namespace ig::captions {

// Gripper: open when the two finger joints together are at least this far
// apart (each slides 0..0.04 m, so fully open is 0.08). Holding the 4 cm
// cube leaves 0.04, the peg 0.03..0.05, an empty closed hand ~0: "closed".
constexpr double kOpenWidth = 0.06;  // m

// Gripper and an object (distances from the TCP to the object's centre, or
// to the nearest point of the peg's axis):
// around: the TCP is inside the object's outline, fingers on its sides (in
// the PickCube and StackCube experts' "aligned" phase it is 4..5 mm from
// the cube's centre; PegInsertionSide ~9 mm from the peg's axis).
constexpr double kAroundDist = 0.015;  // m
// above: horizontally within this of the object and higher than its top by
// at least kAboveClearance (while the cube experts come down from above,
// the TCP stays within 7 mm of the cube horizontally).
constexpr double kAboveXy = 0.03, kAboveClearance = 0.01;  // m
// near: within this distance, otherwise "away".
constexpr double kNearDist = 0.06;  // m
// The faucet handle is measured at its centre of mass, mid-arm, which sits
// 5..6 cm from the TCP while a finger pushes the handle's end.
constexpr double kHandleNearDist = 0.10;  // m

// Height of an object's lowest point above the table (z = 0).
constexpr double kOnTable = 0.01;    // below: on the table
constexpr double kLow = 0.05;        // below: just off the table
constexpr double kHigh = 0.15;       // below: lifted; above: high

// PickCube's cube and the green goal marker: "at" is the task's own goal
// threshold (sim::PickCube::kGoalThresh), "near" within this.
constexpr double kGoalNear = 0.10;  // m

// PegInsertionSide: the peg head within this of the hole's entrance is
// "near" the hole (aligned and inserted use the task's own geometry:
// sim::PegInsertionSide::kPreInsertDist, kSuccessDepth).
constexpr double kHoleNear = 0.10;  // m

// TurnFaucet: below this angle the handle has not been turned (the
// expert's ready_to_turn phase starts at 0.05 rad); then slightly, partly
// and mostly by thirds of the way to the target angle; fully at the target
// (the task's success test).
constexpr double kTurnStarted = 0.05;  // rad

}  // namespace ig::captions
