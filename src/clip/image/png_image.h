#pragma once
// PNG -> 8-bit RGB through libpng, converting as PIL's Image.convert("RGB")
// does for the common modes: palette expanded, grey replicated, alpha
// dropped (not composited), 16-bit reduced to its high byte.
#include <string>

#include "data/array.h"

namespace ig::clip {

Array<uint8_t> read_png_rgb(const std::string& path);  // [H, W, 3]

}  // namespace ig::clip
