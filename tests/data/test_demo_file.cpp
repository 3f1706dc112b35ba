// DemoWriter/DemoReader: round trips, atomicity, determinism, thread safety,
// h5py as an independent reference, real ManiSkill2 files, broken files.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <thread>

#include "core/files/atomic_file.h"
#include "core/error.h"
#include "core/files/json_file.h"
#include "data/demo_file.h"
#include "data/hdf5/h5_io.h"
#include "data/hdf5/h5_lock.h"
#include "demo_test_util.h"
#include "../support/corrupt_global_heap.h"
#include "../support/corrupt_object_header.h"
#include "../support/corrupt_symbol_table.h"
#include "../support/error_of.h"

namespace fs = std::filesystem;
using ig::test::synthetic_episode;
using ig::test::TempDir;

namespace {

using ig::test::error_of;
using ig::test::has;

const std::string kReal = std::string(IG_SHARED_DIR) + "/fixtures/real-demos/maniskill2_pickcube_v3_sim2real/trajectory.h5";
const std::string kEdge = std::string(IG_SHARED_DIR) + "/fixtures/real-demos/edge_cases/";

nlohmann::json env_info() { return {{"env_id", "PickCube-v0"}, {"max_episode_steps", 200}, {"env_kwargs", nlohmann::json::object()}}; }

// A copy of ManiSkill2's file in dir, writable (the fixture is read-only),
// for a test to corrupt: dir / "t.h5".
void copy_real_writable(const TempDir& dir) {
  fs::copy_file(kReal, dir / "t.h5");
  fs::permissions(dir / "t.h5", fs::perms::owner_write, fs::perm_options::add);
}

void write_file(const std::string& path, std::vector<ig::Episode> eps) {
  ig::DemoWriter w(path, env_info());
  for (auto& e : eps) w.append(e);
  w.commit();
}

void expect_same(const ig::Episode& a, const ig::Episode& b) {
  EXPECT_EQ(a.episode_id, b.episode_id);
  EXPECT_EQ(a.episode_seed, b.episode_seed);
  EXPECT_EQ(a.style, b.style);
  EXPECT_EQ(a.reset_kwargs, b.reset_kwargs);
  EXPECT_EQ(a.info, b.info);
  EXPECT_EQ(a.control_mode, b.control_mode);
  EXPECT_EQ(a.actions.shape, b.actions.shape);
  EXPECT_EQ(a.actions.data, b.actions.data);
  EXPECT_EQ(a.obs.shape, b.obs.shape);
  EXPECT_EQ(a.obs.data, b.obs.data);
  EXPECT_EQ(a.env_states.shape, b.env_states.shape);
  EXPECT_EQ(a.env_states.data, b.env_states.data);
  EXPECT_EQ(a.success, b.success);
  EXPECT_EQ(a.rewards, b.rewards);
  EXPECT_EQ(a.flags, b.flags);
  EXPECT_EQ(a.phase, b.phase);
}

// Raw HDF5 writes for files our writer refuses to produce.
struct RawTraj {
  std::vector<int64_t> actions{5, 8}, obs{6, 51}, env_states{6, 31}, success{5};
  bool obs_as_group = false;
};
void write_raw(const std::string& path, const std::vector<RawTraj>& trajs, int json_episodes = -1) {
  {
    auto lock = ig::h5_lock();
    ig::h5::Handle f(H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT));
    for (size_t i = 0; i < trajs.size(); ++i) {
      const auto& t = trajs[i];
      ig::h5::Handle g = ig::h5::create_group(f.get(), "traj_" + std::to_string(i), path);
      auto put = [&](hid_t loc, const std::string& name, const std::vector<int64_t>& shape) {
        std::vector<float> zeros(ig::Array<float>::count(shape), 0.f);
        ig::h5::write_dataset(loc, name, H5T_NATIVE_FLOAT, H5T_IEEE_F32LE, shape, zeros.data(), path);
      };
      put(g.get(), "actions", t.actions);
      if (t.obs_as_group) {
        ig::h5::Handle og = ig::h5::create_group(g.get(), "obs", path);
        put(og.get(), "agent", t.obs);
      } else {
        put(g.get(), "obs", t.obs);
      }
      put(g.get(), "env_states", t.env_states);
      std::vector<uint8_t> s(ig::Array<uint8_t>::count(t.success), 0);
      ig::h5::write_dataset(g.get(), "success", H5T_NATIVE_UINT8, H5T_STD_U8LE, t.success, s.data(), path);
    }
  }
  nlohmann::json j = {{"env_info", env_info()}, {"episodes", nlohmann::json::array()}};
  const int n = json_episodes < 0 ? static_cast<int>(trajs.size()) : json_episodes;
  for (int i = 0; i < n; ++i) j["episodes"].push_back({{"episode_id", i}, {"episode_seed", i}});
  std::ofstream(ig::demo_json_path(path)) << j.dump();
}

}  // namespace

