#pragma once
// Writes an RGB image [H, W, 3] (top row first) as a PNG, atomically.
#include <cstdint>
#include <string>

#include "data/array.h"

namespace ig::sim {

void write_png(const std::string& path, const Array<uint8_t>& rgb);

}  // namespace ig::sim
