#pragma once
// A guard for libhdf5 1.10's global heap reader. Variable-length strings
// (our string attributes) live in "global heap collections" (signature
// GCOL). libhdf5 walks a collection's objects by their sizes without
// checking that each step moves on: a free-space object of size 0 makes
// H5Aread spin for ever in H5HG_read, and an object larger than its
// collection makes it read past it. It has no in-process time limit, so
// the walk is done here first, the same way, and a collection it could not
// finish is a one-line error instead (docs/reliability.md, Fuzzing).
#include <hdf5.h>

#include <string>

namespace ig::h5 {

// Checks every global heap collection in the file `file` (open, at `path`)
// before a variable-length value is read from it; throws ig::Error naming
// `path`, `field` and the collection's byte offset. Collections libhdf5
// itself refuses (another version, a size past the end of the file) are
// left to it: they give an error, not a hang.
void check_global_heaps(hid_t file, const std::string& path, const std::string& field);

}  // namespace ig::h5
