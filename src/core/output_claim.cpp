#include "core/output_claim.h"

#include <unistd.h>

#include <filesystem>

#include "core/error.h"

namespace fs = std::filesystem;

namespace ig {

bool same_file(const std::string& a, const std::string& b) {
  std::error_code ec;
  if (fs::exists(a, ec) && fs::exists(b, ec)) return fs::equivalent(a, b, ec);
  const fs::path ca = fs::weakly_canonical(a, ec), cb = fs::weakly_canonical(b, ec);
  return !ca.empty() && ca == cb;
}

void remove_stale_temporaries(const std::string& target) {
  const fs::path p(target);
  const fs::path dir = p.parent_path().empty() ? fs::path(".") : p.parent_path();
  const std::string prefix = "." + p.filename().string() + ".tmp.";
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir, ec))
    if (e.path().filename().string().rfind(prefix, 0) == 0) fs::remove(e.path(), ec);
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

OutputClaim::OutputClaim(const std::vector<NamedPath>& outputs, const std::vector<NamedPath>& inputs) {
  if (outputs.empty()) return;
  for (const auto& out : outputs) {
    for (const auto& in : inputs)
      if (!in.path.empty() && same_file(out.path, in.path))
        fail(out.flag, out.path + " is also the " + in.flag + " input " + in.path +
                           "; writing it would destroy the input (choose another output path)");
    for (const auto& other : outputs)
      if (&other != &out && same_file(out.path, other.path))
        fail(out.flag, out.path + " is also the " + other.flag + " output");
    check_writable(out);
  }
  lock_ = OutputLock(outputs.front().path);
  for (const auto& out : outputs) remove_stale_temporaries(out.path);
}

}  // namespace ig
