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

#include <cstdint>
#include <string>

#include "data/hdf5/hdf5_bytes.h"

namespace ig::h5 {

// Checks every global heap collection in the file `file` (open, at `path`)
// before a variable-length value is read from it; throws ig::Error naming
// `path`, `field` and the collection's byte offset. Collections libhdf5
// itself refuses (another version, a size past the end of the file) are
// left to it: they give an error, not a hang.
void check_global_heaps(hid_t file, const std::string& path, const std::string& field);

// Checks one variable-length value's reference (its collection's address,
// relative to the file's base, and its object's index) before libhdf5
// reads it (H5HG_read): libhdf5 looks the index up in the collection's
// object table unchecked, an index it does not hold reading out of that
// table or through a null pointer (fuzz_scores, Run 7: SEGV), and copies
// the object, whatever its size, into a buffer of the value's length x
// its element size (`most` bytes). Throws ig::Error naming `path` and
// `field` for an index the collection does not hold (0 is its free space)
// or an object larger than `most`. A collection libhdf5 refuses itself
// (no signature, another version, past the end of the file) is left to it.
void check_global_heap_object(FileBytes& bytes, const FormatSizes& sizes, uint64_t address, uint64_t index,
                              uint64_t most, const std::string& path, const std::string& field);

}  // namespace ig::h5
