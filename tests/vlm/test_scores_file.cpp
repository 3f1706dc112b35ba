// Scores files: round trip, every validation error of the issue (shape
// mismatch with demos or spec, NaN/Inf, K > T, empty demos), and the
// `precomputed` provider reading files written by h5py (an outside VLM).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <map>
#include <utility>
#include <vector>

#include "../support/corrupt_global_heap.h"
#include "../support/corrupt_object_header.h"
#include "../support/corrupt_symbol_table.h"
#include "core/error.h"
#include "vlm/scores_file.h"
#include "toy_demos.h"

using ig::toy::error_of;

namespace {

ig::ConceptSpec toy_spec(int K = 5, int M = 3) {
  ig::ConceptSpec s;
  s.task = "PickCube";
  const auto ev = ig::toy::events();
  for (int k = 0; k < K; ++k) {
    ig::Concept c;
    c.description = "concept " + std::to_string(k);
    for (int m = 0; m < M; ++m) c.paraphrases.push_back("c" + std::to_string(k) + " p" + std::to_string(m));
    c.event = ev[k % 5];
    s.concepts.push_back(c);
  }
  return s;
}

// Scores shaped for the toy demos 0..n-1, f = a recognisable function of (i,k,m,t).
ig::Scores toy_scores(int n, int K = 5, int M = 3) {
  ig::Scores s;
  int64_t Tmax = 0;
  for (int i = 0; i < n; ++i) Tmax = std::max(Tmax, ig::toy::toy_episode(i).ep.length() + 1);
  s.scores = ig::Array<float>({n, K, M, Tmax}, 0.f);
  for (int i = 0; i < n; ++i) {
    s.lengths.push_back(static_cast<int32_t>(ig::toy::toy_episode(i).ep.length() + 1));
    for (int k = 0; k < K; ++k)
      for (int m = 0; m < M; ++m)
        for (int64_t t = 0; t < Tmax; ++t) s.series(i, k, m)[t] = 0.2f + 0.001f * (i + 10 * k + 100 * m) + 1e-4f * t;
  }
  s.vlm = "test";
  return s;
}

std::vector<int64_t> toy_lengths(int n) {
  std::vector<int64_t> T;
  for (int i = 0; i < n; ++i) T.push_back(ig::toy::toy_episode(i).ep.length());
  return T;
}

bool has(const std::string& msg, const std::string& part) { return msg.find(part) != std::string::npos; }

int python(const std::string& code, const std::string& dir) {
  const std::string py = dir + "/make.py";
  std::ofstream(py) << code;
  return std::system(("/usr/bin/python3 " + py).c_str());
}

}  // namespace

TEST(ScoresFile, RoundTrip) {
  ig::toy::Scratch d("scores_rt");
  ig::Scores s = toy_scores(3);
  s.image_embeddings = ig::Array<float>({3, s.Tmax(), 4}, 0.5f);
  s.text_embeddings = ig::Array<float>({5, 3, 4}, 0.25f);
  s.demos = "d.h5", s.concepts = "c.json", s.preset = "medium", s.seed = 7, s.logit_scale = 50, s.frame_stride = 2;
  ig::write_scores(d / "s.h5", s);
  const ig::Scores r = ig::read_scores(d / "s.h5");
  EXPECT_EQ(r.scores.shape, s.scores.shape);
  EXPECT_EQ(r.scores.data, s.scores.data);
  EXPECT_EQ(r.lengths, s.lengths);
  EXPECT_EQ(r.image_embeddings.shape, s.image_embeddings.shape);
  EXPECT_EQ(r.text_embeddings.data, s.text_embeddings.data);
  EXPECT_EQ(r.vlm, "test");
  EXPECT_EQ(r.demos, "d.h5");
  EXPECT_EQ(r.concepts, "c.json");
  EXPECT_EQ(r.preset, "medium");
  EXPECT_EQ(r.seed, 7);
  EXPECT_EQ(r.logit_scale, 50);
  EXPECT_EQ(r.frame_stride, 2);
  EXPECT_NO_THROW(ig::validate_scores_against(r, "s.h5", toy_lengths(3), 5, 3));
}

