#pragma once
// Writing a body as a file from another tool would: Z up, metres, vertices in a shuffled order (for the loader
// and anatomy-detection round trips).
#include "core/mesh/body.h"

#include <string>
#include <vector>

namespace stylevo::test {

// Canonical cm (Y up, front +Z) -> Z up, metres: (x, y, z) -> (x, -z, y) / 100.
Eigen::Vector3d repose(const Eigen::Vector3d& p);
// A permutation of 0..n-1 (new index -> old index), reproducible from the seed.
std::vector<int> shuffled(int n, unsigned seed);
// OBJ of the body re-posed, with vertex i of the file = vertex perm[i] of the body. Fails the test when the file
// cannot be written.
void writeReposedObj(const Body& b, const std::vector<int>& perm, const std::string& path);

} // namespace stylevo::test
