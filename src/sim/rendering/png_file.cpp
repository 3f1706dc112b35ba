#include "sim/rendering/png_file.h"

#include <png.h>

#include "core/files/atomic_file.h"
#include "core/error.h"

namespace ig::sim {

namespace {

void append_bytes(png_structp png, png_bytep data, png_size_t n) {
  static_cast<std::string*>(png_get_io_ptr(png))->append(reinterpret_cast<const char*>(data), n);
}

}  // namespace

std::string encode_png(const Array<uint8_t>& rgb, const std::string& where) {
  if (rgb.ndim() != 3 || rgb.dim(2) != 3) fail(where, "image", "expected an [H, W, 3] RGB array");
  const int h = static_cast<int>(rgb.dim(0)), w = static_cast<int>(rgb.dim(1));
  std::string bytes;
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  png_infop info = png ? png_create_info_struct(png) : nullptr;
  if (!png || !info || setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    fail(where, "png", "libpng failed to encode the image");
  }
  png_set_write_fn(png, &bytes, append_bytes, nullptr);
  png_set_IHDR(png, info, w, h, 8, PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT,
               PNG_FILTER_TYPE_DEFAULT);
  png_write_info(png, info);
  for (int r = 0; r < h; ++r) png_write_row(png, const_cast<png_bytep>(rgb.data.data() + static_cast<size_t>(r) * w * 3));
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  return bytes;
}

void write_png(const std::string& path, const Array<uint8_t>& rgb) {
  const std::string bytes = encode_png(rgb, path);
  write_text_atomic(path, bytes);
}

}  // namespace ig::sim
