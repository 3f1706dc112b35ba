#pragma once
// `infoground score --vlm clip`: CLIP compatibility scores for a demo file
// and a concept spec (docs/clip.md, docs/format-scores.md).
//   image embeddings psi(I_t) for every frame: stored frames
//     (DemoReader::read_frames), or frames re-rendered by replay
//     (sim/recording/replay.h) when the file stores none;
//   text embeddings psi(mu_km) for every paraphrase;
//   f[i,k,m,t] = <psi(I_t)/|psi(I_t)|, psi(mu_km)/|psi(mu_km)|>.
// Frames are embedded in batches with LibTorch's intra-op threads.
// Stride s: only frames 0, s, 2s, ... and the last are embedded; the
// normalised embeddings of the frames between are linearly interpolated,
// so their f is the linear interpolation of f (f is linear in the image
// embedding).
// Cache: with a cache directory, each finished trajectory's embeddings go
// to <dir>/traj_<i>.safetensors (atomically) tagged with the weights
// fingerprint, the demo file's fingerprint, the episode id, stride and
// resolution; a later run with the same tags reuses them, so an
// interrupted run continues where it stopped.
#include <string>

#include "clip/weights/clip_loader.h"
#include "clip/clip_provider.h"

namespace ig::clip {

class ClipScorer : public CompatibilityProvider {
 public:
  explicit ClipScorer(ClipScorerOptions opt);
  std::string name() const override;  // "clip:<weights file stem>"
  Scores compute(const DemoReader& demos, const ConceptSpec& spec) override;
  const ClipScorerStats& stats() const { return stats_; }
  LoadedClip& clip() { return clip_; }

  // Normalised embeddings [n, D] of preprocessed images / token rows.
  torch::Tensor embed_images(const Array<uint8_t>& frames, const std::vector<int64_t>& which);
  torch::Tensor embed_texts(const std::vector<std::string>& texts);

 private:
  ClipScorerOptions opt_;
  LoadedClip clip_;
  ClipScorerStats stats_;
};

}  // namespace ig::clip