TEST(DemoFile, RoundTripKeepsEveryField) {
  TempDir dir("roundtrip");
  const std::string path = dir / "trajectory.rgb.pd_joint_delta_pos.h5";
  std::vector<ig::Episode> eps = {synthetic_episode(0, 7, true), synthetic_episode(1, 12, true), synthetic_episode(5, 3, true)};
  write_file(path, eps);
  ig::DemoReader r(path);
  ASSERT_EQ(r.size(), 3);
  EXPECT_EQ(r.env_id(), "PickCube-v0");
  EXPECT_EQ(r.task(), "PickCube");
  EXPECT_TRUE(r.has_frames());
  EXPECT_EQ(r.meta()["version"], ig::kDemoFormatVersion);
  EXPECT_EQ(r.meta()["dataset"], "trajectory.rgb.pd_joint_delta_pos");
  for (int i = 0; i < 3; ++i) {
    ig::Episode back = r.read(i, true);
    expect_same(eps[i], back);
    EXPECT_EQ(back.frames.shape, eps[i].frames.shape);
    EXPECT_EQ(back.frames.data, eps[i].frames.data);
    EXPECT_EQ(back.camera, "base_camera");
    const auto& L = r.layout(i);
    EXPECT_EQ(L.group, "traj_" + std::to_string(eps[i].episode_id));
    EXPECT_EQ(L.length, eps[i].length());
    EXPECT_EQ(L.obs_dim, 51);
    EXPECT_EQ(L.state_dim, 31);
    EXPECT_EQ(L.flags, (std::vector<std::string>{"is_grasped", "success"}));
    ASSERT_EQ(L.cameras.size(), 1u);
    EXPECT_EQ(L.cameras[0].height, 16);
    EXPECT_EQ(L.cameras[0].width, 20);
    EXPECT_GT(L.cameras[0].stored_bytes, 0);
  }
  // Without frames requested, none are read.
  EXPECT_TRUE(r.read(0).frames.empty());
  EXPECT_TRUE(has(error_of([&] { r.read(3); }), "out of range"));
}

TEST(DemoFile, NothingUnderFinalNamesBeforeCommitAndTempsRemovedOnAbort) {
  TempDir dir("atomic");
  const std::string path = dir / "d.h5";
  {
    ig::DemoWriter w(path, env_info());
    w.append(synthetic_episode(0, 4));
    EXPECT_FALSE(fs::exists(path));
    EXPECT_FALSE(fs::exists(dir / "d.json"));
    EXPECT_EQ(dir.count_files(), 1);  // the temporary .h5
  }  // destroyed without commit
  EXPECT_EQ(dir.count_files(), 0);
  {
    ig::DemoWriter w(path, env_info());
    w.append(synthetic_episode(0, 4));
    w.commit();
  }
  EXPECT_TRUE(fs::exists(path));
  EXPECT_TRUE(fs::exists(dir / "d.json"));
  EXPECT_EQ(dir.count_files(), 2);
}

TEST(DemoFile, WriterRejectsBadEpisodesAndKeepsGoing) {
  TempDir dir("badep");
  const std::string path = dir / "d.h5";
  ig::DemoWriter w(path, env_info());
  ig::Episode bad = synthetic_episode(3, 5);
  bad.obs = ig::Array<float>({5, 51});  // T rows instead of T+1
  std::string msg = error_of([&] { w.append(bad); });
  EXPECT_TRUE(has(msg, "episode 3")) << msg;
  EXPECT_TRUE(has(msg, "obs")) << msg;
  bad = synthetic_episode(3, 5);
  bad.success.pop_back();
  EXPECT_TRUE(has(error_of([&] { w.append(bad); }), "success"));
  bad = synthetic_episode(3, 5);
  bad.flags["is_grasped"].push_back(1);
  EXPECT_TRUE(has(error_of([&] { w.append(bad); }), "infos/is_grasped"));
  w.append(synthetic_episode(3, 5));
  EXPECT_TRUE(has(error_of([&] { w.append(synthetic_episode(3, 5)); }), "duplicate"));
  w.commit();
  EXPECT_EQ(ig::DemoReader(path).size(), 1);
  // A directory that does not exist is reported at construction.
  EXPECT_TRUE(has(error_of([&] { ig::DemoWriter(dir / "no/such/dir/x.h5", env_info()); }), "does not exist"));
  // An empty file is never committed.
  ig::DemoWriter empty(dir / "e.h5", env_info());
  EXPECT_TRUE(has(error_of([&] { empty.commit(); }), "no episodes"));
}

TEST(DemoFile, SameContentGivesSameBytes) {
  TempDir dir("determinism");
  std::vector<ig::Episode> eps = {synthetic_episode(0, 9, true), synthetic_episode(1, 4)};
  write_file(dir / "a.h5", eps);
  write_file(dir / "b.h5", eps);
  EXPECT_EQ(ig::read_text(dir / "a.h5"), ig::read_text(dir / "b.h5"));
  nlohmann::json a = ig::read_json(dir / "a.json"), b = ig::read_json(dir / "b.json");
  EXPECT_EQ(a["dataset"], "a");
  a.erase("dataset"), b.erase("dataset");
  EXPECT_EQ(a, b);
}

