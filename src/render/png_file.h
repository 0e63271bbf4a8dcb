#pragma once
// PNG output through libpng (encoded in memory, then written atomically).
#include <string>

#include "render/image.h"

namespace pcmdm::render {

std::string encode_png(const Image& img);
void write_png(const std::string& path, const Image& img);

}  // namespace pcmdm::render
