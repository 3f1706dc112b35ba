#pragma once
// Outputs are written to a temporary file next to the target and renamed
// into place only when complete, so a failed or interrupted run never leaves
// a half-written file under the final name. The temporary file is also
// removed on SIGINT/SIGTERM (core/interrupt.h); after a SIGKILL the next run
// on the same output removes it (core/files/output_claim.h).
#include <memory>
#include <string>

#include "core/interrupt.h"

namespace ig {

class AtomicFile {
 public:
  // Checks that the target's directory exists and is writable (clear error
  // otherwise) and picks a temporary path in it.
  explicit AtomicFile(std::string target);
  ~AtomicFile();  // removes the temporary file unless commit() ran
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  const std::string& temp_path() const { return temp_; }
  const std::string& target() const { return target_; }
  void commit();  // rename(temp, target)

 private:
  std::string target_, temp_;
  bool committed_ = false;
  std::unique_ptr<RemoveOnInterrupt> remove_;
};

// Whole-file helpers built on AtomicFile.
void write_text_atomic(const std::string& path, const std::string& text);
std::string read_text(const std::string& path);  // throws ig::Error naming the file

// Creates a directory (and parents) or throws ig::Error if it cannot be
// created or written to.
void ensure_writable_dir(const std::string& dir);

}  // namespace ig
