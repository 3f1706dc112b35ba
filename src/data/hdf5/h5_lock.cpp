#include "data/hdf5/h5_lock.h"

#include <hdf5.h>

namespace ig {

std::recursive_mutex& h5_mutex() {
  static std::recursive_mutex mu;
  // Silence the default error handler once, under the lock, before any
  // other HDF5 call can run (function-local statics initialise once).
  static const bool silenced = [] {
    std::lock_guard<std::recursive_mutex> g(mu);
    H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
    return true;
  }();
  (void)silenced;
  return mu;
}

}  // namespace ig
