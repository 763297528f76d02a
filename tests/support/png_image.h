#pragma once
// PNG screenshots read back for the GUI tests (RGB, 8 bits a channel).
#include <string>
#include <vector>

namespace stylevo::test {

struct Image {
  int width = 0, height = 0;
  std::vector<unsigned char> rgb;
  const unsigned char* at(int x, int y) const { return &rgb[(static_cast<size_t>(y) * width + x) * 3]; }
};

// Empty (0 x 0) when the file cannot be read as an image.
Image loadPng(const std::string& path);

} // namespace stylevo::test
