// CLIP throughput on this machine: a full-size ViT-B/32 (random weights of
// the real shapes; speed does not depend on the values) encoding 224x224
// images at several batch sizes and 77-token texts, beside the FLOPs each
// achieves and the machine's float32 matrix-multiply peak (torch::mm of
// large square matrices) measured in the same run. Prints markdown tables.
#include <torch/torch.h>

#include <chrono>
#include <cstdio>

#include "clip/model/clip_model.h"
#include "core/runtime.h"
#include "nn/compute_threads.h"

namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

ig::clip::ClipConfig vit_b32() {
  ig::clip::ClipConfig c;
  c.vit = true;
  c.embed_dim = 512;
  c.image_resolution = 224;
  c.vision_layers = {12};
  c.vision_width = 768;
  c.vision_patch_size = 32;
  c.vision_heads = 12;
  c.context_length = 77;
  c.vocab_size = 49408;
  c.transformer_width = 512;
  c.transformer_heads = 8;
  c.transformer_layers = 12;
  return c;
}

// Multiply-adds x 2 of one transformer layer over L tokens of width W:
// q,k,v,out projections 4 L W^2, MLP 8 L W^2, scores and weighted sum 2 L^2 W.
double transformer_flops(double L, double W, double layers) { return 2 * layers * (12 * L * W * W + 2 * L * L * W); }

double image_flops(const ig::clip::ClipConfig& c) {
  const double g = static_cast<double>(c.image_resolution / c.vision_patch_size), W = static_cast<double>(c.vision_width);
  const double patch = 2 * g * g * 3 * c.vision_patch_size * c.vision_patch_size * W;
  return patch + transformer_flops(g * g + 1, W, static_cast<double>(c.vision_layers[0])) + 2 * W * c.embed_dim;
}

double text_flops(const ig::clip::ClipConfig& c) {
  const double W = static_cast<double>(c.transformer_width);
  return transformer_flops(static_cast<double>(c.context_length), W, static_cast<double>(c.transformer_layers)) +
         2 * W * c.embed_dim;
}

// Best of `reps` timings of f (after one warm-up call).
template <typename F>
double best_time(int reps, F f) {
  f();
  double best = 1e30;
  for (int r = 0; r < reps; ++r) {
    const auto t0 = Clock::now();
    f();
    best = std::min(best, seconds_since(t0));
  }
  return best;
}

}  // namespace

int main() {
  ig::tune_malloc();
  ig::nn::set_compute_threads(ig::num_threads());
  torch::manual_seed(0);
  torch::InferenceMode guard;

  const int n = 2048;
  const torch::Tensor a = torch::randn({n, n}), b = torch::randn({n, n});
  const double t_mm = best_time(3, [&] { torch::mm(a, b); });
  const double peak = 2.0 * n * n * n / t_mm / 1e9;

  const auto cfg = vit_b32();
  ig::clip::ClipModel model(cfg);
  for (auto& p : model->parameters()) p.normal_(0, 0.02);
  model->eval();

  std::printf("# CLIP ViT-B/32 throughput (%d torch threads, float32, CPU)\n\n", at::get_num_threads());
  std::printf("matmul peak: torch::mm %dx%d in %.3f s = **%.1f GFLOP/s**\n\n", n, n, t_mm, peak);
  std::printf("image encoder: %.2f GFLOP per 224x224 image; text encoder: %.2f GFLOP per 77-token text\n\n",
              image_flops(cfg) / 1e9, text_flops(cfg) / 1e9);
  std::printf("| workload | batch | s / batch | items / s | GFLOP/s | of matmul peak |\n");
  std::printf("| --- | ---: | ---: | ---: | ---: | ---: |\n");
  for (int batch : {1, 8, 32}) {
    const torch::Tensor img = torch::randn({batch, 3, 224, 224});
    const double t = best_time(batch >= 32 ? 1 : 2, [&] { model->encode_image(img); });
    const double gf = image_flops(cfg) * batch / t / 1e9;
    std::printf("| encode_image | %d | %.3f | %.2f | %.1f | %.0f%% |\n", batch, t, batch / t, gf, 100 * gf / peak);
  }
  for (int batch : {1, 32}) {
    torch::Tensor tokens = torch::randint(1, 49406, {batch, 77}, torch::kInt64);
    tokens.select(1, 20).fill_(49407);  // an end-of-text token to pool at
    const double t = best_time(batch >= 32 ? 1 : 2, [&] { model->encode_text(tokens); });
    const double gf = text_flops(cfg) * batch / t / 1e9;
    std::printf("| encode_text | %d | %.3f | %.2f | %.1f | %.0f%% |\n", batch, t, batch / t, gf, 100 * gf / peak);
  }
  return 0;
}
