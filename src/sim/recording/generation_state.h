#pragma once
// Resumable state of `demos generate` (sim/recording/demo_generation.h): the episodes
// kept so far, saved as they come in small demo-file parts beside the output
//
//   DIR/.NAME.h5.resume/job.json            the options that made the parts
//   DIR/.NAME.h5.resume/part_<k0>.h5/.json  episodes kept from attempts [k0, k1)
//
// Each part is written atomically (a demo-file pair with its own pair id),
// so a run killed at any moment leaves only whole parts. The same command
// run again reads them back and continues at attempt k1 of the last one;
// the final file is always assembled from the parts, so a resumed run and
// an uninterrupted one write the same bytes. Other options than job.json's
// start afresh (the old parts are removed).
#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace ig::sim {

struct GenerationPart {
  std::string h5_path;
  int64_t first_attempt = 0, end_attempt = 0;  // attempts [first, end) whose kept episodes it holds
  int64_t episodes = 0;
};

class GenerationState {
 public:
  // `job`: every option that changes the output. Reads the parts a killed
  // run left (if its job matches), else clears the state folder.
  GenerationState(const std::string& output_h5, const nlohmann::json& job);

  const std::vector<GenerationPart>& parts() const { return parts_; }
  int64_t next_attempt() const { return parts_.empty() ? 0 : parts_.back().end_attempt; }
  int64_t episodes() const;
  // Where the part starting at attempt k0 goes (write it with DemoWriter,
  // recording "attempts": {"first": k0, "end": k1} with set_meta), then add().
  std::string part_path(int64_t first_attempt) const;
  void add(const GenerationPart& part) { parts_.push_back(part); }
  // After the final file is in place.
  void remove();

 private:
  std::string dir_;
  std::vector<GenerationPart> parts_;
};

}  // namespace ig::sim
