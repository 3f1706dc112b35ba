#pragma once
// `demos generate`: run the scripted experts over consecutive seeds, keep
// the successful episodes until enough are collected, write one demo file
// (docs/format-demos.md).
//
// Determinism: the k-th seed tried is seed_at(k) with style style_at(k),
// and episodes are written in k order, so the file depends only on the
// options, never on --workers or thread timing. Workers run ahead of the
// writer by a bounded window; results past the last one needed are dropped.
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "sim/world/env.h"
#include "sim/world/splits.h"

namespace ig::sim {

// Which (seed, style) the k-th attempt uses. All seed-range logic lives
// here so that splits (seen / unseen / zero-shot seed ranges) extend one
// place.
struct SeedSchedule {
  uint64_t first_seed = 0;
  std::vector<std::string> styles;  // cycled: attempt k uses styles[k % n]
  // With a split (docs/splits.md): attempt k uses the split's k-th reset
  // configuration (seed and reset_kwargs) instead of first_seed + k.
  std::vector<ResetConfig> configs;

  uint64_t seed_at(int64_t k) const {
    return configs.empty() ? first_seed + static_cast<uint64_t>(k) : configs.at(static_cast<size_t>(k)).seed;
  }
  nlohmann::json reset_kwargs_at(int64_t k) const {
    return configs.empty() ? nlohmann::json::object() : configs.at(static_cast<size_t>(k)).reset_kwargs;
  }
  const std::string& style_at(int64_t k) const { return styles[static_cast<size_t>(k) % styles.size()]; }
};

struct GenerationOptions {
  std::string task = "PickCube";
  int64_t num = 0;
  uint64_t seed = 0;
  std::string style = "all";  // "all" cycles every style of the task's expert
  std::string split;          // "" : seeds from `seed`; else a split name (seen, unseen, zero-shot)
  std::optional<RenderOptions> render;  // frames stored when set
  int workers = 1;
  std::string out_dir;
  // Give up (ig::Error, no output) after this many attempts per requested
  // episode: an expert that rarely succeeds is a bug to report, not to
  // paper over with endless retries.
  int64_t max_attempts_per_demo = 10;
};

struct StyleStats {
  int64_t tried = 0, succeeded = 0;
  double rate() const { return tried ? static_cast<double>(succeeded) / static_cast<double>(tried) : 0.0; }
};

struct GenerationResult {
  std::string h5_path;
  int64_t episodes = 0;
  int64_t attempts = 0;  // seeds consumed in order (first attempts..last kept)
  std::map<std::string, StyleStats> styles;
  double seconds = 0;
};

// Checks options (unknown task or style, num <= 0, workers < 1, bad render
// size, unwritable out_dir) before any work; then generates. Any failure is
// an ig::Error and leaves no output file.
GenerationResult generate_demos(const GenerationOptions& opt);

// The schedule generate_demos uses for these options.
SeedSchedule seed_schedule(const GenerationOptions& opt);

}  // namespace ig::sim