TEST(DemoFile, ConcurrentAppendsAndReadsAreSafe) {
  TempDir dir("threads");
  const std::string path = dir / "d.h5";
  {
    ig::DemoWriter w(path, env_info());
    std::vector<std::thread> ts;
    for (int k = 0; k < 4; ++k)
      ts.emplace_back([&, k] {
        for (int i = 0; i < 6; ++i) w.append(synthetic_episode(k * 100 + i, 5 + i, i % 2 == 0));
      });
    for (auto& t : ts) t.join();
    EXPECT_EQ(w.size(), 24);
    w.commit();
  }
  ig::DemoReader r(path);
  ASSERT_EQ(r.size(), 24);
  std::vector<std::thread> ts;
  std::atomic<int> ok{0};
  for (int k = 0; k < 4; ++k)
    ts.emplace_back([&] {
      for (int64_t i = 0; i < r.size(); ++i) {
        ig::Episode e = r.read(i, true);
        ig::Episode ref = synthetic_episode(e.episode_id, e.length(), (e.episode_id % 100) % 2 == 0);
        ok += e.obs.data == ref.obs.data && e.frames.data == ref.frames.data;
      }
    });
  for (auto& t : ts) t.join();
  EXPECT_EQ(ok.load(), 4 * 24);
}

TEST(DemoFile, H5pySeesWhatWeWrote) {
  if (std::system("/usr/bin/python3 -c 'import h5py' >/dev/null 2>&1") != 0)
    GTEST_SKIP() << "/usr/bin/python3 has no h5py: cross-check skipped";
  TempDir dir("h5py");
  const std::string path = dir / "d.h5";
  std::vector<ig::Episode> eps = {synthetic_episode(0, 6, true), synthetic_episode(1, 3)};
  write_file(path, eps);
  const std::string out = dir / "dump.json";
  const std::string cmd = "/usr/bin/python3 " + std::string(IG_SOURCE_DIR) + "/tests/data/h5py_dump.py " + path + " > " + out;
  ASSERT_EQ(std::system(cmd.c_str()), 0);
  nlohmann::json d = ig::read_json(out);
  EXPECT_EQ(d["__attrs__"]["version"], ig::kDemoFormatVersion);
  EXPECT_EQ(d["__attrs__"]["pair_id"], ig::read_json(dir / "d.json")["pair_id"]);  // h5py sees the pair id the .json names
  for (const auto& ep : eps) {
    const auto& t = d["traj_" + std::to_string(ep.episode_id)];
    const int64_t T = ep.length();
    auto sum = [](const auto& v) { double s = 0; for (auto x : v) s += x; return s; };
    EXPECT_EQ(t["actions"]["dtype"], "float32");
    EXPECT_EQ(t["actions"]["shape"], (std::vector<int64_t>{T, 8}));
    EXPECT_NEAR(t["actions"]["sum"].get<double>(), sum(ep.actions.data), 1e-4);
    EXPECT_EQ(t["actions"]["first"].get<double>(), ep.actions.data[0]);
    EXPECT_EQ(t["obs"]["dtype"], "float32");
    EXPECT_EQ(t["obs"]["shape"], (std::vector<int64_t>{T + 1, 51}));
    EXPECT_NEAR(t["obs"]["sum"].get<double>(), sum(ep.obs.data), 1e-3);
    EXPECT_EQ(t["env_states"]["shape"], (std::vector<int64_t>{T + 1, 31}));
    EXPECT_NEAR(t["env_states"]["sum"].get<double>(), sum(ep.env_states.data), 1e-3);
    EXPECT_EQ(t["success"]["dtype"], "bool");
    EXPECT_EQ(t["success"]["shape"], (std::vector<int64_t>{T}));
    EXPECT_EQ(t["success"]["sum"].get<double>(), 1.0);
    EXPECT_EQ(t["infos/is_grasped"]["dtype"], "bool");
    EXPECT_EQ(t["infos/is_grasped"]["sum"].get<double>(), sum(ep.flags.at("is_grasped")));
    EXPECT_EQ(t["infos/phase"]["dtype"], "int32");
    EXPECT_EQ(t["infos/phase"]["sum"].get<double>(), sum(ep.phase));
    EXPECT_EQ(t["rewards"]["dtype"], "float32");
    if (!ep.frames.empty()) {
      const auto& f = t["frames/base_camera"];
      EXPECT_EQ(f["dtype"], "uint8");
      EXPECT_EQ(f["shape"], (std::vector<int64_t>{T + 1, 16, 20, 3}));
      EXPECT_EQ(f["compression"], "gzip");
      EXPECT_EQ(f["chunks"], (std::vector<int64_t>{1, 16, 20, 3}));
      EXPECT_EQ(f["sum"].get<double>(), sum(ep.frames.data));
    } else {
      EXPECT_FALSE(t.contains("frames/base_camera"));
    }
  }
}

