#include "sim/png_file.h"

#include <png.h>

#include <cstdio>
#include <vector>

#include "core/atomic_file.h"
#include "core/error.h"

namespace ig::sim {

void write_png(const std::string& path, const Array<uint8_t>& rgb) {
  if (rgb.ndim() != 3 || rgb.dim(2) != 3) fail(path, "image", "expected an [H, W, 3] RGB array");
  const int h = static_cast<int>(rgb.dim(0)), w = static_cast<int>(rgb.dim(1));
  AtomicFile out(path);
  FILE* fp = std::fopen(out.temp_path().c_str(), "wb");
  if (!fp) fail(path, "file", "cannot open for writing");
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  png_infop info = png ? png_create_info_struct(png) : nullptr;
  if (!png || !info || setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    std::fclose(fp);
    fail(path, "png", "libpng failed to write the image");
  }
  png_init_io(png, fp);
  png_set_IHDR(png, info, w, h, 8, PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT,
               PNG_FILTER_TYPE_DEFAULT);
  png_write_info(png, info);
  for (int r = 0; r < h; ++r) png_write_row(png, const_cast<png_bytep>(rgb.data.data() + static_cast<size_t>(r) * w * 3));
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  if (std::fclose(fp) != 0) fail(path, "file", "write failed");
  out.commit();
}

}  // namespace ig::sim
