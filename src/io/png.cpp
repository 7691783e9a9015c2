// PNG encoding and decoding through libpng's simplified API (which writes no time or text chunks).
#include "io/png.hpp"

#include <png.h>

#include <cstring>

namespace splinelab {

std::vector<std::uint8_t> encodePng(const std::vector<std::uint8_t>& rgba, int width, int height) {
    if (width <= 0 || height <= 0 || rgba.size() != static_cast<size_t>(width) * height * 4) return {};
    png_image image;
    std::memset(&image, 0, sizeof image);
    image.version = PNG_IMAGE_VERSION;
    image.width = static_cast<png_uint_32>(width);
    image.height = static_cast<png_uint_32>(height);
    image.format = PNG_FORMAT_RGBA;
    png_alloc_size_t size = 0;
    if (!png_image_write_get_memory_size(image, size, 0, rgba.data(), 0, nullptr)) return {};
    std::vector<std::uint8_t> out(size);
    if (!png_image_write_to_memory(&image, out.data(), &size, 0, rgba.data(), 0, nullptr)) return {};
    out.resize(size);
    return out;
}

WriteResult writePngAtomic(const std::string& path, const std::vector<std::uint8_t>& rgba, int width, int height) {
    const std::vector<std::uint8_t> bytes = encodePng(rgba, width, height);
    if (bytes.empty()) return {false, "cannot encode " + path + " as PNG"};
    return writeFileAtomic(path, std::string_view(reinterpret_cast<const char*>(bytes.data()), bytes.size()));
}

PngReadResult readPng(const std::string& path) {
    PngReadResult r;
    png_image image;
    std::memset(&image, 0, sizeof image);
    image.version = PNG_IMAGE_VERSION;
    if (!png_image_begin_read_from_file(&image, path.c_str())) {
        r.error = "cannot read " + path + ": " + image.message;
        return r;
    }
    image.format = PNG_FORMAT_RGBA;
    r.image.width = static_cast<int>(image.width);
    r.image.height = static_cast<int>(image.height);
    r.image.rgba.resize(PNG_IMAGE_SIZE(image));
    if (!png_image_finish_read(&image, nullptr, r.image.rgba.data(), 0, nullptr)) {
        r.error = "cannot decode " + path + ": " + image.message;
        r.image = {};
    }
    png_image_free(&image);
    return r;
}

}  // namespace splinelab
