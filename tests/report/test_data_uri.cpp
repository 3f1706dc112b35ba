// data: URIs for the inlined images: base64 against RFC 4648's test
// vectors, and a PNG made by sim::encode_png is the same file write_png
// writes, with PNG's signature.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>

#include "core/files/atomic_file.h"
#include "report/data_uri.h"
#include "sim/rendering/png_file.h"

TEST(DataUri, Rfc4648Vectors) {
  using ig::report::base64;
  EXPECT_EQ(base64(""), "");
  EXPECT_EQ(base64("f"), "Zg==");
  EXPECT_EQ(base64("fo"), "Zm8=");
  EXPECT_EQ(base64("foo"), "Zm9v");
  EXPECT_EQ(base64("foob"), "Zm9vYg==");
  EXPECT_EQ(base64("fooba"), "Zm9vYmE=");
  EXPECT_EQ(base64("foobar"), "Zm9vYmFy");
  EXPECT_EQ(base64(std::string("\xff\xfe\x00", 3)), "//4A");
  EXPECT_EQ(ig::report::data_uri("image/png", "foo"), "data:image/png;base64,Zm9v");
}

TEST(DataUri, PngInMemoryIsTheFileWritePngWrites) {
  ig::Array<uint8_t> rgb({5, 7, 3});
  for (size_t i = 0; i < rgb.data.size(); ++i) rgb.data[i] = static_cast<uint8_t>(i * 37);
  const std::string bytes = ig::sim::encode_png(rgb, "test image");
  ASSERT_GT(bytes.size(), 8u);
  EXPECT_EQ(bytes.substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8));
  const auto path = std::filesystem::path(IG_BINARY_DIR) / "test_tmp" / ("png_" + std::to_string(getpid()) + ".png");
  std::filesystem::create_directories(path.parent_path());
  ig::sim::write_png(path.string(), rgb);
  EXPECT_EQ(ig::read_text(path.string()), bytes);
  std::filesystem::remove(path);
  EXPECT_THROW(ig::sim::encode_png(ig::Array<uint8_t>({5, 7}), "flat"), std::exception);
}
