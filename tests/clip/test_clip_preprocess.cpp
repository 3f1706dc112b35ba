// Image preprocessing against torchvision + Pillow 9.4 (image_inputs.safetensors,
// expected.json): the resized and cropped uint8 pixels bit-exactly, the
// normalised tensors bit-exactly.
#include <gtest/gtest.h>

#include "clip/image/clip_preprocess.h"
#include "clip/image/png_image.h"
#include "clip/weights/safetensors_file.h"
#include "core/error.h"
#include "fixtures.h"

namespace ig::clip {
namespace {

using testing::expected;
using testing::fixture;

const SafetensorsFile& inputs() {
  static const SafetensorsFile f = read_safetensors(fixture("image_inputs.safetensors"));
  return f;
}

TEST(ClipPreprocess, PngReadsAsPil) {
  for (const auto& p : expected()["images"]["preprocess"]["32"]) {
    const auto img = read_png_rgb(fixture(p["file"]));
    EXPECT_EQ(img.dim(1), p["png_size_wh"][0].get<int64_t>());
    EXPECT_EQ(img.dim(0), p["png_size_wh"][1].get<int64_t>());
    int64_t sum = 0;
    for (uint8_t v : img.data) sum += v;
    EXPECT_EQ(sum, p["pixel_sum_uint8"].get<int64_t>()) << p["file"];
  }
}

TEST(ClipPreprocess, ResizeAndCropBitExact) {
  for (int R : {32, 64}) {
    const torch::Tensor want = inputs().tensors.at("resized_cropped_uint8_" + std::to_string(R));
    const auto& meta = expected()["images"]["preprocess"][std::to_string(R)];
    for (int i = 0; i < 4; ++i) {
      SCOPED_TRACE("R=" + std::to_string(R) + " " + meta[i]["file"].get<std::string>());
      const auto img = read_png_rgb(fixture(meta[i]["file"]));
      const auto got = resize_center_crop(img, R);
      ASSERT_EQ(got.shape, (std::vector<int64_t>{R, R, 3}));
      const torch::Tensor w = want[i].contiguous();
      const uint8_t* wp = w.data_ptr<uint8_t>();
      int max_diff = 0;
      int64_t sum = 0;
      for (size_t k = 0; k < got.data.size(); ++k) {
        max_diff = std::max(max_diff, std::abs(int(got.data[k]) - int(wp[k])));
        sum += got.data[k];
      }
      EXPECT_EQ(max_diff, 0);
      EXPECT_EQ(sum, meta[i]["crop_pixel_sum_uint8"].get<int64_t>());
    }
  }
}

TEST(ClipPreprocess, NormalisedTensorBitExact) {
  for (int R : {32, 64}) {
    const torch::Tensor want = inputs().tensors.at("preprocessed_" + std::to_string(R));
    const auto& meta = expected()["images"]["preprocess"][std::to_string(R)];
    for (int i = 0; i < 4; ++i) {
      const torch::Tensor got = preprocess_image(read_png_rgb(fixture(meta[i]["file"])), R);
      EXPECT_TRUE(torch::equal(got, want[i])) << "R=" << R << " image " << i << " max diff "
                                              << (got - want[i]).abs().max().item<float>();
    }
  }
}

TEST(ClipPreprocess, CropUsesRoundHalfEven) {
  // 40x30 at R=64 -> 85x64, left = round(10.5) = 10 (std::round gives 11).
  const auto& m = expected()["images"]["preprocess"]["64"][0];
  EXPECT_EQ(m["resized_size_wh"][0].get<int>(), 85);
  EXPECT_EQ(m["crop_left_top"][0].get<int>(), 10);
}

TEST(ClipPreprocess, BadImagesAreClearErrors) {
  EXPECT_THROW(read_png_rgb(fixture("expected.json")), ig::Error);
  EXPECT_THROW(read_png_rgb(fixture("no_such.png")), ig::Error);
}

}  // namespace
}  // namespace ig::clip
