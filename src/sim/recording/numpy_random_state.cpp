#include "sim/recording/numpy_random_state.h"

namespace ig::sim {

double NumpyRandomState::random_sample() {
  const uint32_t a = mt_() >> 5, b = mt_() >> 6;
  return (a * 67108864.0 + b) / 9007199254740992.0;
}

}  // namespace ig::sim
