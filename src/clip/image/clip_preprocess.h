#pragma once
// CLIP's image preprocessing (OpenAI clip/clip.py _transform(R)):
//   Resize(R, BICUBIC) -> CenterCrop(R) -> convert RGB -> ToTensor -> Normalize
// reproduced bit for bit on uint8 images:
// - resize: the short side to R, the long side int(R * long / short)
//   (torchvision 0.14); resampling is Pillow 9.4's ImagingResample bicubic
//   (a = -0.5, support 2 x scale when downscaling, i.e. antialiased),
//   two separable passes (horizontal first) on uint8 with Pillow's 22-bit
//   fixed-point coefficients and rounding;
// - centre crop: left = int(round((w - R) / 2)) with Python's round half
//   to even;
// - pixels k -> (float(k) / 255 - mean) / std in float32.
#include <torch/torch.h>

#include "data/array.h"

namespace ig::clip {

// Pillow's Image.resize(size, BICUBIC) of an RGB image [H, W, 3].
Array<uint8_t> pil_bicubic_resize(const Array<uint8_t>& img, int64_t out_w, int64_t out_h);
// Resize + CenterCrop, uint8 [R, R, 3].
Array<uint8_t> resize_center_crop(const Array<uint8_t>& img, int64_t R);
// Normalised float32 [3, H, W] from an already cropped uint8 image.
torch::Tensor normalize_image(const Array<uint8_t>& img);
// The same written to out[3 * H * W] (no torch calls: safe on any thread).
void normalize_image_into(const Array<uint8_t>& img, float* out);
// The whole transform: uint8 [H, W, 3] -> float32 [3, R, R].
torch::Tensor preprocess_image(const Array<uint8_t>& img, int64_t R);

}  // namespace ig::clip