TEST(ScoresFile, MismatchWithDemosOrSpecNamesTheDimension) {
  const ig::Scores s = toy_scores(3);
  auto err = [&](std::vector<int64_t> T, int K, int M) {
    return error_of([&] { ig::validate_scores_against(s, "s.h5", T, K, M); });
  };
  EXPECT_TRUE(has(err(toy_lengths(4), 5, 3), "s.h5: scores: dimension N")) << err(toy_lengths(4), 5, 3);
  EXPECT_TRUE(has(err(toy_lengths(3), 4, 3), "dimension K"));
  EXPECT_TRUE(has(err(toy_lengths(3), 5, 10), "dimension M"));
  auto T = toy_lengths(3);
  T[1] += 1;
  EXPECT_TRUE(has(err(T, 5, 3), "lengths[1]")) << err(T, 5, 3);
  EXPECT_TRUE(has(err({}, 5, 3), "no episodes"));
}

TEST(ScoresFile, KLargerThanTrajectory) {
  ig::Scores s;
  s.scores = ig::Array<float>({1, 5, 1, 4}, 0.2f);
  s.lengths = {4};
  const std::string e = error_of([&] { ig::validate_scores_against(s, "s.h5", {3}, 5, 1); });
  EXPECT_TRUE(has(e, "K = 5 key states cannot fit in trajectory 0")) << e;
}

TEST(ScoresFile, NanOrInfNamesTrajectoryAndConcept) {
  ig::toy::Scratch d("scores_nan");
  ig::Scores s = toy_scores(3);
  s.series(2, 4, 1)[7] = std::numeric_limits<float>::quiet_NaN();
  std::string e = error_of([&] { ig::write_scores(d / "s.h5", s); });
  EXPECT_TRUE(has(e, "trajectory 2, concept 4, paraphrase 1: frame 7 is NaN")) << e;
  s.series(2, 4, 1)[7] = std::numeric_limits<float>::infinity();
  e = error_of([&] { ig::validate_scores(s, "s.h5"); });
  EXPECT_TRUE(has(e, "is infinite")) << e;
  // Padding may hold anything.
  s.series(2, 4, 1)[7] = 0.2f;
  s.series(0, 0, 0)[s.Tmax() - 1] = std::numeric_limits<float>::quiet_NaN();
  ASSERT_LT(s.lengths[0], s.Tmax());
  EXPECT_NO_THROW(ig::validate_scores(s, "s.h5"));
}

TEST(ScoresFile, BrokenFilesAreClearErrors) {
  ig::toy::Scratch d("scores_broken");
  std::ofstream(d / "junk.h5") << "not hdf5";
  EXPECT_TRUE(has(error_of([&] { ig::read_scores(d / "junk.h5"); }), "not a readable HDF5 file"));
  EXPECT_TRUE(has(error_of([&] { ig::read_scores(d / "missing.h5"); }), "missing.h5"));
  ASSERT_EQ(python("import h5py, numpy as np\n"
                   "with h5py.File('" + d / "nover.h5" + "', 'w') as f:\n"
                   "    f['scores'] = np.zeros((1,1,1,3), 'f4')\n",
                   d.path.string()),
            0);
  EXPECT_TRUE(has(error_of([&] { ig::read_scores(d / "nover.h5"); }), "version"));
}

// A string attribute's value lives in a global heap collection ("GCOL").
// One whose free-space object claims 0 bytes made libhdf5's H5Aread loop
// for ever (a fuzzer finding, docs/reliability.md); it is a one-line error.
TEST(ScoresFile, ACorruptGlobalHeapIsAnErrorNotAHang) {
  ig::toy::Scratch d("scores_gcol");
  ig::write_scores(d / "s.h5", toy_scores(2));
  const int64_t at = ig::test::corrupt_global_heap(d / "s.h5");
  ASSERT_GE(at, 0);
  const std::string e = error_of([&] { ig::read_scores(d / "s.h5"); });
  EXPECT_TRUE(has(e, d / "s.h5")) << e;
  EXPECT_TRUE(has(e, "corrupt global heap collection at byte " + std::to_string(at))) << e;
  EXPECT_EQ(e.find('\n'), std::string::npos) << e;
  // Run 7's: the collection's size 2^64 - 1, which libhdf5 would allocate
  ig::write_scores(d / "size.h5", toy_scores(2));
  const int64_t size_at = ig::test::corrupt_global_heap(d / "size.h5", ig::test::HeapPart::kCollectionSize);
  ASSERT_GE(size_at, 0);
  const std::string s = error_of([&] { ig::read_scores(d / "size.h5"); });
  EXPECT_TRUE(has(s, "size.h5: string attributes: corrupt global heap collection at byte " + std::to_string(size_at) +
                         ": a size of 18446744073709551615 bytes (libhdf5 would try to allocate it)"))
      << s;
  EXPECT_EQ(s.find('\n'), std::string::npos) << s;
}

