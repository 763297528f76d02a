#include "support/meshes.h"

#include <fstream>

namespace stylevo::test {

std::string outputPath(const std::string& name) {
  return std::string(STYLEVO_TEST_OUTPUT_DIR) + "/" + name;
}

std::string sharedBodyPath() {
  const std::string p = std::string(STYLEVO_SHARED_BODIES_DIR) + "/garmentcode_mean_male.obj";
  std::ifstream in(p);
  return in.good() ? p : std::string();
}

} // namespace stylevo::test
