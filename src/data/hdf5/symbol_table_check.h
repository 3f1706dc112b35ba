#pragma once
// A guard for libhdf5 1.10's reader of old-style groups, the ones h5py
// writes by default (ManiSkill2's files): a group's "symbol table" message
// names a v1 B-tree of its links and a local heap of their names. Where one
// of the addresses libhdf5 follows from there is the undefined address (all
// bits set) it reads through a null pointer (H5HL_protect ->
// H5F__accum_read, SEGV) instead of failing; any other bad address is an
// error it reports. So the addresses are walked here first, the same way,
// and an undefined one is a one-line error (docs/reliability.md, Fuzzing).
#include <hdf5.h>

#include <string>

namespace ig::h5 {

// Checks the group `group` (open, in the file at `path`) before its links
// are listed or looked up: the symbol table message's B-tree and heap, the
// heap's data segment, and every child of every B-tree node. Throws
// ig::Error naming `path`, `field` and the byte offset of the structure
// that names the undefined address. New-style groups (links in the object
// header, libver "latest", our own files) and structures libhdf5 itself
// refuses (another version, a wrong signature) are left to it.
void check_symbol_table(hid_t group, const std::string& path, const std::string& field);

}  // namespace ig::h5
