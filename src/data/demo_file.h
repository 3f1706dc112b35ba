#pragma once
// Demonstration files in ManiSkill2's layout: NAME.h5 plus NAME.json
// (docs/format-demos.md). Reads files our simulator wrote and files
// ManiSkill2 itself recorded (state observation mode); rejects broken files
// (never closed, truncated, empty, wrong shapes) with one clear error that
// names the file and the field.
//
// libhdf5 here is the serial (not thread-safe) build: every HDF5 call in the
// project goes through h5_lock() (data/h5_lock.h).
#include <memory>
#include <nlohmann/json.hpp>
#include <string>

#include "data/episode.h"

namespace ig {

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
  bool has_frames() const;
  Episode read(int64_t i, bool with_frames = false) const;  // i-th episode in JSON order
  Array<uint8_t> read_frames(int64_t i) const;              // [T+1,H,W,3]

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

class DemoWriter {
 public:
  // Writes to temporary files next to h5_path; nothing appears under the
  // final names until commit(). env_info is the JSON's env_info object.
  DemoWriter(const std::string& h5_path, const nlohmann::json& env_info);
  ~DemoWriter();  // without commit(): temporary files removed
  void append(const Episode& ep);  // thread-safe; frames stored if present
  int64_t size() const;
  void commit();  // closes, writes JSON, renames both files into place

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace ig
