#pragma once
// What every command does first for the files it will write, before any
// work: refuse an output that is one of its inputs (writing it would destroy
// the input), check the output's directory is writable, and take the output
// lock (core/files/output_lock.h) for the whole run. Holding the lock, it also
// removes temporary files a killed earlier run left (.NAME.tmp.<pid>; see
// remove_stale_temporaries).
#include <string>
#include <vector>

#include "core/files/output_lock.h"

namespace ig {

struct NamedPath {
  std::string flag;  // the option that names it, e.g. "--out", "--demos"
  std::string path;
};

// What an output is: a file written whole, or a directory the run fills
// (a policy model: checkpoints and metadata). A directory output may exist
// already (a run to resume); its parent directories are created.
enum class OutputKind { file, directory };

class OutputClaim {
 public:
  // outputs: what the run writes (an .h5 and its .json count as two); the
  // lock is taken on the first (for a directory, .DIR.lock beside it).
  // Inputs with an empty path are skipped. Throws ig::Error naming the
  // option and the path.
  OutputClaim(const std::vector<NamedPath>& outputs, const std::vector<NamedPath>& inputs,
              OutputKind kind = OutputKind::file);

 private:
  OutputLock lock_;
};

// True if a and b name the same file (also through links or "./" spellings);
// either may not exist yet.
bool same_file(const std::string& a, const std::string& b);

// Removes .NAME.tmp.* beside `target`, and the temporaries of the state a run
// keeps beside it (..NAME.resume.json.tmp.<pid>, and .FILE.tmp.<pid> inside
// .NAME.resume/); call only while holding its lock. (Inside a directory
// output the claim removes every .FILE.tmp.<pid>.)
void remove_stale_temporaries(const std::string& target);

}  // namespace ig
