#include "core/files/output_claim.h"

#include <unistd.h>

#include <filesystem>

#include "core/error.h"
#include "core/paths.h"

namespace fs = std::filesystem;

namespace ig {

bool same_file(const std::string& a, const std::string& b) {
  std::error_code ec;
  if (fs::exists(a, ec) && fs::exists(b, ec)) return fs::equivalent(a, b, ec);
  const fs::path ca = fs::weakly_canonical(a, ec), cb = fs::weakly_canonical(b, ec);
  return !ca.empty() && ca == cb;
}

// An AtomicFile temporary's name: "." + the file's name + ".tmp." + a pid.
static bool is_temporary_name(const std::string& n) {
  const auto at = n.rfind(".tmp.");
  if (n.size() < 2 || n[0] != '.' || at == std::string::npos || at == 0 || at + 5 == n.size()) return false;
  return n.find_first_not_of("0123456789", at + 5) == std::string::npos;
}

static bool starts_with(const std::string& s, const std::string& prefix) { return s.rfind(prefix, 0) == 0; }

// The temporaries (.FILE.tmp.<pid>) inside a directory output, e.g. a
// checkpoint a killed `policy train` was writing, or inside the state
// directory a run keeps beside a file output (only while holding the lock).
static void remove_stale_temporaries_inside(const std::string& dir) {
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir, ec))
    if (e.is_regular_file(ec) && is_temporary_name(e.path().filename().string())) fs::remove(e.path(), ec);
}

void remove_stale_temporaries(const std::string& target) {
  const fs::path p(target);
  const fs::path dir = p.parent_path().empty() ? fs::path(".") : p.parent_path();
  const std::string own = fs::path(hidden_beside(target, ".tmp.")).filename().string();  // AtomicFile's names
  // The temporaries of what a run keeps beside the output (hidden_beside:
  // .NAME.resume.json is written through ..NAME.resume.json.tmp.<pid>).
  const std::string kept = "." + fs::path(hidden_beside(target, ".")).filename().string();
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir, ec)) {
    const std::string n = e.path().filename().string();
    if (starts_with(n, own) || (starts_with(n, kept) && is_temporary_name(n))) fs::remove(e.path(), ec);
  }
  // Inside the state directory kept beside it (.NAME.resume/: `score`'s
  // per-trajectory embeddings, `ground`'s training state, `demos
  // generate`'s parts), a file a killed run was writing.
  remove_stale_temporaries_inside(hidden_beside(target, ".resume"));
}

static void check_writable(const NamedPath& out) {
  if (out.path.empty()) fail(out.flag, "an output path is required");
  const fs::path p(out.path);
  const std::string dir = p.parent_path().empty() ? "." : p.parent_path().string();
  std::error_code ec;
  if (fs::is_directory(out.path, ec)) fail(out.path, "", out.flag + " names a directory, expected a file to write");
  if (!fs::is_directory(dir, ec)) fail(out.path, "", "output directory " + dir + " does not exist");
  if (access(dir.c_str(), W_OK) != 0) fail(out.path, "", "output directory " + dir + " is not writable");
  if (fs::exists(out.path, ec) && access(out.path.c_str(), W_OK) != 0 && access(dir.c_str(), W_OK) != 0)
    fail(out.path, "", "exists and cannot be replaced");
}

// A model directory: "m/" and "m" name the same one; it may exist (a run to
// resume) but not as a file, and its parents are created.
static void normalise_directory(NamedPath& out) {
  if (out.path.empty()) fail(out.flag, "an output directory is required");
  fs::path dir = fs::path(out.path).lexically_normal();
  if (dir.filename().empty()) dir = dir.parent_path();
  out.path = dir.string();
}

static void prepare_directory(const NamedPath& out) {
  const fs::path dir(out.path);
  std::error_code ec;
  if (fs::exists(dir, ec) && !fs::is_directory(dir, ec))
    fail(out.path, "", out.flag + " names a file, expected a directory to write");
  if (dir.has_parent_path()) fs::create_directories(dir.parent_path(), ec);
  const std::string parent = dir.has_parent_path() ? dir.parent_path().string() : ".";
  if (!fs::is_directory(parent, ec)) fail(out.path, "", "cannot create its parent directory " + parent);
  if (access(parent.c_str(), W_OK) != 0) fail(out.path, "", "parent directory " + parent + " is not writable");
  if (fs::exists(dir, ec) && access(dir.c_str(), W_OK) != 0) fail(out.path, "", "exists and is not writable");
}

OutputClaim::OutputClaim(const std::vector<NamedPath>& given, const std::vector<NamedPath>& inputs, OutputKind kind) {
  if (given.empty()) return;
  std::vector<NamedPath> outputs = given;
  if (kind == OutputKind::directory)
    for (auto& out : outputs) normalise_directory(out);
  for (const auto& out : outputs) {
    for (const auto& in : inputs)
      if (!in.path.empty() && same_file(out.path, in.path))
        fail(out.flag, out.path + " is also the " + in.flag + " input " + in.path +
                           "; writing it would destroy the input (choose another output path)");
    for (const auto& other : outputs)
      if (&other != &out && same_file(out.path, other.path))
        fail(out.flag, out.path + " is also the " + other.flag + " output");
    if (kind == OutputKind::file) check_writable(out);
    else prepare_directory(out);
  }
  lock_ = OutputLock(outputs.front().path);
  for (const auto& out : outputs) {
    if (kind == OutputKind::file) remove_stale_temporaries(out.path);
    else remove_stale_temporaries_inside(out.path);  // a checkpoint cut short
  }
}

}  // namespace ig
