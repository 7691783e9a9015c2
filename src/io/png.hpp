// PNG files of RGBA8 images: written atomically and byte-for-byte reproducibly, and read back (for tests).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "io/atomic_file.hpp"

namespace splinelab {

struct RgbaImage {
    int width = 0, height = 0;
    std::vector<std::uint8_t> rgba;  // width * height * 4 bytes, top row first
};

// The PNG encoding of rgba (top row first, straight alpha): no time stamp or text chunks, fixed settings,
// so the same pixels give the same bytes. Empty on failure (sizes that do not match rgba.size()).
std::vector<std::uint8_t> encodePng(const std::vector<std::uint8_t>& rgba, int width, int height);

// Encodes and writes through writeFileAtomic: path ends up with the whole image or stays as it was.
WriteResult writePngAtomic(const std::string& path, const std::vector<std::uint8_t>& rgba, int width, int height);

struct PngReadResult {
    RgbaImage image;
    std::string error;  // empty on success: "cannot read x.png: ..."
};
PngReadResult readPng(const std::string& path);  // any PNG, converted to RGBA8

}  // namespace splinelab
