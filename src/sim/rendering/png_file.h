#pragma once
// RGB images [H, W, 3] (top row first) as PNG, through libpng: to a file
// (atomically) or to bytes in memory (the report inlines them).
#include <cstdint>
#include <string>

#include "data/array.h"

namespace ig::sim {

void write_png(const std::string& path, const Array<uint8_t>& rgb);
// The PNG file's bytes; `where` names the image in errors.
std::string encode_png(const Array<uint8_t>& rgb, const std::string& where);

}  // namespace ig::sim
