#pragma once
// Demonstration files in ManiSkill2's layout: NAME.h5 plus NAME.json
// (docs/format-demos.md). Reads files our simulator wrote and files
// ManiSkill2 itself recorded (state observation mode); rejects broken files
// (never closed, truncated, empty, wrong shapes) with one clear error that
// names the file and the field.
//
// libhdf5 here is the serial (not thread-safe) build: every HDF5 call in the
// project goes through h5_lock() (data/hdf5/h5_lock.h).
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "data/dataset_name.h"
#include "data/episode.h"

namespace ig {

// Version of the files DemoWriter writes (JSON "version", HDF5 root
// attribute "version"). Files without it (ManiSkill2's own) read as well.
constexpr int kDemoFormatVersion = 1;

// What one traj_<id> group holds, learnt when the file is opened (shapes
// only, no data read).
struct TrajectoryLayout {
  std::string group;       // "traj_<id>"
  int64_t length = 0;      // T (number of actions)
  int64_t action_dim = 0;  // A
  int64_t obs_dim = 0;     // D; 0 when no flat obs is stored (see obs_stored)
  // How the file stores observations: "flat" ([T+1, D] dataset), "empty
  // group" (ManiSkill3 with obs_mode "none": an `obs` group with no
  // members), "absent" (no `obs` at all). Only "flat" carries obs.
  std::string obs_stored = "flat";
  int64_t state_dim = 0;   // E (after concatenating nested env_states)
  // Datasets whose columns make up env_states, in concatenation order:
  // {"env_states"} for a flat array, else e.g. "env_states/actors/cube",
  // ..., "env_states/articulations/panda" (ManiSkill3).
  std::vector<std::string> state_parts;
  std::vector<int64_t> state_part_dims;  // columns of each part, same order
  // ManiSkill3 nested states: the names under env_states/actors and
  // env_states/articulations (the robot), name order; empty for flat states.
  std::vector<std::string> actors, articulations;
  bool has_rewards = false;
  bool has_phase = false;
  std::vector<std::string> flags;  // infos/<flag> names, name order
  struct Frames {
    std::string camera;
    int64_t height = 0, width = 0;
    int64_t stored_bytes = 0;  // on disk, after compression
  };
  std::vector<Frames> cameras;  // name order; empty if no frames stored
};

class DemoReader {
 public:
  // Opens FILE.h5 and its FILE.json (same stem); validates the whole layout
  // up front (every traj_<i> has consistent shapes) so later reads cannot
  // fail half way.
  explicit DemoReader(const std::string& h5_path);
  ~DemoReader();
  DemoReader(DemoReader&&) noexcept;

  const std::string& path() const;
  const nlohmann::json& meta() const;  // the whole JSON
  const nlohmann::json& env_info() const;
  std::string env_id() const;  // e.g. "PickCube-v0"
  std::string task() const;    // env_id without the version suffix
  int64_t size() const;        // number of episodes
  bool has_frames() const;     // every episode has at least one camera
  const TrajectoryLayout& layout(int64_t i) const;
  Episode read(int64_t i, bool with_frames = false) const;  // i-th episode in JSON order
  // [T+1,H,W,3] from `camera` ("" = the first camera in name order).
  Array<uint8_t> read_frames(int64_t i, const std::string& camera = "") const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

class DemoWriter {
 public:
  // Writes to temporary files next to h5_path; nothing appears under the
  // final names until commit(). env_info is the JSON's env_info object.
  // Throws ig::Error if the directory does not exist or is not writable.
  DemoWriter(const std::string& h5_path, const nlohmann::json& env_info);
  ~DemoWriter();  // without commit(): temporary files removed
  // Thread-safe; frames stored if present (chunked one frame per chunk,
  // deflate). Checks every shape first and throws ig::Error naming the
  // episode and field; the file is untouched then.
  void append(const Episode& ep);
  int64_t size() const;
  // Extra top-level JSON field written at commit (e.g. "generation" with
  // the expert success rates); "env_info", "episodes", "version" are the
  // writer's own.
  void set_meta(const std::string& key, const nlohmann::json& value);
  void commit();  // closes, writes JSON, renames both files into place

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace ig
