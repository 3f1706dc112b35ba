#include "clip/clip_scorer.h"

#include <ATen/Parallel.h>

#include <filesystem>

#include "clip/image/clip_frames.h"
#include "clip/image/clip_preprocess.h"
#include "clip/weights/safetensors_file.h"
#include "core/files/atomic_file.h"
#include "core/error.h"
#include "core/progress.h"
#include "core/runtime.h"
#include "sim/world/env.h"
#include "sim/recording/replay.h"
#include "nn/compute_threads.h"

namespace ig::clip {

namespace fs = std::filesystem;

namespace {

// Frame indices embedded at stride s over n frames: 0, s, 2s, ..., n-1.
std::vector<int64_t> strided_frames(int64_t n, int stride) {
  std::vector<int64_t> idx;
  for (int64_t t = 0; t < n; t += stride) idx.push_back(t);
  if (idx.back() != n - 1) idx.push_back(n - 1);
  return idx;
}

// Embeddings of every frame from those at `idx`: linear in between.
torch::Tensor interpolate_rows(const torch::Tensor& at, const std::vector<int64_t>& idx, int64_t n) {
  torch::Tensor out = torch::empty({n, at.size(1)}, torch::kFloat32);
  for (size_t j = 0; j < idx.size(); ++j) {
    out[idx[j]] = at[static_cast<int64_t>(j)];
    if (j + 1 == idx.size()) break;
    const int64_t a = idx[j], b = idx[j + 1];
    for (int64_t t = a + 1; t < b; ++t) {
      const double w = static_cast<double>(t - a) / static_cast<double>(b - a);
      out[t] = at[static_cast<int64_t>(j)] * (1 - w) + at[static_cast<int64_t>(j + 1)] * w;
    }
  }
  return out;
}

}  // namespace

ClipScorer::ClipScorer(ClipScorerOptions opt) : opt_(std::move(opt)) {
  if (opt_.batch < 1) fail("--batch", "must be at least 1");
  if (opt_.stride < 1) fail("--stride", "must be at least 1");
  if (opt_.weights.empty()) fail("--weights", "--vlm clip needs --weights PATH (safetensors, OpenAI .pt or a Hugging Face folder)");
  clip_ = load_clip(opt_.weights, opt_.vocab);
}

std::unique_ptr<CompatibilityProvider> make_clip_provider(const ClipScorerOptions& opt) {
  return std::make_unique<ClipScorer>(opt);
}

std::string ClipScorer::name() const {
  fs::path p(opt_.weights);
  if (p.filename().empty()) p = p.parent_path();
  return "clip:" + p.stem().string();
}

torch::Tensor ClipScorer::embed_images(const Array<uint8_t>& frames, const std::vector<int64_t>& which) {
  torch::InferenceMode guard;
  const int64_t R = clip_.model->cfg.image_resolution, n = static_cast<int64_t>(which.size());
  const int64_t H = frames.dim(1), W = frames.dim(2);
  std::vector<torch::Tensor> out;
  for (int64_t b0 = 0; b0 < n; b0 += opt_.batch) {
    const int64_t nb = std::min<int64_t>(opt_.batch, n - b0);
    // Decode/resize/normalise on LibTorch's worker threads, without torch
    // calls there (InferenceMode is per thread).
    torch::Tensor batch = torch::empty({nb, 3, R, R}, torch::kFloat32);
    float* dst = batch.data_ptr<float>();
    at::parallel_for(0, nb, 1, [&](int64_t a, int64_t e) {
      for (int64_t j = a; j < e; ++j) {
        Array<uint8_t> img({H, W, 3});
        std::copy_n(frames.row(which[b0 + j]), H * W * 3, img.data.data());
        normalize_image_into(resize_center_crop(img, R), dst + j * 3 * R * R);
      }
    });
    torch::Tensor emb = clip_.model->encode_image(batch);
    out.push_back(emb / emb.norm(2, 1, true));
    stats_.frames_embedded += nb;
  }
  return torch::cat(out, 0);
}

torch::Tensor ClipScorer::embed_texts(const std::vector<std::string>& texts) {
  torch::InferenceMode guard;
  const int64_t ctx = clip_.model->cfg.context_length;
  std::vector<torch::Tensor> out;
  for (size_t b0 = 0; b0 < texts.size(); b0 += static_cast<size_t>(opt_.batch)) {
    const size_t nb = std::min(texts.size() - b0, static_cast<size_t>(opt_.batch));
    torch::Tensor tokens = torch::empty({static_cast<int64_t>(nb), ctx}, torch::kInt64);
    for (size_t j = 0; j < nb; ++j) {
      const auto ids = clip_.tokenizer.tokenize(texts[b0 + j], ctx, true);
      tokens[static_cast<int64_t>(j)].copy_(torch::tensor(ids));
    }
    torch::Tensor emb = clip_.model->encode_text(tokens);
    out.push_back(emb / emb.norm(2, 1, true));
  }
  return torch::cat(out, 0);
}

Scores ClipScorer::compute(const DemoReader& demos, const ConceptSpec& spec) {
  torch::InferenceMode guard;
  ig::nn::set_compute_threads(num_threads());
  const int64_t N = demos.size(), K = spec.K(), M = spec.M();
  const int64_t R = clip_.model->cfg.image_resolution;
  stats_ = {};

  std::vector<std::string> texts;
  for (const auto& c : spec.concepts)
    for (const auto& p : c.paraphrases) texts.push_back(p);
  const torch::Tensor text_emb = embed_texts(texts);  // [K*M, D]
  const int64_t D = text_emb.size(1);

  // Frames: stored, else replayed, from the camera the model was trained
  // on when it names one; neither -> one clear error up front.
  std::string camera = opt_.camera;
  if (camera.empty() && clip_.metadata.count("camera")) camera = clip_.metadata.at("camera");
  const EpisodeFrames source(demos, camera, opt_.render_size > 0 ? opt_.render_size : static_cast<int>(R));

  std::string demos_id;
  if (!opt_.cache_dir.empty()) {
    ensure_writable_dir(opt_.cache_dir);
    demos_id = file_fingerprint(demos.path());
  }

  std::vector<torch::Tensor> image_emb(static_cast<size_t>(N));
  std::vector<int32_t> lengths(static_cast<size_t>(N));
  Progress progress("clip score", N, "traj");
  for (int64_t i = 0; i < N; ++i) {
    const Episode ep = demos.read(i, false);
    const int64_t n = ep.length() + 1;
    lengths[i] = static_cast<int32_t>(n);
    const std::map<std::string, std::string> tags = {
        {"weights", clip_.weights_id},       {"demos", demos_id},
        {"episode_id", std::to_string(ep.episode_id)}, {"stride", std::to_string(opt_.stride)},
        {"frames", std::to_string(n)},        {"resolution", std::to_string(R)},
        {"render", source.source()}};
    const std::string cache_file =
        opt_.cache_dir.empty() ? "" : (fs::path(opt_.cache_dir) / ("traj_" + std::to_string(i) + ".safetensors")).string();
    if (!cache_file.empty() && fs::exists(cache_file)) {
      try {
        auto c = read_safetensors(cache_file);
        if (c.metadata == tags && c.tensors.count("image_embeddings") &&
            c.tensors["image_embeddings"].sizes() == torch::IntArrayRef({n, D})) {
          image_emb[i] = c.tensors["image_embeddings"];
          ++stats_.trajectories_from_cache;
          progress.advance();
          continue;
        }
      } catch (const Error&) {
        // A damaged cache entry is recomputed and overwritten.
      }
    }
    const Array<uint8_t> frames = source.read(i);
    const auto idx = strided_frames(n, opt_.stride);
    image_emb[i] = interpolate_rows(embed_images(frames, idx), idx, n);
    ++stats_.trajectories_computed;
    if (!cache_file.empty()) write_safetensors(cache_file, {{"image_embeddings", image_emb[i]}}, tags);
    progress.advance();
    if (opt_.on_trajectory_done) opt_.on_trajectory_done(i);
  }
  progress.finish();

  int64_t Tmax = 0;
  for (int32_t l : lengths) Tmax = std::max<int64_t>(Tmax, l);
  Scores s;
  s.vlm = name();
  s.logit_scale = clip_.model->logit_scale.exp().item<double>();
  s.frame_stride = opt_.stride;
  s.lengths = lengths;
  s.scores = Array<float>({N, K, M, Tmax}, 0.f);
  s.image_embeddings = Array<float>({N, Tmax, D}, 0.f);
  s.text_embeddings = Array<float>({K, M, D});
  std::copy_n(text_emb.contiguous().data_ptr<float>(), K * M * D, s.text_embeddings.data.data());
  for (int64_t i = 0; i < N; ++i) {
    const int64_t n = lengths[i];
    const torch::Tensor e = image_emb[i].contiguous();
    std::copy_n(e.data_ptr<float>(), n * D, s.image_embeddings.data.data() + i * Tmax * D);
    const torch::Tensor f = torch::matmul(text_emb, e.t()).contiguous();  // [K*M, n]
    for (int64_t km = 0; km < K * M; ++km)
      std::copy_n(f.data_ptr<float>() + km * n, n, s.scores.data.data() + (i * K * M + km) * Tmax);
  }
  return s;
}

}  // namespace ig::clip
