#include "clip/training/caption_retrieval.h"

#include <map>

#include "captions/episode_captioner.h"
#include "captions/task_facts.h"
#include "clip/image/clip_frames.h"
#include "clip/clip_scorer.h"
#include "clip/training/training_set.h"
#include "core/error.h"
#include "core/progress.h"
#include "core/runtime.h"
#include "nn/compute_threads.h"

namespace ig::clip {

namespace {

struct Pool {
  std::string name;
  std::vector<torch::Tensor> images, texts;
  std::vector<std::string> facts;
};

std::string facts_key(const std::vector<captions::Fact>& facts) {
  std::string s;
  for (const auto& f : facts) s += f.key() + "=" + f.value + " ";
  return s;
}

RetrievalScores score_pool(const std::string& name, const torch::Tensor& im, const torch::Tensor& tx,
                           const std::vector<std::string>& facts) {
  RetrievalScores r;
  r.pool = name;
  const int64_t n = im.size(0);
  r.pairs = n;
  const int64_t k = std::min<int64_t>(5, n);
  r.chance_top1 = 1.0 / static_cast<double>(n);
  r.chance_top5 = static_cast<double>(k) / static_cast<double>(n);
  r.facts_chance_top1 = same_facts_chance(facts, 1);
  r.facts_chance_top5 = same_facts_chance(facts, 5);
  const torch::Tensor sim = torch::matmul(im, tx.t());  // [image, text]
  auto rate = [&](const torch::Tensor& s, double& top1, double& top5, double& f1, double& f5) {
    // s [query, candidate]; the query's own candidate has the same index.
    const torch::Tensor top = std::get<1>(s.topk(k, 1)).contiguous();
    const int64_t* t = top.data_ptr<int64_t>();
    for (int64_t q = 0; q < n; ++q) {
      bool hit1 = t[q * k] == q, hit5 = false, fhit1 = facts[t[q * k]] == facts[q], fhit5 = false;
      for (int64_t j = 0; j < k; ++j) {
        hit5 = hit5 || t[q * k + j] == q;
        fhit5 = fhit5 || facts[t[q * k + j]] == facts[q];
      }
      top1 += hit1, top5 += hit5, f1 += fhit1, f5 += fhit5;
    }
    for (double* v : {&top1, &top5, &f1, &f5}) *v /= static_cast<double>(n);
  };
  rate(sim.t(), r.t2i_top1, r.t2i_top5, r.t2i_facts_top1, r.t2i_facts_top5);
  rate(sim, r.i2t_top1, r.i2t_top5, r.i2t_facts_top1, r.i2t_facts_top5);
  return r;
}

}  // namespace

double same_facts_chance(const std::vector<std::string>& facts, int64_t k) {
  const int64_t n = static_cast<int64_t>(facts.size());
  if (n == 0) return 0;
  k = std::min(k, n);
  std::map<std::string, int64_t> count;
  for (const auto& f : facts) ++count[f];
  double sum = 0;
  for (const auto& f : facts) {
    // C(n - m, k) / C(n, k) as a product, no large binomials
    const int64_t m = count[f];
    double miss = 1;
    for (int64_t j = 0; j < k; ++j) miss *= static_cast<double>(n - m - j) / static_cast<double>(n - j);
    sum += 1 - std::max(0.0, miss);
  }
  return sum / static_cast<double>(n);
}

std::vector<RetrievalScores> evaluate_retrieval(const RetrievalOptions& opt) {
  if (opt.every < 1) fail("--every", "must be at least 1");
  if (opt.demos.empty()) fail("--demos", "at least one demo file is needed");
  torch::InferenceMode guard;
  ig::nn::set_compute_threads(num_threads());
  ClipScorerOptions so;
  so.weights = opt.weights;
  so.vocab = opt.vocab;
  so.batch = opt.batch;
  ClipScorer scorer(so);
  const int64_t R = scorer.clip().model->cfg.image_resolution;
  const auto& md = scorer.clip().metadata;
  const std::string camera = md.count("camera") ? md.at("camera") : "";

  std::vector<std::unique_ptr<DemoReader>> readers;
  std::vector<std::unique_ptr<EpisodeFrames>> sources;
  int64_t episodes = 0;
  for (const auto& p : opt.demos) {
    readers.push_back(std::make_unique<DemoReader>(p));
    captions::task_captioning(readers.back()->task(), p);  // a task without captions fails before any progress line
    sources.push_back(std::make_unique<EpisodeFrames>(*readers.back(), camera, static_cast<int>(R)));
    episodes += readers.back()->size();
  }
  Progress progress("clip eval", episodes, "episode");
  std::vector<Pool> pools;
  for (size_t f = 0; f < readers.size(); ++f) {
    const DemoReader& r = *readers[f];
    Pool pool;
    pool.name = r.task();
    for (int64_t i = 0; i < r.size(); ++i) {
      const Episode ep = r.read(i);
      const captions::EpisodeCaptioner cap(r, ep);
      std::vector<int64_t> which;
      for (int64_t t = 0; t < cap.frames(); t += opt.every) which.push_back(t);
      if (which.back() != cap.frames() - 1) which.push_back(cap.frames() - 1);
      std::vector<std::string> texts;
      for (int64_t t : which) {
        texts.push_back(cap.caption(t, caption_seed(opt.seed, static_cast<int64_t>(f), 0)));
        pool.facts.push_back(facts_key(cap.facts(t)));
      }
      pool.images.push_back(scorer.embed_images(sources[f]->read(i), which));
      pool.texts.push_back(scorer.embed_texts(texts));
      progress.advance();
    }
    pools.push_back(std::move(pool));
  }
  progress.finish();
  std::vector<RetrievalScores> out;
  std::vector<torch::Tensor> all_im, all_tx;
  std::vector<std::string> all_facts;
  for (const auto& p : pools) {
    const torch::Tensor im = torch::cat(p.images), tx = torch::cat(p.texts);
    out.push_back(score_pool(p.name, im, tx, p.facts));
    all_im.push_back(im);
    all_tx.push_back(tx);
    for (const auto& f : p.facts) all_facts.push_back(p.name + ": " + f);
  }
  if (pools.size() > 1) out.push_back(score_pool("all", torch::cat(all_im), torch::cat(all_tx), all_facts));
  return out;
}

}  // namespace ig::clip