// The root group's symbol table, checked before its links are looked up
// as the demo reader checks it (data/hdf5/symbol_table_check.h): Run 7's
// fuzz_scores input had the root's local heap claim a data segment of
// 2^54 bytes, which libhdf5 allocated (H5Lexists -> H5HL_protect).
TEST(ScoresFile, ACorruptRootSymbolTableIsAnErrorBeforeItIsAllocated) {
  using Part = ig::test::SymbolTablePart;
  ig::toy::Scratch d("scores_stab");
  for (const auto& [part, expect] : std::vector<std::pair<Part, std::string>>{
           {Part::kHeapSize, "gives a data segment of 18446744073709551615 bytes that runs past the end of the file"},
           {Part::kHeapDataSegment, "gives the undefined address for its data segment"}}) {
    ig::write_scores(d / "s.h5", toy_scores(2));
    const int64_t at = ig::test::corrupt_symbol_table(d / "s.h5", part);
    ASSERT_GE(at, 0);
    const std::string e = error_of([&] { ig::read_scores(d / "s.h5"); });
    EXPECT_TRUE(has(e, "s.h5: /: corrupt old-style group: the local heap at byte " + std::to_string(at) + " " + expect))
        << e;
    EXPECT_EQ(e.find('\n'), std::string::npos) << e;
  }
}

// Run 7's: a compact dataset (its values inside its layout message) whose
// compact data is shorter than its values, which libhdf5 reads out of it
// regardless (a null pointer for 0 bytes). lengths written compact by
// h5py: layout message version 3, class 0, size 8 (two int32), the values.
TEST(ScoresFile, ACompactDatasetShorterThanItsValuesIsAnError) {
  ig::toy::Scratch d("scores_compact");
  const auto script = [&](const std::string& name, const std::string& patch) {
    return "import h5py, numpy as np, struct\n"
           "p = '" + (d / name) + "'\n"
           "with h5py.File(p, 'w') as f:\n"
           "    f['scores'] = np.zeros((2, 1, 1, 6), 'f4')\n"
           "    dcpl = h5py.h5p.create(h5py.h5p.DATASET_CREATE)\n"
           "    dcpl.set_layout(h5py.h5d.COMPACT)\n"
           "    space = h5py.h5s.create_simple((2,))\n"
           "    ds = h5py.h5d.create(f.id, b'lengths', h5py.h5t.STD_I32LE, space, dcpl=dcpl)\n"
           "    ds.write(h5py.h5s.ALL, h5py.h5s.ALL, np.array([6, 5], 'i4'))\n"
           "    f.attrs['version'] = np.int32(1)\n"
           "    at = h5py.h5o.get_info(f['lengths'].id).addr\n"
           "b = bytearray(open(p, 'rb').read())\n"
           "i = b.index(bytes([3, 0, 8, 0, 6, 0, 0, 0, 5, 0, 0, 0]), at)\n"
           "" + patch + "\n"
           "open(p, 'wb').write(b)\n";
  };
  const auto size = [](int n) { return "b[i + 2:i + 4] = struct.pack('<H', " + std::to_string(n) + ")"; };
  ASSERT_EQ(python(script("ok.h5", size(8)), d.path.string()), 0);
  EXPECT_EQ(ig::read_scores(d / "ok.h5").lengths, (std::vector<int>{6, 5}));
  // the size 0 or 4; 60000 (past the message); the message made version 1
  // (rank 0, class 0, 5 reserved, a 4-byte size of 0: the fuzzer's second)
  const std::vector<std::pair<std::string, std::string>> cases = {
      {size(0), ": compact data of 0 bytes for 2 values of 4 bytes"},
      {size(4), ": compact data of 4 bytes for 2 values of 4 bytes"},
      {size(60000), ": its compact data of 60000 bytes runs past its 16 bytes"},
      {"b[i:i + 12] = bytes([1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0])", ": compact data of 0 bytes for 2 values of 4 bytes"}};
  for (size_t c = 0; c < cases.size(); ++c) {
    const std::string name = "c" + std::to_string(c) + ".h5";
    ASSERT_EQ(python(script(name, cases[c].first), d.path.string()), 0);
    const std::string e = error_of([&] { ig::read_scores(d / name); });
    EXPECT_TRUE(has(e, name + ": lengths: corrupt layout message at byte ")) << e;
    EXPECT_TRUE(has(e, cases[c].second)) << e;
    EXPECT_EQ(e.find('\n'), std::string::npos) << e;
  }
}

