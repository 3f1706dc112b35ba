// Demonstration generation throughput and storage (bench/bench_demos.cpp):
// demos per minute for 1 and 2 workers, without and with 128x128 frames,
// bytes on disk per demo and per frame. All rows run in this one process,
// side by side, so the ratios compare like with like.
//
// Env: BENCH_DEMOS_NUM (default 6) demos per configuration.
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <thread>

#include "core/progress.h"
#include "core/runtime.h"
#include "data/demo_file.h"
#include "data/demo_summary.h"
#include "data/hdf5/h5_io.h"
#include "data/hdf5/h5_lock.h"
#include "sim/experts/expert.h"
#include "sim/recording/demo_generation.h"

namespace fs = std::filesystem;

int main() {
  ig::tune_malloc();
  ig::Progress::set_quiet(true);
  const int64_t num = std::getenv("BENCH_DEMOS_NUM") ? std::atoll(std::getenv("BENCH_DEMOS_NUM")) : 6;
  const fs::path root = fs::temp_directory_path() / ("bench_demos_" + std::to_string(getpid()));
  fs::remove_all(root);

  struct Row {
    std::string task;
    int workers;
    int render;
    ig::sim::GenerationResult res;
    int64_t h5_bytes = 0, json_bytes = 0, frames = 0;
    double frame_bytes = 0;
  };
  std::vector<Row> rows;
  for (const std::string task : {"PickCube", "StackCube"})
    for (int render : {0, 128})
      for (int workers : {1, 2}) {
        ig::sim::GenerationOptions o;
        o.task = task;
        o.num = num;
        o.seed = 0;
        o.workers = workers;
        if (render) o.render = ig::sim::RenderOptions{render, render, "base_camera"};
        o.out_dir = (root / (task + "_" + std::to_string(render) + "_" + std::to_string(workers))).string();
        Row r{task, workers, render, ig::sim::generate_demos(o)};
        r.h5_bytes = static_cast<int64_t>(fs::file_size(r.res.h5_path));
        r.json_bytes = static_cast<int64_t>(fs::file_size(ig::demo_json_path(r.res.h5_path)));
        if (render) {
          const nlohmann::json s = ig::summarize_demos(ig::DemoReader(r.res.h5_path));
          const auto& c = s["frames"]["cameras"]["base_camera"];
          r.frames = c["frames"].get<int64_t>();
          r.frame_bytes = c["bytes_per_frame"].get<double>();
        }
        rows.push_back(std::move(r));
      }

  std::printf("%lld successful demos per row, seeds from 0, all styles cycled; %u hardware threads.\n\n",
              static_cast<long long>(num), std::thread::hardware_concurrency());
  std::printf("| task | frames | workers | demos/min | speed-up vs 1 worker | attempts | bytes/demo (.h5) | bytes/demo (.json) | bytes/frame (deflate) | raw bytes/frame |\n");
  std::printf("| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |\n");
  for (size_t i = 0; i < rows.size(); ++i) {
    const Row& r = rows[i];
    const double dpm = 60.0 * static_cast<double>(r.res.episodes) / r.res.seconds;
    const Row& one = rows[i - (r.workers == 2 ? 1 : 0)];
    const double dpm1 = 60.0 * static_cast<double>(one.res.episodes) / one.res.seconds;
    char fb[64] = "-", raw[64] = "-";
    if (r.render) {
      std::snprintf(fb, sizeof fb, "%.0f", r.frame_bytes);
      std::snprintf(raw, sizeof raw, "%d", r.render * r.render * 3);
    }
    std::printf("| %s | %s | %d | %.1f | %.2fx | %lld | %lld | %lld | %s | %s |\n", r.task.c_str(),
                r.render ? (std::to_string(r.render) + "x" + std::to_string(r.render)).c_str() : "none", r.workers, dpm,
                dpm / dpm1, static_cast<long long>(r.res.attempts), static_cast<long long>(r.h5_bytes / r.res.episodes),
                static_cast<long long>(r.json_bytes / r.res.episodes), fb, raw);
  }
  std::printf("\nExpert raw success rate per style (first row of each task, %lld kept):\n\n", static_cast<long long>(num));
  std::printf("| task | style | tried | succeeded | rate |\n| --- | --- | --- | --- | --- |\n");
  for (const Row& r : rows) {
    if (r.workers != 1 || r.render) continue;
    for (const auto& [name, st] : r.res.styles)
      std::printf("| %s | %s | %lld | %lld | %.1f%% |\n", r.task.c_str(), name.c_str(), static_cast<long long>(st.tried),
                  static_cast<long long>(st.succeeded), 100.0 * st.rate());
  }

  // Why deflate level 4 for frames: bytes per frame and write/read speed of
  // one rendered episode's frames, chunked one frame per chunk as
  // DemoWriter stores them, at several levels, side by side.
  const ig::sim::RenderOptions ro{128, 128, "base_camera"};
  const ig::sim::ExpertRun run = ig::sim::run_expert("PickCube", ig::sim::expert_styles("PickCube").front(), 0,
                                                     nlohmann::json::object(), &ro);
  const ig::Array<uint8_t>& frames = run.episode.frames;
  const int64_t nf = frames.dim(0);
  std::printf("\nFrame compression, one PickCube episode (%lld frames of 128x128x3, one frame per chunk):\n\n",
              static_cast<long long>(nf));
  std::printf("| deflate level | bytes/frame | ratio to raw | write frames/s | read frames/s |\n| --- | --- | --- | --- | --- |\n");
  fs::create_directories(root);
  for (int level : {0, 1, 4, 6, 9}) {
    const std::string path = (root / ("frames_" + std::to_string(level) + ".h5")).string();
    auto lock = ig::h5_lock();
    const int reps = 3;
    double write_s = 0, read_s = 0;
    int64_t bytes = 0;
    for (int rep = 0; rep < reps; ++rep) {
      auto t0 = std::chrono::steady_clock::now();
      {
        ig::h5::Handle f(H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT));
        const auto& sh = frames.shape;
        ig::h5::write_dataset(f.get(), "frames", H5T_NATIVE_UINT8, H5T_STD_U8LE, sh, frames.data.data(), path,
                              {{1, sh[1], sh[2], sh[3]}, level});
        ig::h5::Handle d(H5Dopen2(f.get(), "frames", H5P_DEFAULT));
        bytes = ig::h5::storage_bytes(d.get());
      }
      auto t1 = std::chrono::steady_clock::now();
      {
        ig::h5::Handle f(H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT));
        ig::Array<uint8_t> back = ig::h5::read_uint8(f.get(), "frames", path, "");
        if (back.data != frames.data) std::printf("(read back differs at level %d)\n", level);
      }
      auto t2 = std::chrono::steady_clock::now();
      write_s += std::chrono::duration<double>(t1 - t0).count();
      read_s += std::chrono::duration<double>(t2 - t1).count();
    }
    const double per = static_cast<double>(bytes) / static_cast<double>(nf);
    std::printf("| %d%s | %.0f | %.3f | %.0f | %.0f |\n", level, level == 4 ? " (DemoWriter)" : "", per,
                per / (128.0 * 128 * 3), reps * nf / write_s, reps * nf / read_s);
  }
  fs::remove_all(root);
  return 0;
}
