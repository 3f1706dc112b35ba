#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "core/files/atomic_file.h"
#include "core/error.h"
#include "core/files/json_file.h"

namespace fs = std::filesystem;

static fs::path scratch(const std::string& name) {
  fs::path d = fs::temp_directory_path() / ("ig_core_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

TEST(AtomicFile, NothingUnderFinalNameUntilCommit) {
  auto d = scratch("commit");
  const std::string target = (d / "out.txt").string();
  {
    ig::AtomicFile f(target);
    std::ofstream(f.temp_path()) << "hello";
    EXPECT_FALSE(fs::exists(target));
    f.commit();
  }
  EXPECT_EQ(ig::read_text(target), "hello");
  EXPECT_EQ(std::distance(fs::directory_iterator(d), fs::directory_iterator{}), 1);
}

TEST(AtomicFile, AbandonedWriteLeavesNothing) {
  auto d = scratch("abandon");
  {
    ig::AtomicFile f((d / "out.txt").string());
    std::ofstream(f.temp_path()) << "partial";
  }
  EXPECT_TRUE(fs::is_empty(d));
}

TEST(AtomicFile, MissingDirectoryIsAClearError) {
  try {
    ig::AtomicFile f("/nonexistent_dir_ig/x.json");
    FAIL();
  } catch (const ig::Error& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent_dir_ig"), std::string::npos);
  }
}

TEST(JsonFile, ParseErrorNamesTheFile) {
  auto d = scratch("json");
  const std::string p = (d / "bad.json").string();
  std::ofstream(p) << "{ not json";
  try {
    ig::read_json(p);
    FAIL();
  } catch (const ig::Error& e) {
    EXPECT_NE(std::string(e.what()).find("bad.json"), std::string::npos);
  }
  // Found by fuzz_keys / fuzz_concept_spec: a number past double's range is
  // nlohmann's out_of_range, not a parse_error; it too names the file.
  std::ofstream(p) << "{\"a\": 33e33200}";
  try {
    ig::read_json(p);
    FAIL();
  } catch (const ig::Error& e) {
    EXPECT_NE(std::string(e.what()).find("bad.json: not valid JSON"), std::string::npos) << e.what();
  }
  ig::write_json_atomic(p, ig::json{{"a", 1}});
  EXPECT_EQ(ig::read_json(p)["a"], 1);
  EXPECT_THROW(ig::require(ig::read_json(p), "b", p), ig::Error);
}
