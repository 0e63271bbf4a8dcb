#include "render/png_file.h"

#include <png.h>

#include <cstring>

#include "util/atomic_file.h"
#include "util/error.h"

namespace pcmdm::render {

std::string encode_png(const Image& img) {
  png_image image;
  std::memset(&image, 0, sizeof image);
  image.version = PNG_IMAGE_VERSION;
  image.width = png_uint_32(img.width);
  image.height = png_uint_32(img.height);
  image.format = PNG_FORMAT_RGB;
  png_alloc_size_t size = 0;
  if (!png_image_write_to_memory(&image, nullptr, &size, 0, img.rgb.data(), 0, nullptr))
    fail_internal(std::string("libpng: ") + image.message);
  std::string bytes(size, '\0');
  if (!png_image_write_to_memory(&image, bytes.data(), &size, 0, img.rgb.data(), 0, nullptr))
    fail_internal(std::string("libpng: ") + image.message);
  bytes.resize(size);
  return bytes;
}

void write_png(const std::string& path, const Image& img) { write_file_atomic(path, encode_png(img)); }

}  // namespace pcmdm::render
