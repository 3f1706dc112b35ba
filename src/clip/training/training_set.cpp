#include "clip/training/training_set.h"

#include <atomic>
#include <mutex>
#include <thread>

#include "captions/episode_captioner.h"
#include "clip/image/clip_frames.h"
#include "clip/image/clip_preprocess.h"
#include "core/error.h"
#include "core/seeded_random.h"
#include "data/demo_file.h"

namespace ig::clip {

uint64_t caption_seed(uint64_t seed, int64_t file, int64_t epoch) {
  return splitmix64(seed ^
                    splitmix64(static_cast<uint64_t>(file) * 0x100000001ULL + splitmix64(static_cast<uint64_t>(epoch))));
}

struct TrainingSet::Impl {
  struct File {
    std::unique_ptr<DemoReader> reader;
    std::vector<std::unique_ptr<Episode>> episodes;  // with observations (captions)
    std::vector<std::unique_ptr<captions::EpisodeCaptioner>> captioners;
    std::string source;
  };
  std::vector<File> files;
};

TrainingSet::TrainingSet(const std::vector<std::string>& paths, const std::string& camera, int64_t R, int64_t every,
                         int threads, const std::function<void(int64_t, int64_t)>& on_episode)
    : impl_(std::make_unique<Impl>()), image_size_(R) {
  if (paths.empty()) fail("--demos", "at least one demo file is needed");
  if (every < 1) fail("--every", "must be at least 1");
  // Everything that can be wrong with an input is found before any work.
  struct Job {
    int32_t file, episode;
    int64_t first_pair;
  };
  std::vector<Job> jobs;
  for (size_t f = 0; f < paths.size(); ++f) {
    Impl::File file;
    file.reader = std::make_unique<DemoReader>(paths[f]);
    const DemoReader& r = *file.reader;
    if (r.size() == 0) fail(paths[f], "episodes", "the file holds no episodes");
    file.source = EpisodeFrames(r, camera, static_cast<int>(R)).source();
    for (int64_t i = 0; i < r.size(); ++i) {
      file.episodes.push_back(std::make_unique<Episode>(r.read(i)));
      file.captioners.push_back(std::make_unique<captions::EpisodeCaptioner>(r, *file.episodes.back()));
      const int64_t n = file.captioners.back()->frames();
      jobs.push_back({static_cast<int32_t>(f), static_cast<int32_t>(i), static_cast<int64_t>(frames_.size())});
      for (int64_t t = 0; t < n; t += every) frames_.push_back({static_cast<int32_t>(f), static_cast<int32_t>(i), static_cast<int32_t>(t)});
      if ((n - 1) % every != 0) frames_.push_back({static_cast<int32_t>(f), static_cast<int32_t>(i), static_cast<int32_t>(n - 1)});
    }
    tasks_.push_back(r.task());
    impl_->files.push_back(std::move(file));
  }
  images_ = Array<uint8_t>({size(), R, R, 3});

  // One frame source (and simulator) per thread and file; episodes are
  // claimed in order, each writes only its own rows: the same bytes for
  // any thread count.
  std::atomic<size_t> next{0};
  std::atomic<int64_t> done{0};
  std::mutex error_mu;
  std::string error;
  auto worker = [&] {
    std::vector<std::unique_ptr<EpisodeFrames>> sources(impl_->files.size());
    for (size_t j; (j = next.fetch_add(1)) < jobs.size();) {
      const Job& job = jobs[j];
      try {
        auto& src = sources[static_cast<size_t>(job.file)];
        if (!src) src = std::make_unique<EpisodeFrames>(*impl_->files[job.file].reader, camera, static_cast<int>(R));
        const Array<uint8_t> frames = src->read(job.episode);
        const int64_t H = frames.dim(1), W = frames.dim(2);
        for (int64_t k = job.first_pair; k < size() && frames_[k].file == job.file && frames_[k].episode == job.episode; ++k) {
          Array<uint8_t> img({H, W, 3});
          std::copy_n(frames.row(frames_[k].frame), H * W * 3, img.data.data());
          const Array<uint8_t> small = resize_center_crop(img, R);
          std::copy_n(small.data.data(), R * R * 3, images_.data.data() + k * R * R * 3);
        }
      } catch (const std::exception& e) {
        std::lock_guard<std::mutex> lock(error_mu);
        if (error.empty()) error = e.what();
        next = jobs.size();
      }
      const int64_t d = ++done;
      if (on_episode) on_episode(d, static_cast<int64_t>(jobs.size()));
    }
  };
  std::vector<std::thread> pool;
  for (int t = 1; t < std::max(1, threads); ++t) pool.emplace_back(worker);
  worker();
  for (auto& t : pool) t.join();
  if (!error.empty()) throw Error(error);
}

TrainingSet::~TrainingSet() = default;

std::string TrainingSet::caption(int64_t k, uint64_t seed, int64_t epoch) const {
  const TrainingFrame& f = at(k);
  return impl_->files[f.file].captioners[f.episode]->caption(f.frame, caption_seed(seed, f.file, epoch));
}

int64_t TrainingSet::episodes() const {
  int64_t n = 0;
  for (const auto& f : impl_->files) n += static_cast<int64_t>(f.episodes.size());
  return n;
}

std::string TrainingSet::frame_source(int32_t file) const { return impl_->files[file].source; }

}  // namespace ig::clip