TEST(DemoFile, ReadsRealManiSkill2File) {
  ig::DemoReader r(kReal);
  ASSERT_EQ(r.size(), 10);
  EXPECT_EQ(r.env_id(), "PickCube-v3");
  EXPECT_EQ(r.task(), "PickCube");
  EXPECT_FALSE(r.has_frames());
  const std::vector<int64_t> lengths = {11, 11, 18, 8, 9, 8, 6, 8, 8, 5};
  for (int i = 0; i < 10; ++i) {
    ig::Episode e = r.read(i);
    EXPECT_EQ(e.length(), lengths[i]);
    EXPECT_EQ(e.actions.shape, (std::vector<int64_t>{lengths[i], 7}));
    EXPECT_EQ(e.obs.shape, (std::vector<int64_t>{lengths[i] + 1, 61}));  // float64 in the file
    EXPECT_EQ(e.env_states.shape, (std::vector<int64_t>{lengths[i] + 1, 100}));
    EXPECT_EQ(e.success.back(), 1);
    EXPECT_TRUE(e.phase.empty());
    EXPECT_TRUE(e.flags.empty());
    EXPECT_EQ(e.control_mode, "constvel_ee_delta_pose");
    EXPECT_EQ(e.info["is_obj_placed"], true);
  }
  EXPECT_EQ(r.read(0).episode_seed, 3521669076LL);
}

TEST(DemoFile, RealFileValuesMatchH5py) {
  if (std::system("/usr/bin/python3 -c 'import h5py' >/dev/null 2>&1") != 0)
    GTEST_SKIP() << "/usr/bin/python3 has no h5py: cross-check skipped";
  TempDir dir("h5py_real");
  const std::string out = dir / "dump.json";
  const std::string cmd = "/usr/bin/python3 " + std::string(IG_SOURCE_DIR) + "/tests/data/h5py_dump.py " + kReal + " > " + out;
  ASSERT_EQ(std::system(cmd.c_str()), 0);
  nlohmann::json d = ig::read_json(out);
  ig::DemoReader r(kReal);
  for (int i = 0; i < r.size(); ++i) {
    ig::Episode e = r.read(i);
    const auto& t = d[r.layout(i).group];
    double so = 0, ss = 0, sa = 0, su = 0;
    for (float v : e.obs.data) so += v;
    for (float v : e.env_states.data) ss += v;
    for (float v : e.actions.data) sa += v;
    for (auto v : e.success) su += v;
    EXPECT_NEAR(so, t["obs"]["sum"].get<double>(), 1e-3);  // float64 -> float32
    EXPECT_NEAR(ss, t["env_states"]["sum"].get<double>(), 1e-2);
    EXPECT_NEAR(sa, t["actions"]["sum"].get<double>(), 1e-4);
    EXPECT_EQ(su, t["success"]["sum"].get<double>());
  }
}

TEST(DemoFile, RejectsRealBrokenFiles) {
  struct Case {
    std::string file, expect;
  } cases[] = {
      {"ms2_unclosed_LiftCube-v0_20250411_093829.h5", "not a readable HDF5 file"},
      {"ms3_unclosed_PickCube-v1_20241206_140135.h5", "not a readable HDF5 file"},
      {"ms3_truncated_96B.h5", "not a readable HDF5 file"},
      {"ms3_empty_no_trajectories_800B.h5", "contains no trajectories"},
  };
  for (const auto& c : cases) {
    const std::string msg = error_of([&] { ig::DemoReader r(kEdge + c.file); });
    EXPECT_TRUE(has(msg, kEdge + c.file)) << msg;
    EXPECT_TRUE(has(msg, c.expect)) << msg;
    EXPECT_EQ(msg.find('\n'), std::string::npos) << msg;
    std::printf("%s\n", msg.c_str());
  }
}

