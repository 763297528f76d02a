// Wavefront OBJ reader: v and f lines (i, i/t, i//n, i/t/n, negative indices, polygons), g/o groups. Other
// statements (vt, vn, s, usemtl, mtllib, l, p, ...) are ignored.
#include "core/mesh/mesh_readers.h"

#include "core/util/error.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <numeric>

namespace stylevo::detail {
namespace {

bool isSpace(char c) {
  return c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v';
}

std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

struct Cursor {
  const char* p;
  const char* end;
  void skipSpace() {
    while (p < end && isSpace(*p)) ++p;
  }
  bool atEnd() {
    skipSpace();
    return p >= end;
  }
  std::string_view token() {
    skipSpace();
    const char* b = p;
    while (p < end && !isSpace(*p)) ++p;
    return {b, static_cast<size_t>(p - b)};
  }
};

int findGroup(std::vector<std::string>& names, const std::string& name) {
  for (size_t i = 0; i < names.size(); ++i)
    if (names[i] == name) return static_cast<int>(i);
  names.push_back(name);
  return static_cast<int>(names.size()) - 1;
}

} // namespace

RawRead readObj(const std::string& path, const std::string& text, const LoadOptions& options) {
  RawRead out;
  // First pass: number of vertices, for range checks with line numbers.
  long long totalVertices = 0;
  for (size_t i = 0; i < text.size();) {
    size_t j = i;
    while (j < text.size() && isSpace(text[j])) ++j;
    if (j + 1 < text.size() && text[j] == 'v' && isSpace(text[j + 1])) ++totalVertices;
    const size_t nl = text.find('\n', i);
    i = nl == std::string::npos ? text.size() : nl + 1;
  }
  if (totalVertices > static_cast<long long>(3 * options.maxFaces + 3))
    throw InputError(path, "too large: " + std::to_string(totalVertices) + " vertices");

  std::vector<std::string> groupNames;
  int currentGroup = -1;
  std::vector<int> faceGroup;
  auto& P = out.mesh.positions;
  auto& F = out.mesh.polygons;
  P.reserve(static_cast<size_t>(totalVertices));
  std::vector<int> poly;
  long long lineNo = 0;
  for (size_t i = 0; i < text.size();) {
    const size_t nl = text.find('\n', i);
    const size_t lineEnd = nl == std::string::npos ? text.size() : nl;
    ++lineNo;
    Cursor c{text.data() + i, text.data() + lineEnd};
    i = lineEnd + 1;
    if (c.atEnd()) continue;
    const std::string_view kw = c.token();
    auto fail = [&](const std::string& what) {
      throw InputError(path, "line " + std::to_string(lineNo) + ": " + what);
    };
    if (kw == "v") {
      Eigen::Vector3d q;
      for (int k = 0; k < 3; ++k) {
        const std::string_view t = c.token();
        if (t.empty()) fail("vertex has fewer than 3 coordinates");
        const char* b = t.data();
        if (*b == '+') ++b;
        double v = 0;
        auto [ptr, ec] = std::from_chars(b, t.data() + t.size(), v);
        if (ec != std::errc() || ptr != t.data() + t.size()) {
          // from_chars does not parse "nan"/"inf" spelled by some writers with a sign; strtod-like fallback.
          const std::string s = lower(std::string(t));
          if (s == "nan" || s == "-nan" || s == "inf" || s == "-inf" || s == "+inf" || s == "infinity")
            fail("vertex coordinate '" + std::string(t) + "' is not finite");
          fail("malformed number '" + std::string(t) + "'");
        }
        if (!std::isfinite(v)) fail("vertex coordinate '" + std::string(t) + "' is not finite");
        q[k] = v;
      }
      P.push_back(q);
    } else if (kw == "f") {
      poly.clear();
      const long long nvNow = static_cast<long long>(P.size());
      while (!c.atEnd()) {
        const std::string_view t = c.token();
        const size_t slash = t.find('/');
        const std::string_view head = t.substr(0, slash);
        long long idx = 0;
        auto [ptr, ec] = std::from_chars(head.data(), head.data() + head.size(), idx);
        if (head.empty() || ec != std::errc() || ptr != head.data() + head.size())
          fail("malformed face index '" + std::string(t) + "'");
        if (idx == 0) fail("face index 0 (OBJ indices start at 1)");
        const long long resolved = idx < 0 ? nvNow + idx : idx - 1;
        if (resolved < 0 || resolved >= totalVertices)
          fail("face index " + std::to_string(idx) + " out of range (" + std::to_string(totalVertices) + " vertices)");
        poly.push_back(static_cast<int>(resolved));
      }
      if (poly.size() < 3) fail("face has fewer than 3 corners");
      if (currentGroup < 0) currentGroup = findGroup(groupNames, "default");
      F.push_back(poly);
      faceGroup.push_back(currentGroup);
      if (F.size() > options.maxFaces)
        throw InputError(path, "too large: more than " + std::to_string(options.maxFaces) + " faces");
    } else if (kw == "g" || kw == "o") {
      std::string name;
      while (!c.atEnd()) {
        if (!name.empty()) name += ' ';
        name += std::string(c.token());
      }
      if (name.empty()) name = "default";
      currentGroup = findGroup(groupNames, name);
    }
    // Anything else (vt, vn, s, usemtl, mtllib, l, p, comments) is ignored.
  }
  out.fileVertices = static_cast<int>(P.size());
  out.fileFaces = static_cast<int>(F.size());
  if (P.empty()) throw InputError(path, "no vertices (not an OBJ mesh?)");
  if (F.empty()) throw InputError(path, "no faces");

  // Groups: names and face counts (only groups that have faces).
  std::vector<int> counts(groupNames.size(), 0);
  for (int g : faceGroup) ++counts[g];
  std::vector<int> withFaces;
  for (size_t g = 0; g < groupNames.size(); ++g)
    if (counts[g] > 0) withFaces.push_back(static_cast<int>(g));
  for (int g : withFaces) {
    out.groups.push_back(groupNames[g]);
    out.groupFaces.push_back(counts[g]);
  }
  std::vector<bool> chosen(groupNames.size(), false);
  if (!options.group.empty()) {
    bool found = false;
    for (int g : withFaces)
      if (groupNames[g] == options.group) chosen[g] = found = true;
    if (!found) {
      std::string list;
      for (int g : withFaces) list += (list.empty() ? "" : ", ") + groupNames[g];
      throw InputError(path, "no group '" + options.group + "' (groups: " + list + ")");
    }
  } else if (withFaces.size() == 1) {
    chosen[withFaces[0]] = true;
  } else {
    auto sensible = [&](int g) {
      const std::string n = lower(groupNames[g]);
      return n.rfind("helper", 0) != 0 && n.rfind("joint", 0) != 0;
    };
    bool anySensible = false;
    for (int g : withFaces) anySensible = anySensible || sensible(g);
    int best = -1;
    for (int g : withFaces)
      if ((!anySensible || sensible(g)) && (best < 0 || counts[g] > counts[best])) best = g;
    // Groups that share vertices with the best one (transitively) belong to the same body.
    std::vector<int> parent(groupNames.size());
    std::iota(parent.begin(), parent.end(), 0);
    auto find = [&](int x) {
      while (parent[x] != x) x = parent[x] = parent[parent[x]];
      return x;
    };
    std::vector<int> owner(P.size(), -1);
    for (size_t f = 0; f < F.size(); ++f) {
      const int g = faceGroup[f];
      if (anySensible && !sensible(g)) continue;
      for (int v : F[f]) {
        if (owner[v] < 0)
          owner[v] = g;
        else if (owner[v] != g)
          parent[find(g)] = find(owner[v]);
      }
    }
    for (int g : withFaces)
      if ((!anySensible || sensible(g)) && find(g) == find(best)) chosen[g] = true;
  }
  for (int g : withFaces)
    if (chosen[g]) out.chosenGroups.push_back(groupNames[g]);

  bool allChosen = true;
  for (int g : withFaces) allChosen = allChosen && chosen[g];
  if (!allChosen) {
    // Keep the chosen faces and only the vertices they use.
    std::vector<int> remap(P.size(), -1);
    PolygonMesh kept;
    for (size_t f = 0; f < F.size(); ++f) {
      if (!chosen[faceGroup[f]]) continue;
      std::vector<int> q = F[f];
      for (int& v : q) {
        if (remap[v] < 0) {
          remap[v] = static_cast<int>(kept.positions.size());
          kept.positions.push_back(P[v]);
        }
        v = remap[v];
      }
      kept.polygons.push_back(std::move(q));
    }
    out.mesh = std::move(kept);
  }
  return out;
}

} // namespace stylevo::detail
