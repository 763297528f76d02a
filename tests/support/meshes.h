#pragma once
// Test meshes by category (gc's MeshAssetSuite): analytic surfaces with known geodesics, and small hand-made
// meshes. Generated bodies are served by tests/support/bodies.h once core/anatomy exists.
#include "core/mesh/primitives.h"

#include <string>

namespace stylevo::test {

// Unit-free helpers: path of a file in the build's test output folder (created by CMake).
std::string outputPath(const std::string& name);
// Path of the shared real body, or "" when ../shared/bodies is absent (tests then GTEST_SKIP).
std::string sharedBodyPath();

} // namespace stylevo::test