// One reader of string attributes serves the demo files and the scores
// files (data/hdf5/h5_io.h): absent is nullopt, fixed-length values lose
// their NUL padding and keep every character when they fill their size, UTF-8 values (h5py's) read as they are, and a null
// variable-length value (what H5Awrite stores
// for a null pointer, and what a zeroed heap address reads as) is "".
TEST(DemoFile, StringAttributesReadAbsentPaddedAndNullValues) {
  TempDir dir("strattr");
  const std::string path = dir / "s.h5";
  auto lock = ig::h5_lock();
  {
    ig::h5::Handle f(H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT));
    ig::h5::Handle space(H5Screate(H5S_SCALAR));
    ig::h5::Handle fixed(H5Tcopy(H5T_C_S1));
    H5Tset_size(fixed.get(), 6);
    ig::h5::Handle a(H5Acreate2(f.get(), "padded", fixed.get(), space.get(), H5P_DEFAULT, H5P_DEFAULT));
    ASSERT_GE(H5Awrite(a.get(), fixed.get(), "ab\0\0\0\0"), 0);
    ig::h5::Handle full(H5Tcopy(H5T_C_S1));  // np.bytes_("abcdef") in h5py: 6 bytes, no terminator
    H5Tset_size(full.get(), 6);
    H5Tset_strpad(full.get(), H5T_STR_NULLPAD);
    ig::h5::Handle w(H5Acreate2(f.get(), "full", full.get(), space.get(), H5P_DEFAULT, H5P_DEFAULT));
    ASSERT_GE(H5Awrite(w.get(), full.get(), "abcdef"), 0);
    ig::h5::Handle vlen(H5Tcopy(H5T_C_S1));
    H5Tset_size(vlen.get(), H5T_VARIABLE);
    ig::h5::Handle b(H5Acreate2(f.get(), "null", vlen.get(), space.get(), H5P_DEFAULT, H5P_DEFAULT));
    const char* null_value = nullptr;
    ASSERT_GE(H5Awrite(b.get(), vlen.get(), &null_value), 0);
    ig::h5::Handle utf8(H5Tcopy(vlen.get()));  // what h5py writes for a str
    H5Tset_cset(utf8.get(), H5T_CSET_UTF8);
    ig::h5::Handle u(H5Acreate2(f.get(), "utf8", utf8.get(), space.get(), H5P_DEFAULT, H5P_DEFAULT));
    const char* word = "gr\xc3\xbc\xc3\x9f";
    ASSERT_GE(H5Awrite(u.get(), utf8.get(), &word), 0);
    ig::h5::Handle c(H5Acreate2(f.get(), "number", H5T_STD_I64LE, space.get(), H5P_DEFAULT, H5P_DEFAULT));
    const int64_t one = 1;
    ASSERT_GE(H5Awrite(c.get(), H5T_NATIVE_INT64, &one), 0);
  }
  ig::h5::Handle f(H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT));
  EXPECT_FALSE(ig::h5::read_string_attribute_unchecked(f.get(), "absent", path).has_value());
  EXPECT_EQ(ig::h5::read_string_attribute_unchecked(f.get(), "padded", path).value_or("?"), "ab");
  EXPECT_EQ(ig::h5::read_string_attribute_unchecked(f.get(), "full", path).value_or("?"), "abcdef");
  EXPECT_EQ(ig::h5::read_string_attribute_unchecked(f.get(), "null", path).value_or("?"), "");
  EXPECT_EQ(ig::h5::read_string_attribute(f.get(), "null", path), "");
  EXPECT_EQ(ig::h5::read_string_attribute(f.get(), "utf8", path), "gr\xc3\xbc\xc3\x9f");
  EXPECT_EQ(ig::h5::read_string_attribute(f.get(), "absent", path), "");
  const std::string msg = error_of([&] { ig::h5::read_string_attribute(f.get(), "number", path); });
  EXPECT_TRUE(has(msg, path + ": attribute number: expected one string")) << msg;
}

// A null pair id in the .h5 is "", so beside a .json that names one it is the
// one-line "different runs" error, not "cannot read".
TEST(DemoFile, ANullPairIdIsTheDifferentRunsError) {
  TempDir dir("nullpair");
  write_file(dir / "t.h5", {ig::test::synthetic_episode(0, 5)});
  {
    auto lock = ig::h5_lock();
    ig::h5::Handle f(H5Fopen((dir / "t.h5").c_str(), H5F_ACC_RDWR, H5P_DEFAULT));
    ASSERT_GE(H5Adelete(f.get(), "pair_id"), 0);
    ig::h5::Handle space(H5Screate(H5S_SCALAR));
    ig::h5::Handle vlen(H5Tcopy(H5T_C_S1));
    H5Tset_size(vlen.get(), H5T_VARIABLE);
    ig::h5::Handle a(H5Acreate2(f.get(), "pair_id", vlen.get(), space.get(), H5P_DEFAULT, H5P_DEFAULT));
    const char* null_value = nullptr;
    ASSERT_GE(H5Awrite(a.get(), vlen.get(), &null_value), 0);
  }
  const std::string msg = error_of([&] { ig::DemoReader r(dir / "t.h5"); });
  EXPECT_TRUE(has(msg, "pair_id: is '")) << msg;
  EXPECT_TRUE(has(msg, dir / "t.h5" + " has '': the .h5 and .json come from different runs")) << msg;
  EXPECT_EQ(msg.find('\n'), std::string::npos) << msg;
}

// The pair id is a variable-length string: a corrupt global heap under it
// is one line, not libhdf5 spinning for ever (data/hdf5/global_heap_check.h).
TEST(DemoFile, ACorruptGlobalHeapIsAnErrorNotAHang) {
  TempDir dir("gcol");
  write_file(dir / "t.h5", {ig::test::synthetic_episode(0, 5)});
  const int64_t at = ig::test::corrupt_global_heap(dir / "t.h5");
  ASSERT_GE(at, 0);
  const std::string msg = error_of([&] { ig::DemoReader r(dir / "t.h5"); });
  EXPECT_TRUE(has(msg, dir / "t.h5")) << msg;
  EXPECT_TRUE(has(msg, "attribute pair_id: corrupt global heap collection at byte " + std::to_string(at))) << msg;
  EXPECT_EQ(msg.find('\n'), std::string::npos) << msg;
}

