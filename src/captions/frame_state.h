#pragma once
// Named quantities of one recorded episode at observation index t: columns
// of the flat state observation, looked up by name in the episode's
// observation layout (data/obs_layout.h), and the per-step flags. Every
// field a caption needs is checked when this is built, so reading a frame
// later cannot fail half way through an episode.
//
// Flags: infos/<flag>[t] is the simulator's evaluation after action t,
// i.e. of observation t+1. So the flag at observation t is infos[t-1], and
// observation 0 (the reset state, nothing grasped or touched yet) reads
// false.
#include <array>
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "data/episode.h"
#include "data/obs_layout.h"

namespace ig::captions {

class FrameState {
 public:
  // `ep` must outlive this. Throws ig::Error naming `where` (the demo
  // file) and the field: no flat observation stored, an unknown layout for
  // env_id, a missing observation field or flag.
  FrameState(const Episode& ep, const std::string& env_id, const std::vector<std::string>& fields,
             const std::vector<std::string>& flags, const std::string& where);

  int64_t frames() const { return frames_; }  // T+1 observations
  // Column `k` of observation field `field` at t (a field named when built).
  double value(const std::string& field, int64_t t, int64_t k = 0) const;
  std::array<double, 3> position(const std::string& field, int64_t t) const;    // columns 0..2
  std::array<double, 4> quaternion(const std::string& field, int64_t t) const;  // columns 3..6 (wxyz)
  bool flag(const std::string& name, int64_t t) const;

 private:
  const Episode& ep_;
  int64_t frames_ = 0, dim_ = 0;
  std::map<std::string, ObsField> fields_;
  std::map<std::string, const std::vector<uint8_t>*> flags_;
};

}  // namespace ig::captions
