#include "core/seeded_random.h"

#include <sstream>

#include "core/error.h"

namespace ig {

std::string rng_state(const std::mt19937_64& rng) {
  std::ostringstream s;
  s << rng;
  return s.str();
}

void restore_rng_state(std::mt19937_64& rng, const std::string& state, const std::string& where) {
  std::istringstream s(state);
  std::mt19937_64 r;
  s >> r;
  if (s.fail()) fail(where, "rng_state", "is not a generator state");
  rng = r;
}

}  // namespace ig