// ManiSkill2's files keep their root group's links in a symbol table; an
// undefined address in it is one line, not libhdf5 reading through a null
// pointer (data/hdf5/symbol_table_check.h; the fuzzer's crash was the heap's).
TEST(DemoFile, AnUndefinedAddressInAnOldStyleGroupIsAnErrorNotACrash) {
  using Part = ig::test::SymbolTablePart;
  const std::vector<std::pair<Part, std::string>> cases = {
      {Part::kHeapAddress, "the symbol table message at byte %d gives the undefined address for its local heap"},
      {Part::kHeapDataSegment, "the local heap at byte %d gives the undefined address for its data segment"},
      {Part::kBTreeChild, "the B-tree node at byte %d gives the undefined address for its child 0"},
      {Part::kHeapSize, "the local heap at byte %d gives a data segment of 18446744073709551615 bytes that runs past"},
      {Part::kMessageSize, "the symbol table message at byte %d has 0 bytes of data, not 16"},
  };
  for (const auto& [part, expect] : cases) {
    TempDir dir("stab");
    copy_real_writable(dir);
    const int64_t at = ig::test::corrupt_symbol_table(dir / "t.h5", part);
    ASSERT_GE(at, 0);
    char want[200];
    std::snprintf(want, sizeof want, expect.c_str(), static_cast<int>(at));
    const std::string msg = error_of([&] { ig::DemoReader r(dir / "t.h5"); });
    EXPECT_TRUE(has(msg, dir / "t.h5")) << msg;
    EXPECT_TRUE(has(msg, want)) << msg;
    EXPECT_EQ(msg.find('\n'), std::string::npos) << msg;
  }
  // The untouched file's root passes the check and reads.
  EXPECT_GT(ig::DemoReader(kReal).size(), 0);
}

// libhdf5 allocates an object header's chunk before reading it: a corrupt
// size is one line before it asks for 4 GiB, at the root (read while the
// file opens) and at a trajectory group (data/hdf5/object_header_check.h;
// the fuzzer's out-of-memory input was the root's continuation).
TEST(DemoFile, AnObjectHeaderChunkPastTheEndIsAnErrorBeforeItIsAllocated) {
  using Part = ig::test::HeaderPart;
  const uint64_t file_size = fs::file_size(kReal);
  // the root's header is version 1 in ManiSkill2's file, traj_0's version 2
  for (const Part part : {Part::kFirstChunkSize, Part::kContinuationLength, Part::kV2SizeWidth}) {
    TempDir dir("ohdr");
    copy_real_writable(dir);
    int64_t header = ig::test::root_object_header(dir / "t.h5");
    std::string field = "/";
    if (part == Part::kV2SizeWidth) {
      field = "traj_0";
      ASSERT_EQ(std::system(("/usr/bin/python3 -c \"import h5py; f = h5py.File('" + (dir / "t.h5") +
                             "', 'r'); print(h5py.h5o.get_info(f['traj_0'].id).addr)\" > " + (dir / "addr"))
                                .c_str()),
                0);
      std::ifstream(dir / "addr") >> header;
    }
    ASSERT_GT(header, 0);
    uint64_t size = 0;
    const int64_t chunk = ig::test::corrupt_object_header(dir / "t.h5", header, part, &size);
    ASSERT_GE(chunk, 0) << static_cast<int>(part);
    ASSERT_GT(size, file_size);
    const std::string msg = error_of([&] { ig::DemoReader r(dir / "t.h5"); });
    EXPECT_TRUE(has(msg, dir / "t.h5: " + field + ": corrupt object header at byte " + std::to_string(header) +
                             ": a chunk of " + std::to_string(size) + " bytes at byte " + std::to_string(chunk) +
                             " runs past the end of the file (" + std::to_string(file_size) + " bytes)"))
        << msg;
    EXPECT_EQ(msg.find('\n'), std::string::npos) << msg;
  }
}

// libhdf5 takes addresses relative to where the superblock is (byte 0),
// whatever base address the superblock stores (H5F__super_read replaces
// it): the check reading by the stored base looked at other bytes and let
// the root's 4 GiB continuation through (fuzz_demo_h5, Run 7: base 179).
TEST(DemoFile, TheStoredBaseAddressIsIgnoredAsLibhdf5IgnoresIt) {
  TempDir dir("obase");
  copy_real_writable(dir);
  const int64_t header = ig::test::root_object_header(dir / "t.h5");
  ASSERT_GT(header, 0);
  uint64_t size = 0;
  const int64_t chunk =
      ig::test::corrupt_object_header(dir / "t.h5", header, ig::test::HeaderPart::kContinuationLength, &size);
  ASSERT_GE(chunk, 0);
  {
    std::fstream f(dir / "t.h5", std::ios::binary | std::ios::in | std::ios::out);
    f.seekp(24);  // version 0 superblock, 8-byte addresses: the base address at bytes 24-31
    const char base[8] = {static_cast<char>(179), 0, 0, 0, 0, 0, 0, 0};
    f.write(base, 8);
  }
  const std::string msg = error_of([&] { ig::DemoReader r(dir / "t.h5"); });
  EXPECT_TRUE(has(msg, dir / "t.h5: /: corrupt object header at byte " + std::to_string(header) + ": a chunk of " +
                           std::to_string(size) + " bytes at byte " + std::to_string(chunk) + " runs past the end"))
      << msg;
  EXPECT_EQ(msg.find('\n'), std::string::npos) << msg;
}