// Run 7's last: a root whose messages libhdf5 cannot classify (here its
// symbol table message made a null message) cannot be checked, because
// libhdf5 will not say where its header is, yet libhdf5 would still decode
// its attributes on a lookup: an error before any lookup.
TEST(ScoresFile, ARootLibhdf5CannotClassifyIsAnError) {
  ig::toy::Scratch d("scores_noclass");
  ig::write_scores(d / "s.h5", toy_scores(2));
  ASSERT_GE(ig::test::corrupt_symbol_table(d / "s.h5", ig::test::SymbolTablePart::kMessageType), 0);
  const std::string e = error_of([&] { ig::read_scores(d / "s.h5"); });
  EXPECT_TRUE(has(e, "s.h5: attributes: cannot read the object header that holds them")) << e;
  EXPECT_EQ(e.find('\n'), std::string::npos) << e;
}

// A dataspace claiming more than the file holds (a fuzzer finding: the
// shape's product overflowed int64_t) is one line before any allocation.
TEST(ScoresFile, AShapeTheFileCannotHoldIsAnError) {
  ig::toy::Scratch d("scores_shape");
  ASSERT_EQ(python("import h5py, numpy as np\n"
                   "for name, shape in (('huge', (2**20, 2**20, 10, 10)), ('overflow', (2**31, 2**31, 2**31, 12))):\n"
                   "    with h5py.File('" + d / "' + name + '.h5" + "', 'w') as f:\n"
                   "        f.create_dataset('scores', shape=shape, dtype='f4', chunks=(1, 1, 1, 8))\n"
                   "        f['lengths'] = np.array([6], 'i4')\n"
                   "        f.attrs['version'] = np.int32(1)\n",
                   d.path.string()),
            0);
  for (const char* name : {"huge", "overflow"}) {
    const std::string e = error_of([&] { ig::read_scores(d / (std::string(name) + ".h5")); });
    EXPECT_TRUE(has(e, "scores: shape [")) << e;
    EXPECT_EQ(e.find('\n'), std::string::npos) << e;
  }
}

// Python that writes a small scores file at `path`, finds `lengths`' int32
// datatype message (class 0, version 1: 0x10; signed; size 4; offset 0,
// precision 32) in its own object header at byte i of its bytes b, runs
// `patch` on them and writes them back.
static std::string patch_lengths_type_script(const std::string& path, const std::string& patch) {
  return "import h5py, numpy as np, struct\n"
         "p = '" + path + "'\n"
         "with h5py.File(p, 'w') as f:\n"
         "    f['scores'] = np.zeros((1, 1, 1, 6), 'f4')\n"
         "    f['lengths'] = np.array([6], 'i4')\n"
         "    f.attrs['version'] = np.int32(1)\n"
         "    at = h5py.h5o.get_info(f['lengths'].id).addr\n"
         "b = bytearray(open(p, 'rb').read())\n"
         "i = b.index(bytes([0x10, 8, 0, 0, 4, 0, 0, 0, 0, 0, 32, 0]), at)\n"
         "" + patch + "\n"
         "open(p, 'wb').write(b)\n";
}

// What the fuzzer's out-of-memory inputs were: a value size libhdf5 would
// allocate a conversion buffer for, and an object header chunk it would
// allocate before reading: both one line first (data/hdf5/h5_io.h,
// data/hdf5/object_header_check.h).
TEST(ScoresFile, ACorruptDatatypeOrHeaderSizeIsAnErrorBeforeItIsAllocated) {
  ig::toy::Scratch d("scores_alloc");
  // lengths' int32 datatype message (class 0, version 1, signed; size 4;
  // offset 0, precision 32) in its own object header, its size made 3388997636
  ASSERT_EQ(python(patch_lengths_type_script(d / "type.h5", "b[i + 4:i + 8] = struct.pack('<I', 3388997636)"),
                   d.path.string()),
            0);
  std::string e = error_of([&] { ig::read_scores(d / "type.h5"); });
  EXPECT_TRUE(has(e, "type.h5: lengths: values of 3388997636 bytes each (corrupt datatype?)")) << e;
  EXPECT_EQ(e.find('\n'), std::string::npos) << e;

  ig::write_scores(d / "header.h5", toy_scores(2));
  const int64_t root = ig::test::root_object_header(d / "header.h5");
  ASSERT_GT(root, 0);
  const int64_t chunk = ig::test::corrupt_object_header(d / "header.h5", root, ig::test::HeaderPart::kFirstChunkSize);
  ASSERT_GE(chunk, 0);
  e = error_of([&] { ig::read_scores(d / "header.h5"); });
  EXPECT_TRUE(has(e, "header.h5: /: corrupt object header at byte " + std::to_string(root) +
                         ": a chunk of 4261412184 bytes at byte " + std::to_string(chunk) + " runs past the end"))
      << e;
  EXPECT_EQ(e.find('\n'), std::string::npos) << e;

  // Run 7's: a continuation to the undefined address, which passes
  // libhdf5's end-of-allocation check, its length then allocated
  ig::write_scores(d / "undefined.h5", toy_scores(2));
  const int64_t message =
      ig::test::corrupt_object_header(d / "undefined.h5", root, ig::test::HeaderPart::kContinuationAddress);
  ASSERT_EQ(message, root + 16);
  e = error_of([&] { ig::read_scores(d / "undefined.h5"); });
  EXPECT_TRUE(has(e, "undefined.h5: /: corrupt object header at byte " + std::to_string(root) +
                         ": the continuation message at byte " + std::to_string(message) +
                         " gives the undefined address for its chunk of 4261412184 bytes"))
      << e;
  EXPECT_EQ(e.find('\n'), std::string::npos) << e;
}

