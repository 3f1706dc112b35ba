#pragma once
// libhdf5 on this system is the serial build, which is NOT thread-safe: two
// threads inside the library at once corrupt its global state. Every HDF5
// call in the project therefore holds this one process-wide lock.
//
// The lock is recursive so helpers that take it may call each other. Taking
// it the first time also switches off HDF5's own error-stack printing
// (H5Eset_auto): failures are reported as one ig::Error instead.
#include <mutex>

namespace ig {

std::recursive_mutex& h5_mutex();

using H5Lock = std::unique_lock<std::recursive_mutex>;
inline H5Lock h5_lock() { return H5Lock(h5_mutex()); }

}  // namespace ig
