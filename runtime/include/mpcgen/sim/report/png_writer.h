// Minimal PNG encoder for 8-bit RGB images (Sub filter, run-length deflate with fixed Huffman codes), so the harness can write
// plots without an image library.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace mpcgen::sim {

// `rgb` holds width * height * 3 bytes, row by row from the top.
std::vector<std::uint8_t> encode_png(int width, int height, const std::vector<std::uint8_t>& rgb);
void write_png(const std::string& file, int width, int height, const std::vector<std::uint8_t>& rgb);

}  // namespace mpcgen::sim
