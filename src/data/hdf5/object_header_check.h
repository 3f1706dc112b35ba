#pragma once
// A guard for libhdf5 1.10's object header reader: it allocates a header
// chunk's size, as the file gives it, before it reads the chunk, so a
// corrupt size (a v1 header's first chunk, a continuation message's
// length, a v2 header's first chunk; the length libhdf5 decodes from past
// a continuation message too short to hold one) is a request for up to 4 GiB (2^64
// bytes for a continuation) before the error it then reports. libFuzzer
// stops there as out of memory; a machine without overcommit, or under a
// memory limit, would too. So the chunks are checked against the file's
// size first, and one that runs past its end is a one-line error
// (docs/reliability.md, Fuzzing). Structures libhdf5 itself refuses (an
// unknown version, a superblock not at byte 0) are left to it.
#include <hdf5.h>

#include <cstdint>
#include <functional>
#include <string>

#include "data/hdf5/hdf5_bytes.h"

namespace ig::h5 {

// One message of an object header: its type, where it starts (its
// message header) and its data.
struct HeaderMessage {
  uint16_t type = 0;
  unsigned flags = 0;  // bit 1: shared (the data is a reference to the message elsewhere)
  uint64_t at = 0;
  const unsigned char* data = nullptr;
  uint64_t size = 0;
};

// Calls visit for every message of the object header (version 1, or 2:
// "OHDR") at absolute byte `header` and of its continuation chunks, in file
// order, until visit returns false. Throws ig::Error naming `path` and
// `field` where a chunk runs past the end of the file or a continuation
// message is too short for the address and length libhdf5 decodes from it
// regardless. Returns false,
// visiting nothing, where there is no header of either version there.
bool for_each_message(FileBytes& bytes, const FormatSizes& sizes, uint64_t header, const std::string& path,
                      const std::string& field, const std::function<bool(const HeaderMessage&)>& visit);

// Checks the object header at absolute byte `header`: that every chunk
// fits in the file, and that every datatype message (a dataset's type)
// holds the description it claims: libhdf5 decodes member names, values
// and nested types by the description alone, reading past the message
// otherwise.
void check_object_header(FileBytes& bytes, const FormatSizes& sizes, uint64_t header, const std::string& path,
                         const std::string& field);

// Before H5Fopen: what libhdf5 sizes from the superblock at byte 0 while
// opening: a version 0/1 superblock's driver information block, and the
// root group's header.
void check_root_object_header(const std::string& path);

// Before H5Gopen2 / H5Dopen2 / H5Oget_info_by_name of loc/name (a hard
// link): the header it names, in the file loc belongs to (errors name that
// file as it was opened).
void check_child_object_header(hid_t loc, const std::string& name);

// Before libhdf5 looks up, opens or reads any attribute of `owner` (a
// group or dataset, open, in the file at `path`), every attribute message
// of its header:
// - its name, datatype, dataspace and data (values x the datatype's size)
//   must fit in the message: libhdf5 copies them out by the sizes the
//   message gives, unchecked (heap read overflows in H5Aexists, found by
//   fuzz_scores);
// - its datatype's description must hold what it claims (member names
//   with their NULs, values, nested types: an enumeration claiming 511
//   members in 20 bytes had libhdf5 strdup names off the chunk, found by
//   fuzz_scores);
// - a variable-length value (a string) claims its length and its elements'
//   size, and libhdf5 allocates length x size while converting it, before
//   it finds the heap object shorter (the fuzzer's: 10 GB, all of it
//   touched, from a 10 KB file): more bytes than the whole file is refused.
// One-line errors. Attributes in dense storage (a fractal heap, for headers
// with many attributes; none of ours or ManiSkill's) are left to libhdf5.
void check_attributes(hid_t owner, const std::string& path);

}  // namespace ig::h5