// A continuation message whose data size says 0: libhdf5 still decodes a
// chunk's address and length from the bytes after it and allocated the
// chunk (fuzz_demo_h5: 171 GB at the root, while the file opened).
TEST(DemoFile, AContinuationMessageTooShortForItsChunkIsAnErrorBeforeItIsAllocated) {
  TempDir dir("ocont");
  copy_real_writable(dir);
  const int64_t header = ig::test::root_object_header(dir / "t.h5");
  ASSERT_GT(header, 0);
  const int64_t message = ig::test::corrupt_object_header(dir / "t.h5", header, ig::test::HeaderPart::kContinuationDataSize);
  ASSERT_EQ(message, header + 16);
  const std::string msg = error_of([&] { ig::DemoReader r(dir / "t.h5"); });
  EXPECT_TRUE(has(msg, dir / "t.h5: /: corrupt object header at byte " + std::to_string(header) +
                           ": the continuation message at byte " + std::to_string(message) +
                           " has 0 bytes of data, not 16"))
      << msg;
  EXPECT_EQ(msg.find('\n'), std::string::npos) << msg;
}

// A version 0 superblock's driver information block claiming 4 GiB:
// libhdf5 grew its cache entry to that before failing (fuzz_demo_h5).
TEST(DemoFile, ADriverInformationBlockPastTheEndIsAnErrorBeforeItIsAllocated) {
  TempDir dir("drvinfo");
  std::string b;
  {
    std::ifstream in(kReal, std::ios::binary);
    b.assign(std::istreambuf_iterator<char>(in), {});
  }
  ASSERT_EQ(b[8], 0);   // superblock version 0
  ASSERT_EQ(b[13], 8);  // 8-byte addresses: base, free space, end of file, driver block at bytes 24-55
  const uint64_t at = b.size();
  for (int i = 0; i < 8; ++i) b[48 + i] = static_cast<char>((at >> (8 * i)) & 0xff);
  b += std::string("\0\0\0\0\x58\xfd\xff\xfd", 8) + "NCSAmult";  // version 0, size 4261412184, driver name
  std::ofstream(dir / "t.h5", std::ios::binary) << b;
  fs::copy_file(ig::demo_json_path(kReal), dir / "t.json");
  const std::string msg = error_of([&] { ig::DemoReader r(dir / "t.h5"); });
  EXPECT_TRUE(has(msg, dir / "t.h5: /: corrupt superblock: the driver information block at byte " +
                           std::to_string(at) + " claims 4261412184 bytes, past the end of the file"))
      << msg;
  EXPECT_EQ(msg.find('\n'), std::string::npos) << msg;
}

TEST(DemoFile, RejectsMissingOrMismatchedJson) {
  TempDir dir("json");
  fs::copy_file(kReal, dir / "t.h5");
  std::string msg = error_of([&] { ig::DemoReader r(dir / "t.h5"); });
  EXPECT_TRUE(has(msg, dir / "t.json")) << msg;
  EXPECT_TRUE(has(msg, "missing")) << msg;

  nlohmann::json j = ig::read_json(ig::demo_json_path(kReal));
  j["episodes"].erase(9);
  std::ofstream(dir / "t.json") << j.dump();
  msg = error_of([&] { ig::DemoReader r(dir / "t.h5"); });
  EXPECT_TRUE(has(msg, "lists 9 episodes")) << msg;

  j = ig::read_json(ig::demo_json_path(kReal));
  j["episodes"][4]["episode_id"] = 42;
  std::ofstream(dir / "t.json") << j.dump();
  msg = error_of([&] { ig::DemoReader r(dir / "t.h5"); });
  EXPECT_TRUE(has(msg, "episodes[4].episode_id")) << msg;
  EXPECT_TRUE(has(msg, "traj_42")) << msg;

  std::ofstream(dir / "t.json") << "{\"env_info\": ";
  EXPECT_TRUE(has(error_of([&] { ig::DemoReader r(dir / "t.h5"); }), "not valid JSON"));
  EXPECT_TRUE(has(error_of([&] { ig::DemoReader r(dir / "nope.h5"); }), "file not found"));
}