// Python that writes a small scores file at `path` (h5py puts its
// attributes in the root's version 1 header: str ones as variable-length
// strings), finds the version 1 attribute message named `name` and runs
// `patch` on its bytes `b` with, in scope, m (the message's data), t (its
// datatype) and at (its value), then writes it back; exit 1 if not found.
// more_attributes: further lines of the `with` block (indented 4).
static std::string patch_attribute_script(const std::string& path, const std::string& name, const std::string& patch,
                                          const std::string& more_attributes = "") {
  return "import h5py, numpy as np, struct, sys\n"
         "p = '" + path + "'\n"
         "with h5py.File(p, 'w') as f:\n"
         "    f['scores'] = np.zeros((1, 1, 1, 6), 'f4')\n"
         "    f['lengths'] = np.array([6], 'i4')\n"
         "    f.attrs['version'] = np.int32(1)\n"
         "    f.attrs['vlm'] = 'synthetic'\n"
         "    f.attrs['demos'] = 'demos.h5'\n" +
         more_attributes +
         "b = bytearray(open(p, 'rb').read())\n"
         "pad = lambda x: (x + 7) // 8 * 8\n"
         "nm = b'" + name + "\\0'\n"
         "i = b.find(nm)\n"
         "while i >= 0:\n"
         "    m = i - 8  # the message's data: version, reserved, name/datatype/dataspace sizes; its 8-byte header before\n"
         "    if m >= 8 and struct.unpack('<H', b[m - 8:m - 6])[0] == 12 and b[m] == 1:\n"
         "        ns, ts, ss = struct.unpack('<HHH', b[m + 2:m + 8])\n"
         "        t = m + 8 + pad(ns); at = t + pad(ts) + pad(ss)\n"
         "        " + patch + "\n"
         "        open(p, 'wb').write(b); sys.exit(0)\n"
         "    i = b.find(nm, i + 1)\n"
         "sys.exit(1)\n";
}

