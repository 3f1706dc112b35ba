// `infoground clip encode --weights PATH (--text T ... | --image FILE ...) [--json]`:
// token ids and CLIP embeddings (unnormalised, as OpenAI's encode_text /
// encode_image return them), for checking a model against a reference.
// Plain output: one line per input with its ids (texts), the embedding's
// norm and first values. --json: {"model": ..., "texts": [{text, ids,
// embedding}], "images": [{file, embedding}], "logits_per_image": [[...]]}.
#include <torch/torch.h>

#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>

#include "cli/command.h"
#include "cli/command_group.h"
#include "clip/weights/clip_loader.h"
#include "clip/image/clip_preprocess.h"
#include "clip/image/png_image.h"
#include "core/error.h"
#include "core/runtime.h"
#include "nn/compute_threads.h"

namespace {

struct EncodeArgs {
  std::string weights, vocab;
  std::vector<std::string> texts, images;
  bool json = false, no_truncate = false;
};

std::vector<double> row(const torch::Tensor& t) {
  const torch::Tensor c = t.to(torch::kFloat64).contiguous();
  return std::vector<double>(c.data_ptr<double>(), c.data_ptr<double>() + c.numel());
}

void run(const EncodeArgs& a) {
  if (a.texts.empty() && a.images.empty()) ig::fail("clip encode", "give at least one --text or --image");
  ig::nn::set_compute_threads(ig::num_threads());
  torch::InferenceMode guard;
  auto clip = ig::clip::load_clip(a.weights, a.vocab);
  const auto& cfg = clip.model->cfg;
  nlohmann::json out = {{"weights", a.weights}, {"format", clip.format}, {"architecture", cfg.describe()},
                        {"logit_scale", clip.model->logit_scale.exp().item<double>()}};
  torch::Tensor text_emb, image_emb;
  if (!a.texts.empty()) {
    torch::Tensor tokens = torch::empty({static_cast<int64_t>(a.texts.size()), cfg.context_length}, torch::kInt64);
    std::vector<std::vector<int64_t>> ids;
    for (size_t i = 0; i < a.texts.size(); ++i) {
      ids.push_back(clip.tokenizer.tokenize(a.texts[i], cfg.context_length, !a.no_truncate));
      tokens[static_cast<int64_t>(i)].copy_(torch::tensor(ids.back()));
    }
    text_emb = clip.model->encode_text(tokens);
    out["texts"] = nlohmann::json::array();
    for (size_t i = 0; i < a.texts.size(); ++i) {
      std::vector<int64_t> nz;
      for (int64_t id : ids[i])
        if (id != 0) nz.push_back(id);
      out["texts"].push_back({{"text", a.texts[i]}, {"ids", nz}, {"embedding", row(text_emb[static_cast<int64_t>(i)])}});
    }
  }
  if (!a.images.empty()) {
    const int64_t R = cfg.image_resolution;
    torch::Tensor batch = torch::empty({static_cast<int64_t>(a.images.size()), 3, R, R});
    for (size_t i = 0; i < a.images.size(); ++i)
      batch[static_cast<int64_t>(i)].copy_(ig::clip::preprocess_image(ig::clip::read_png_rgb(a.images[i]), R));
    image_emb = clip.model->encode_image(batch);
    out["images"] = nlohmann::json::array();
    for (size_t i = 0; i < a.images.size(); ++i)
      out["images"].push_back({{"file", a.images[i]}, {"embedding", row(image_emb[static_cast<int64_t>(i)])}});
  }
  if (text_emb.defined() && image_emb.defined()) {
    const torch::Tensor im = image_emb / image_emb.norm(2, 1, true), tx = text_emb / text_emb.norm(2, 1, true);
    const torch::Tensor logits = clip.model->logit_scale.exp() * torch::matmul(im, tx.t());
    out["logits_per_image"] = nlohmann::json::array();
    for (int64_t i = 0; i < logits.size(0); ++i) out["logits_per_image"].push_back(row(logits[i]));
  }
  if (a.json) {
    std::printf("%s\n", out.dump(1).c_str());
    return;
  }
  std::printf("%s (%s): %s\n", a.weights.c_str(), clip.format.c_str(), cfg.describe().c_str());
  auto summary = [](const std::vector<double>& e) {
    double n2 = 0;
    for (double x : e) n2 += x * x;
    std::string s = "norm " + std::to_string(std::sqrt(n2)) + " [";
    for (size_t j = 0; j < e.size() && j < 4; ++j) s += (j ? ", " : "") + std::to_string(e[j]);
    return s + (e.size() > 4 ? ", ...]" : "]");
  };
  for (const auto& t : out.value("texts", nlohmann::json::array())) {
    std::string ids;
    for (const auto& id : t["ids"]) ids += (ids.empty() ? "" : " ") + std::to_string(id.get<int64_t>());
    std::printf("text \"%s\": ids %s; embedding %s\n", t["text"].get<std::string>().c_str(), ids.c_str(),
                summary(t["embedding"].get<std::vector<double>>()).c_str());
  }
  for (const auto& im : out.value("images", nlohmann::json::array()))
    std::printf("image %s: embedding %s\n", im["file"].get<std::string>().c_str(),
                summary(im["embedding"].get<std::vector<double>>()).c_str());
  if (out.contains("logits_per_image"))
    for (size_t i = 0; i < out["logits_per_image"].size(); ++i) {
      std::string l;
      for (const auto& x : out["logits_per_image"][i]) l += (l.empty() ? "" : " ") + std::to_string(x.get<double>());
      std::printf("logits image %zu: %s\n", i, l.c_str());
    }
}

void setup(CLI::App& app) {
  auto a = std::make_shared<EncodeArgs>();
  auto* group = ig::cli::command_group(app, "clip", "Native CLIP: check a model's tokens and embeddings");
  auto* sub = group->add_subcommand("encode", "Print token ids and CLIP embeddings of texts and/or PNG images");
  sub->add_option("--weights", a->weights, "CLIP weights: .safetensors, OpenAI .pt archive or Hugging Face folder")
      ->required();
  sub->add_option("--vocab", a->vocab, "bpe_simple_vocab_16e6.txt.gz (default: next to the weights)");
  sub->add_option("--text", a->texts, "text(s) to encode");
  sub->add_option("--image", a->images, "PNG image(s) to encode");
  sub->add_flag("--json", a->json, "print JSON");
  sub->add_flag("--no-truncate", a->no_truncate, "texts over the context length are an error (default: truncated)");
  sub->callback([a] { run(*a); });
}

}  // namespace

IG_REGISTER_COMMAND(setup);