TEST(DemoFile, RejectsWrongShapesNamingTrajAndField) {
  TempDir dir("shapes");
  struct Case {
    RawTraj t;
    std::string field, expect;
  };
  std::vector<Case> cases;
  RawTraj t;
  t.obs = {5, 51};
  cases.push_back({t, "traj_1/obs", "[6, D]"});
  t = RawTraj{};
  t.actions = {5};
  cases.push_back({t, "traj_1/actions", "2-D"});
  t = RawTraj{};
  t.env_states = {7, 31};
  cases.push_back({t, "traj_1/env_states", "[6, k]"});
  t = RawTraj{};
  t.success = {6};
  cases.push_back({t, "traj_1/success", "[5]"});
  t = RawTraj{};
  t.obs_as_group = true;
  cases.push_back({t, "traj_1/obs", "only flat state obs"});
  t = RawTraj{};
  t.actions = {0, 8}, t.obs = {1, 51}, t.env_states = {1, 31}, t.success = {0};
  cases.push_back({t, "traj_1/actions", "empty trajectory"});
  for (const auto& c : cases) {
    const std::string path = dir / "bad.h5";
    write_raw(path, {RawTraj{}, c.t});
    const std::string msg = error_of([&] { ig::DemoReader r(path); });
    EXPECT_TRUE(has(msg, path + ": " + c.field)) << msg;
    EXPECT_TRUE(has(msg, c.expect)) << msg;
  }
  // A valid raw file (uint8 success, no infos) reads.
  write_raw(dir / "ok.h5", {RawTraj{}, RawTraj{}});
  EXPECT_EQ(ig::DemoReader(dir / "ok.h5").size(), 2);
}

TEST(DemoFile, ConcatenatesManiSkill3NestedEnvStates) {
  TempDir dir("ms3");
  const std::string path = dir / "ms3.h5";
  const int64_t T = 4;
  {
    auto lock = ig::h5_lock();
    ig::h5::Handle f(H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT));
    ig::h5::Handle g = ig::h5::create_group(f.get(), "traj_0", path);
    auto put = [&](hid_t loc, const std::string& name, std::vector<int64_t> shape, float base) {
      std::vector<float> v(ig::Array<float>::count(shape));
      for (size_t i = 0; i < v.size(); ++i) v[i] = base + static_cast<float>(i);
      ig::h5::write_dataset(loc, name, H5T_NATIVE_FLOAT, H5T_IEEE_F32LE, shape, v.data(), path);
    };
    put(g.get(), "actions", {T, 8}, 0);
    put(g.get(), "obs", {T + 1, 42}, 0);
    ig::h5::Handle s = ig::h5::create_group(g.get(), "env_states", path);
    // Created in an order different from the documented concatenation order.
    ig::h5::Handle art = ig::h5::create_group(s.get(), "articulations", path);
    put(art.get(), "panda", {T + 1, 31}, 3000);
    ig::h5::Handle act = ig::h5::create_group(s.get(), "actors", path);
    put(act.get(), "table", {T + 1, 13}, 2000);
    put(act.get(), "cube", {T + 1, 13}, 1000);
    std::vector<int8_t> succ = {0, 0, 1, 1};  // plain int8, true before the last step
    ig::h5::write_dataset(g.get(), "success", H5T_NATIVE_INT8, H5T_STD_I8LE, {T}, succ.data(), path);
    ig::h5::Handle infos = ig::h5::create_group(g.get(), "infos", path);
    std::vector<uint8_t> grasp = {0, 1, 1, 0};
    ig::h5::write_dataset(infos.get(), "is_grasped", H5T_NATIVE_UINT8, H5T_STD_U8LE, {T}, grasp.data(), path);
    std::vector<int32_t> steps = {1, 2, 3, 4};  // not a flag: skipped
    ig::h5::write_dataset(infos.get(), "elapsed_steps", H5T_NATIVE_INT32, H5T_STD_I32LE, {T}, steps.data(), path);
  }
  nlohmann::json j = {{"env_info", {{"env_id", "PickCube-v1"}, {"max_episode_steps", 3}}},
                      {"episodes", {{{"episode_id", 0}, {"elapsed_steps", 4}}}}};
  std::ofstream(dir / "ms3.json") << j.dump();
  ig::DemoReader r(path);
  const auto& L = r.layout(0);
  EXPECT_EQ(L.state_parts, (std::vector<std::string>{"env_states/actors/cube", "env_states/actors/table",
                                                     "env_states/articulations/panda"}));
  EXPECT_EQ(L.state_dim, 57);
  EXPECT_EQ(L.flags, std::vector<std::string>{"is_grasped"});
  ig::Episode e = r.read(0);
  ASSERT_EQ(e.env_states.shape, (std::vector<int64_t>{T + 1, 57}));
  // Row 2: cube cols 0-12, table 13-25, panda 26-56.
  EXPECT_EQ(e.env_states.at(2, 0), 1000 + 26);
  EXPECT_EQ(e.env_states.at(2, 13), 2000 + 26);
  EXPECT_EQ(e.env_states.at(2, 26), 3000 + 62);
  EXPECT_EQ(e.env_states.at(2, 56), 3000 + 62 + 30);
  EXPECT_EQ(e.success, (std::vector<uint8_t>{0, 0, 1, 1}));
  EXPECT_EQ(e.flags["is_grasped"], (std::vector<uint8_t>{0, 1, 1, 0}));
}