// The fuzzer's third: a string attribute whose size (length x the size
// of a character, both in its attribute message) is huge: libhdf5
// allocated and touched all of it (10 GB from a 10 KB file) before failing.
// Its fourth and fifth: an attribute's name size past its message, and a
// value larger than the message's data, both of which libhdf5 copies out
// regardless (heap read overflows in H5Aexists). Now one line
// first (data/hdf5/object_header_check.h).
TEST(ScoresFile, ACorruptStringSizeIsAnErrorBeforeItIsAllocated) {
  ig::toy::Scratch d("scores_vlen");
  // In vlm's attribute message: the datatype (class 9; its base type, a
  // character, sized at byte 12), then the value: the length (4), the heap
  // address and index. The fuzzer's input had the base type's size at
  // 1128726984 (x 9 characters = 10 GB).
  const std::map<std::string, std::pair<std::string, std::string>> patches = {
      {"length", {"vlm", "b[at:at + 4] = struct.pack('<I', 4026531840)"}},
      {"base", {"vlm", "b[t + 12:t + 16] = struct.pack('<I', 1128726984)"}},
      {"name", {"vlm", "b[m + 2:m + 4] = struct.pack('<H', 60000)"}},
      {"data", {"version", "b[t + 4:t + 8] = struct.pack('<I', 12)  # version's int32 made 12 bytes"}},
      {"bits", {"version", "b[t + 10:t + 12] = struct.pack('<H', 4000)  # its precision made 4000 bits"}},
      {"nul", {"vlm", "b[m + 8 + 3] = ord('x')  # vlm's NUL (its name's size is 4)"}},
      {"vsize", {"vlm", "b[t + 4:t + 8] = struct.pack('<I', 9)  # the string type's size, 16, made 9"}}};
  for (const auto& [name, patch] : patches) {
    const std::string part = name;  // a structured binding cannot be captured by the lambda below (C++17)
    ASSERT_EQ(python(patch_attribute_script(d / (part + ".h5"), patch.first, patch.second), d.path.string()), 0)
        << part;
    const std::string e = error_of([&] { ig::read_scores(d / (part + ".h5")); });
    if (part == "bits") {  // libhdf5 would convert 4000 bits of a 4-byte integer
      EXPECT_TRUE(has(e, "bits.h5: attribute version: corrupt attribute message at byte ")) << e;
      EXPECT_TRUE(has(e, ": a 4-byte number with 4000 bits from bit 0")) << e;
    } else if (part == "data") {  // libhdf5 would copy 12 bytes out of 8
      EXPECT_TRUE(has(e, "data.h5: attribute version: corrupt attribute message at byte ")) << e;
      EXPECT_TRUE(has(e, ": 1 values of 12 bytes do not fit in its 8 bytes of data")) << e;
    } else if (part == "vsize") {  // libhdf5 would copy 16 bytes out of a buffer of 9 (fuzz_scores, Run 7)
      EXPECT_TRUE(has(e, "vsize.h5: attribute vlm: corrupt attribute message at byte ")) << e;
      EXPECT_TRUE(has(e, ": a variable-length datatype of 9 bytes, not 16")) << e;
    } else if (part == "nul") {  // libhdf5 would strdup the name past its message (fuzz_scores, Run 7)
      EXPECT_TRUE(has(e, "nul.h5: attributes: corrupt attribute message at byte ")) << e;
      EXPECT_TRUE(has(e, ": its name of 4 bytes (with its NUL) has no NUL")) << e;
    } else if (part == "name") {  // libhdf5 would copy 60000 bytes of name out of a message of a few dozen
      EXPECT_TRUE(has(e, "name.h5: attributes: corrupt attribute message at byte ")) << e;
      EXPECT_TRUE(has(e, ": its name, datatype and dataspace take 60")) << e;
    } else {
      EXPECT_TRUE(has(e, part + ".h5: attribute vlm: corrupt attribute message at byte ")) << e;
      EXPECT_TRUE(has(e, part == "length" ? "a variable-length value of 4026531840 x 1 bytes, more than the whole file"
                                          : "a variable-length value of 9 x 1128726984 bytes, more than the whole file"))
          << e;
    }
    EXPECT_EQ(e.find('\n'), std::string::npos) << e;
  }
}

// The fuzzer's seventh (docs/reliability.md, Run 6): an enumeration
// datatype claiming 511 members in a 20-byte description, whose names
// libhdf5 strdups one after another off the object header's chunk (a heap
// read overflow in H5Aexists). Here an h5py bool attribute (an enumeration
// of an int8: FALSE, TRUE, names padded to 8, values 0 and 1; 38 bytes,
// 40 with the attribute message's padding)
// claims 511 members, or its second name loses its NUL; and a dataset's
// own datatype message (lengths' int32 made an enumeration) claims 511.
TEST(ScoresFile, ADatatypeClaimingMoreThanItHoldsIsAnError) {
  ig::toy::Scratch d("scores_enum");
  const std::string bool_attribute = "    f.attrs['flag'] = np.bool_(True)\n";
  const std::map<std::string, std::string> patches = {
      {"members", "b[t + 1:t + 3] = struct.pack('<H', 511)"},
      {"name", "b[t + 28:t + 36] = b'TRUEXXXX'"}};
  for (const auto& [part, patch] : patches) {
    ASSERT_EQ(python(patch_attribute_script(d / (part + ".h5"), "flag", patch, bool_attribute), d.path.string()), 0)
        << part;
    const std::string e = error_of([&] { ig::read_scores(d / (part + ".h5")); });
    EXPECT_TRUE(has(e, part + ".h5: attribute flag: corrupt attribute message at byte ")) << e;
    EXPECT_TRUE(has(e, part == "members" ? ": the name of member 2 of 511 at byte 36 runs past the datatype's 40 bytes"
                                         : ": the name of member 1 of 2 at byte 28 runs past the datatype's 40 bytes"))
        << e;
    EXPECT_EQ(e.find('\n'), std::string::npos) << e;
  }
  // the same file unpatched reads (the bool attribute is not ours: ignored)
  ASSERT_EQ(python(patch_attribute_script(d / "ok.h5", "flag", "pass", bool_attribute), d.path.string()), 0);
  EXPECT_EQ(ig::read_scores(d / "ok.h5").vlm, "synthetic");

  // lengths' int32 datatype message (class 0, version 1: 0x10; signed) made
  // class 8 with 511 members: its "base type" is the 8 bytes after
  ASSERT_EQ(python(patch_lengths_type_script(d / "dataset.h5", "b[i:i + 3] = bytes([0x18, 0xff, 0x01])"),
                   d.path.string()),
            0);
  const std::string e = error_of([&] { ig::read_scores(d / "dataset.h5"); });
  EXPECT_TRUE(has(e, "dataset.h5: lengths: corrupt datatype message at byte ")) << e;
  EXPECT_TRUE(has(e, ": the name of member 0 of 511 at byte 16 has no end inside the datatype's 16 bytes")) << e;
  EXPECT_EQ(e.find('\n'), std::string::npos) << e;
}

