#include "support/png_image.h"

#define STB_IMAGE_IMPLEMENTATION
#include <stb/stb_image.h>

namespace stylevo::test {

Image loadPng(const std::string& path) {
  Image img;
  int channels = 0;
  unsigned char* data = stbi_load(path.c_str(), &img.width, &img.height, &channels, 3);
  if (!data) return img;
  img.rgb.assign(data, data + static_cast<size_t>(img.width) * img.height * 3);
  stbi_image_free(data);
  return img;
}

} // namespace stylevo::test
