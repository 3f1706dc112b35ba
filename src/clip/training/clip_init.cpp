#include "clip/training/clip_init.h"

#include <cmath>

#include "clip/model/vision_transformer.h"

namespace ig::clip {

namespace {
void init_transformer(TransformerImpl& t, int64_t width) {
  const double layers = static_cast<double>(t.resblocks->size());
  const double attn_std = std::pow(width, -0.5), proj_std = attn_std * std::pow(2 * layers, -0.5),
               fc_std = std::pow(2.0 * width, -0.5);
  for (const auto& m : *t.resblocks) {
    auto* b = m->as<ResidualAttentionBlockImpl>();
    torch::nn::init::normal_(b->attn->in_proj_weight, 0, attn_std);
    torch::nn::init::zeros_(b->attn->in_proj_bias);
    torch::nn::init::normal_(b->attn->out_proj->weight, 0, proj_std);
    torch::nn::init::zeros_(b->attn->out_proj->bias);
    torch::nn::init::normal_(b->mlp->c_fc->weight, 0, fc_std);
    torch::nn::init::normal_(b->mlp->c_proj->weight, 0, proj_std);
  }
}
}  // namespace

void initialize_for_training(ClipModelImpl& m) {
  torch::NoGradGuard no_grad;
  const ClipConfig& c = m.cfg;
  torch::nn::init::normal_(m.token_embedding->weight, 0, 0.02);
  torch::nn::init::normal_(m.positional_embedding, 0, 0.01);
  init_transformer(*m.transformer, c.transformer_width);
  torch::nn::init::normal_(m.text_projection, 0, std::pow(c.transformer_width, -0.5));
  m.logit_scale.fill_(std::log(1 / 0.07));
  if (auto* v = dynamic_cast<VisionTransformer*>(m.visual.get())) {
    const double scale = std::pow(c.vision_width, -0.5);
    v->class_embedding.normal_(0, 1).mul_(scale);
    v->positional_embedding.normal_(0, 1).mul_(scale);
    v->proj.normal_(0, 1).mul_(scale);
    init_transformer(*v->transformer, c.vision_width);
  }
  for (auto& p : m.parameters()) p.set_requires_grad(true);
}

}  // namespace ig::clip