// The fuzzer's (Run 7): a string attribute's value names a global heap
// object its collection does not hold, which libhdf5 looks up in the
// collection's table unchecked (SEGV in H5HG_read); and one whose object
// is longer than the value's length, which libhdf5 would copy whole into
// a buffer of that length (a heap write overflow). vlm's value is
// "synthetic": length 9, then the collection's address and the index.
TEST(ScoresFile, AStringNamingAHeapObjectItCannotHoldIsAnError) {
  ig::toy::Scratch d("scores_gref");
  const std::map<std::string, std::pair<std::string, std::string>> patches = {
      {"index", {"b[at + 12:at + 16] = struct.pack('<I', 99)", "names object 99 of the collection at byte "}},
      {"free", {"b[at + 12:at + 16] = struct.pack('<I', 0)", "names object 0 of the collection at byte "}},
      {"short", {"b[at:at + 4] = struct.pack('<I', 2)", ", whose 9 bytes are more than the value's 2"}}};
  for (const auto& [part, patch] : patches) {
    ASSERT_EQ(python(patch_attribute_script(d / (part + ".h5"), "vlm", patch.first), d.path.string()), 0) << part;
    const std::string e = error_of([&] { ig::read_scores(d / (part + ".h5")); });
    EXPECT_TRUE(has(e, part + ".h5: attribute vlm: corrupt global heap reference: the value names object ")) << e;
    EXPECT_TRUE(has(e, patch.second)) << e;
    if (part != "short") EXPECT_TRUE(has(e, ", which has no such object")) << e;
    EXPECT_EQ(e.find('\n'), std::string::npos) << e;
  }
}

// A variable-length string whose heap address is 0 reads as a null
// pointer (a "null string"), which HDF5's C++ Attribute::read gave to
// strlen (fuzz_scores: SEGV); it is "".
TEST(ScoresFile, ANullVariableLengthStringIsEmptyNotACrash) {
  ig::toy::Scratch d("scores_null_str");
  ASSERT_EQ(python(patch_attribute_script(d / "n.h5", "vlm", "b[at + 4:at + 12] = bytes(8)  # the value's heap address"),
                   d.path.string()),
            0);
  const ig::Scores s = ig::read_scores(d / "n.h5");
  EXPECT_EQ(s.vlm, "");
  EXPECT_EQ(s.demos, "demos.h5");
}

TEST(ScoresFile, EmptyDemoFileIsRejected) {
  ig::toy::Scratch d("scores_empty");
  std::string e = error_of([&] {
    ig::DemoWriter w(d / "empty.h5", ig::toy::env_info());
    w.commit();
    const ig::DemoReader r(d / "empty.h5");
    ig::import_precomputed_scores(d / "whatever.h5", r, toy_spec());
  });
  EXPECT_TRUE(has(e, "no episodes") || has(e, "empty")) << e;
}

