#include "clip/image/clip_preprocess.h"

#include <cmath>

#include "core/error.h"

namespace ig::clip {

namespace {

// Pillow's Resample.c, 8 bits per channel.
constexpr int kPrecisionBits = 32 - 8 - 2;

double bicubic_filter(double x) {
  constexpr double a = -0.5;
  if (x < 0.0) x = -x;
  if (x < 1.0) return ((a + 2.0) * x - (a + 3.0)) * x * x + 1;
  if (x < 2.0) return (((x - 5) * x + 8) * x - 4) * a;
  return 0.0;
}

struct Coeffs {
  int ksize = 0;
  std::vector<int> bounds;    // per output: xmin, xmax (count)
  std::vector<int32_t> kk;    // per output: ksize fixed-point weights
};

// precompute_coeffs + normalize_coeffs_8bpc, with in0 = 0, in1 = in_size.
Coeffs precompute(int in_size, int out_size) {
  constexpr double support0 = 2.0;  // bicubic
  const double scale = static_cast<double>(static_cast<float>(in_size) - 0.0f) / out_size;
  const double filterscale = scale < 1.0 ? 1.0 : scale;
  const double support = support0 * filterscale;
  Coeffs c;
  c.ksize = static_cast<int>(std::ceil(support)) * 2 + 1;
  c.bounds.resize(out_size * 2);
  c.kk.assign(static_cast<size_t>(out_size) * c.ksize, 0);
  std::vector<double> k(c.ksize);
  for (int xx = 0; xx < out_size; ++xx) {
    const double center = 0.0 + (xx + 0.5) * scale;
    const double ss = 1.0 / filterscale;
    int xmin = static_cast<int>(center - support + 0.5);
    if (xmin < 0) xmin = 0;
    int xmax = static_cast<int>(center + support + 0.5);
    if (xmax > in_size) xmax = in_size;
    xmax -= xmin;
    double ww = 0.0;
    for (int x = 0; x < xmax; ++x) {
      const double w = bicubic_filter((x + xmin - center + 0.5) * ss);
      k[x] = w;
      ww += w;
    }
    for (int x = 0; x < c.ksize; ++x) {
      double v = x < xmax ? (ww != 0.0 ? k[x] / ww : k[x]) : 0.0;
      c.kk[static_cast<size_t>(xx) * c.ksize + x] =
          v < 0 ? static_cast<int32_t>(-0.5 + v * (1 << kPrecisionBits)) : static_cast<int32_t>(0.5 + v * (1 << kPrecisionBits));
    }
    c.bounds[xx * 2] = xmin;
    c.bounds[xx * 2 + 1] = xmax;
  }
  return c;
}

inline uint8_t clip8(int64_t in) {
  if (in >= (int64_t{1} << kPrecisionBits << 8)) return 255;
  if (in <= 0) return 0;
  return static_cast<uint8_t>(in >> kPrecisionBits);
}

// Python's round(): half to even.
int64_t round_half_even(double x) {
  const double r = std::nearbyint(x);  // default FE_TONEAREST is half-to-even
  return static_cast<int64_t>(r);
}

}  // namespace

Array<uint8_t> pil_bicubic_resize(const Array<uint8_t>& img, int64_t out_w, int64_t out_h) {
  if (img.ndim() != 3 || img.dim(2) != 3) fail("image", "expected an RGB image [H, W, 3]");
  const int in_h = static_cast<int>(img.dim(0)), in_w = static_cast<int>(img.dim(1));
  if (out_w <= 0 || out_h <= 0) fail("image", "resize target must be positive");
  if (out_w == in_w && out_h == in_h) return img;  // Image.resize returns a copy
  const bool need_h = out_w != in_w, need_v = out_h != in_h;
  const Coeffs ch = precompute(in_w, static_cast<int>(out_w));
  Coeffs cv = precompute(in_h, static_cast<int>(out_h));
  const int ybox_first = cv.bounds[0];
  const int ybox_last = cv.bounds[out_h * 2 - 2] + cv.bounds[out_h * 2 - 1];

  Array<uint8_t> cur = img;
  if (need_h) {
    // Only the source rows the vertical pass will read.
    for (int64_t i = 0; i < out_h; ++i) cv.bounds[i * 2] -= ybox_first;
    const int rows = ybox_last - ybox_first;
    Array<uint8_t> tmp({rows, out_w, 3});
    for (int yy = 0; yy < rows; ++yy) {
      const uint8_t* src = img.data.data() + static_cast<size_t>(yy + ybox_first) * in_w * 3;
      uint8_t* dst = tmp.data.data() + static_cast<size_t>(yy) * out_w * 3;
      for (int64_t xx = 0; xx < out_w; ++xx) {
        const int xmin = ch.bounds[xx * 2], xmax = ch.bounds[xx * 2 + 1];
        const int32_t* k = &ch.kk[static_cast<size_t>(xx) * ch.ksize];
        int64_t s0 = 1 << (kPrecisionBits - 1), s1 = s0, s2 = s0;
        for (int x = 0; x < xmax; ++x) {
          const uint8_t* p = src + (x + xmin) * 3;
          s0 += p[0] * k[x];
          s1 += p[1] * k[x];
          s2 += p[2] * k[x];
        }
        dst[xx * 3] = clip8(s0);
        dst[xx * 3 + 1] = clip8(s1);
        dst[xx * 3 + 2] = clip8(s2);
      }
    }
    cur = std::move(tmp);
  }
  if (need_v) {
    const int64_t w = cur.dim(1);
    Array<uint8_t> out({out_h, w, 3});
    for (int64_t yy = 0; yy < out_h; ++yy) {
      const int ymin = cv.bounds[yy * 2], ymax = cv.bounds[yy * 2 + 1];
      const int32_t* k = &cv.kk[static_cast<size_t>(yy) * cv.ksize];
      for (int64_t xx = 0; xx < w; ++xx) {
        int64_t s0 = 1 << (kPrecisionBits - 1), s1 = s0, s2 = s0;
        for (int y = 0; y < ymax; ++y) {
          const uint8_t* p = cur.data.data() + (static_cast<size_t>(y + ymin) * w + xx) * 3;
          s0 += p[0] * k[y];
          s1 += p[1] * k[y];
          s2 += p[2] * k[y];
        }
        uint8_t* d = out.data.data() + (static_cast<size_t>(yy) * w + xx) * 3;
        d[0] = clip8(s0);
        d[1] = clip8(s1);
        d[2] = clip8(s2);
      }
    }
    cur = std::move(out);
  }
  return cur;
}

Array<uint8_t> resize_center_crop(const Array<uint8_t>& img, int64_t R) {
  if (img.ndim() != 3 || img.dim(2) != 3 || img.dim(0) <= 0 || img.dim(1) <= 0)
    fail("image", "expected a non-empty RGB image [H, W, 3]");
  const int64_t h = img.dim(0), w = img.dim(1);
  // torchvision: short side -> R, long side int(R * long / short).
  const int64_t short_side = std::min(w, h), long_side = std::max(w, h);
  const int64_t new_long = static_cast<int64_t>(static_cast<double>(R) * long_side / short_side);
  const int64_t nw = w <= h ? R : new_long, nh = w <= h ? new_long : R;
  const Array<uint8_t> resized = pil_bicubic_resize(img, nw, nh);
  const int64_t top = round_half_even((nh - R) / 2.0), left = round_half_even((nw - R) / 2.0);
  Array<uint8_t> out({R, R, 3});
  for (int64_t y = 0; y < R; ++y)
    std::copy_n(resized.data.data() + ((y + top) * nw + left) * 3, R * 3, out.data.data() + y * R * 3);
  return out;
}

void normalize_image_into(const Array<uint8_t>& img, float* o) {
  static const float mean[3] = {0.48145466f, 0.4578275f, 0.40821073f};
  static const float stdv[3] = {0.26862954f, 0.26130258f, 0.27577711f};
  const int64_t h = img.dim(0), w = img.dim(1);
  for (int c = 0; c < 3; ++c)
    for (int64_t i = 0; i < h * w; ++i)
      o[c * h * w + i] = (static_cast<float>(img.data[i * 3 + c]) / 255.0f - mean[c]) / stdv[c];
}

torch::Tensor normalize_image(const Array<uint8_t>& img) {
  torch::Tensor t = torch::empty({3, img.dim(0), img.dim(1)}, torch::kFloat32);
  normalize_image_into(img, t.data_ptr<float>());
  return t;
}

torch::Tensor preprocess_image(const Array<uint8_t>& img, int64_t R) { return normalize_image(resize_center_crop(img, R)); }

}  // namespace ig::clip
