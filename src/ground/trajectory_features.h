#pragma once
// KSL-Net's inputs, made from per-trajectory arrays (method.md §2, paper
// A.4): observations standardised per dimension over all trajectories, then
// every trajectory (and its f^c rows, and its image embeddings when the VLM
// provides them) resampled to one common length T; the concept embeddings.
// Indices found at length T are mapped back to each trajectory's own length.
//
// Length normalisation (A.4) is data/length_normalize.h's: interpolate to
// the shortest length (default), truncate to the shortest, or reflect-pad
// to the longest. Or none (`own_length`): every trajectory keeps its own
// frames, zero-padded to the longest (T = max L_i), for KSL-Net's conv head;
// indices are then already at each trajectory's own length.
#include <torch/torch.h>

#include <cstdint>
#include <string>
#include <vector>

#include "data/array.h"
#include "data/length_normalize.h"

namespace ig::ground {

// Per trajectory, at its own length L_i = T_i + 1 frames.
struct RawGroundingInputs {
  std::vector<Array<float>> obs;               // [L_i, S]
  std::vector<Array<float>> fc;                // [K, L_i] enhanced compatibility f^c
  std::vector<Array<float>> image_embeddings;  // [L_i, E] each, or empty (no embeddings)
  Array<float> concept_embeddings;             // [K, P] (rescaled to unit RMS), or empty: one-hot of k (P = K)
};

struct TrajectoryFeatures {
  torch::Tensor features;  // [N, T, Q] standardised obs, then standardised image embeddings if any
  torch::Tensor states;    // [N, T, S] standardised obs (the information-boost states)
  torch::Tensor fc;        // [N, K, T] f^c resampled, each row rescaled to mean 1 ("relative to uniform")
  torch::Tensor concepts;  // [K, P]
  std::vector<int64_t> lengths;  // L_i
  int64_t T = 0;
  LengthStrategy mode = LengthStrategy::Interpolate;
  bool own_length = false;  // no resampling: row t of trajectory i is its frame t, zero past L_i
  bool one_hot_concepts = false;
  int64_t N() const { return static_cast<int64_t>(lengths.size()); }
  int64_t K() const { return concepts.size(0); }
};

// Validates shapes and finiteness (ig::Error naming `where` and the
// trajectory) and builds the tensors.
TrajectoryFeatures build_trajectory_features(const RawGroundingInputs& raw, LengthStrategy mode,
                                             const std::string& where = "inputs", bool own_length = false);

// A normalised index of trajectory i mapped to its own rows (the identity,
// rounded and clamped, when data.own_length).
int64_t own_row(const TrajectoryFeatures& data, int64_t i, double t);

}  // namespace ig::ground