TEST(Precomputed, ScoresFromAnOutsideFile) {
  ig::toy::Scratch d("pre_scores");
  ig::toy::write_toy_demos(d / "demos.h5", 3);
  const ig::DemoReader demos(d / "demos.h5");
  const auto T = toy_lengths(3);
  const int64_t Tf = *std::max_element(T.begin(), T.end()) + 1 + 5;  // extra padding, dropped on import
  // f[i,k,m,t] = i + k/10 + m/100 + t/1000, written in float64 by h5py
  ASSERT_EQ(python("import h5py, numpy as np\n"
                   "i,k,m,t = np.meshgrid(np.arange(3), np.arange(5), np.arange(3), np.arange(" + std::to_string(Tf) +
                       "), indexing='ij')\n"
                   "with h5py.File('" + d / "blip.h5" + "', 'w') as f:\n"
                   "    f['scores'] = i + k/10 + m/100 + t/1000\n"
                   "    f.attrs['vlm'] = 'blip2'\n"
                   "    f.attrs['logit_scale'] = 50.0\n",
                   d.path.string()),
            0);
  const ig::Scores s = ig::import_precomputed_scores(d / "blip.h5", demos, toy_spec());
  EXPECT_EQ(s.vlm, "blip2");
  EXPECT_EQ(s.logit_scale, 50.0);
  EXPECT_EQ(s.Tmax(), Tf - 5);
  EXPECT_EQ(s.lengths[2], T[2] + 1);
  EXPECT_NEAR(s.series(2, 3, 1)[17], 2 + 0.3 + 0.01 + 0.017, 1e-6);

  // Wrong K for the spec -> error naming the shapes.
  const std::string e = error_of([&] { ig::import_precomputed_scores(d / "blip.h5", demos, toy_spec(4, 3)); });
  EXPECT_TRUE(has(e, "blip.h5: scores: shape [3,5,3,")) << e;
  EXPECT_TRUE(has(e, "K=4")) << e;
}

TEST(Precomputed, EmbeddingsGiveDotProducts) {
  ig::toy::Scratch d("pre_emb");
  ig::toy::write_toy_demos(d / "demos.h5", 2);
  const ig::DemoReader demos(d / "demos.h5");
  const auto T = toy_lengths(2);
  const int64_t Tf = *std::max_element(T.begin(), T.end()) + 1;
  ASSERT_EQ(python("import h5py, numpy as np\n"
                   "rng = np.random.default_rng(0)\n"
                   "img = rng.standard_normal((2," + std::to_string(Tf) + ",6)).astype('f4')\n"
                   "txt = rng.standard_normal((5,3,6)).astype('f4')\n"
                   "with h5py.File('" + d / "emb.h5" + "', 'w') as f:\n"
                   "    f['image_embeddings'] = img\n"
                   "    f['text_embeddings'] = txt\n"
                   "    f['reference'] = np.einsum('itd,kmd->ikmt', img.astype('f8'), txt.astype('f8'))\n",
                   d.path.string()),
            0);
  const ig::Scores s = ig::import_precomputed_scores(d / "emb.h5", demos, toy_spec());
  ASSERT_TRUE(s.has_embeddings());
  EXPECT_EQ(s.vlm, "precomputed");
  // numpy's einsum is the reference: read it back through the scores path.
  ASSERT_EQ(python("import h5py, numpy as np\n"
                   "with h5py.File('" + d / "emb.h5" + "') as f, h5py.File('" + d / "ref.h5" + "', 'w') as g:\n"
                   "    g['scores'] = f['reference'][()]\n",
                   d.path.string()),
            0);
  const ig::Scores ref = ig::import_precomputed_scores(d / "ref.h5", demos, toy_spec());
  for (int i = 0; i < 2; ++i)
    for (int k = 0; k < 5; ++k)
      for (int m = 0; m < 3; ++m)
        for (int t = 0; t < s.lengths[i]; ++t)
          ASSERT_NEAR(s.series(i, k, m)[t], ref.series(i, k, m)[t], 1e-5) << i << k << m << t;
}

TEST(Precomputed, MissingDatasetsAndShortFiles) {
  ig::toy::Scratch d("pre_bad");
  ig::toy::write_toy_demos(d / "demos.h5", 2);
  const ig::DemoReader demos(d / "demos.h5");
  ASSERT_EQ(python("import h5py, numpy as np\n"
                   "with h5py.File('" + d / "none.h5" + "', 'w') as f:\n"
                   "    f['other'] = np.zeros(3)\n"
                   "with h5py.File('" + d / "short.h5" + "', 'w') as f:\n"
                   "    f['scores'] = np.zeros((2,5,3,10), 'f4')\n",
                   d.path.string()),
            0);
  std::string e = error_of([&] { ig::import_precomputed_scores(d / "none.h5", demos, toy_spec()); });
  EXPECT_TRUE(has(e, "expected a dataset 'scores'")) << e;
  e = error_of([&] { ig::import_precomputed_scores(d / "short.h5", demos, toy_spec()); });
  EXPECT_TRUE(has(e, "short.h5: T: the file has 10 frames")) << e;
}
