#include "core/streamlines/strokes_io.h"

#include "core/util/atomic_file.h"

#include "core/util/error.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace stylevo {
namespace {

std::string hex64(std::uint64_t v) {
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(v));
  return buf;
}

const nlohmann::json& member(const nlohmann::json& j, const char* key, const std::string& where,
                             const std::string& source) {
  if (!j.is_object()) throw InputError(source, where + ": expected an object");
  auto it = j.find(key);
  if (it == j.end()) throw InputError(source, where + ": missing key \"" + key + "\"");
  return *it;
}

double number(const nlohmann::json& j, const std::string& where, const std::string& source) {
  if (!j.is_number()) throw InputError(source, where + ": expected a number");
  const double v = j.get<double>();
  if (!std::isfinite(v)) throw InputError(source, where + ": not a finite number");
  return v;
}

int integer(const nlohmann::json& j, const std::string& where, const std::string& source) {
  if (!j.is_number_integer()) throw InputError(source, where + ": expected an integer");
  return j.get<int>();
}

SurfacePoint readPoint(const nlohmann::json& j, const Body& body, const std::string& where, const std::string& source) {
  const int face = integer(member(j, "face", where, source), where + ".face", source);
  if (face < 0 || face >= body.numFaces())
    throw InputError(source, where + ": face " + std::to_string(face) + " out of range [0, " +
                                 std::to_string(body.numFaces()) + ")");
  const nlohmann::json& b = member(j, "bary", where, source);
  if (!b.is_array() || b.size() != 3) throw InputError(source, where + ".bary: expected an array of 3 numbers");
  Eigen::Vector3d bary;
  for (int k = 0; k < 3; ++k) bary(k) = number(b[k], where + ".bary[" + std::to_string(k) + "]", source);
  if (bary.minCoeff() < -1e-6 || std::abs(bary.sum() - 1.0) > 1e-6) {
    std::ostringstream s;
    s << where << ": barycentrics (" << bary(0) << ", " << bary(1) << ", " << bary(2)
      << ") are not a convex combination";
    throw InputError(source, s.str());
  }
  bary = bary.cwiseMax(0.0);
  bary /= bary.sum();
  return SurfacePoint(face, bary);
}

nlohmann::json pointJson(int face, const Eigen::Vector3d& b) {
  return nlohmann::json{{"face", face}, {"bary", {b(0), b(1), b(2)}}};
}

} // namespace

nlohmann::json strokesToJson(const Body& body, const StrokeSet& strokes) {
  const BodyFingerprint& fp = body.fingerprint();
  nlohmann::json j;
  j["format"] = "stylevo-streamlines";
  j["version"] = 1;
  j["body"] = {{"vertices", fp.vertices},
               {"faces", fp.faces},
               {"hash", fp.hex()},
               {"geometry_hash", hex64(fp.geometryHash)},
               {"name", body.name()}};
  j["symmetry"] = symmetryOrder(strokes.symmetry);
  nlohmann::json list = nlohmann::json::array();
  for (const AnchorStroke& s : strokes.strokes) {
    nlohmann::json segs = nlohmann::json::array();
    for (const FaceSegment& seg : s.segments)
      segs.push_back(nlohmann::json::array({pointJson(seg.face, seg.a), pointJson(seg.face, seg.b)}));
    list.push_back({{"weight", s.weight}, {"segments", segs}});
  }
  j["strokes"] = list;
  return j;
}

StrokeSet strokesFromJson(const nlohmann::json& j, const Body& body, const std::string& source) {
  if (!j.is_object()) throw InputError(source, "expected a JSON object");
  const nlohmann::json& format = member(j, "format", "file", source);
  if (!format.is_string() || format.get<std::string>() != "stylevo-streamlines")
    throw InputError(source, "format is not \"stylevo-streamlines\"");
  const int version = integer(member(j, "version", "file", source), "version", source);
  if (version != 1) throw InputError(source, "unsupported version " + std::to_string(version) + " (expected 1)");

  const nlohmann::json& jb = member(j, "body", "file", source);
  const int nv = integer(member(jb, "vertices", "body", source), "body.vertices", source);
  const int nf = integer(member(jb, "faces", "body", source), "body.faces", source);
  const nlohmann::json& hash = member(jb, "hash", "body", source);
  if (!hash.is_string()) throw InputError(source, "body.hash: expected a string");
  const BodyFingerprint& fp = body.fingerprint();
  if (nv != fp.vertices || nf != fp.faces || hash.get<std::string>() != fp.hex())
    throw InputError(source, "made for another body (" + std::to_string(nv) + " vertices, " + std::to_string(nf) +
                                 " faces, hash " + hash.get<std::string>() + "), not " + body.name() + " (" +
                                 std::to_string(fp.vertices) + " vertices, " + std::to_string(fp.faces) +
                                 " faces, hash " + fp.hex() + ")");

  StrokeSet set;
  const int n = integer(member(j, "symmetry", "file", source), "symmetry", source);
  if (n == 4)
    set.symmetry = FieldSymmetry::Four;
  else if (n == 2)
    set.symmetry = FieldSymmetry::Two;
  else
    throw InputError(source, "symmetry " + std::to_string(n) + " is neither 4 nor 2");

  const nlohmann::json& strokes = member(j, "strokes", "file", source);
  if (!strokes.is_array()) throw InputError(source, "strokes: expected an array");
  for (size_t s = 0; s < strokes.size(); ++s) {
    const std::string ws = "stroke " + std::to_string(s);
    AnchorStroke stroke;
    stroke.weight = number(member(strokes[s], "weight", ws, source), ws + ".weight", source);
    if (!(stroke.weight > 0.0)) throw InputError(source, ws + ": weight must be positive");
    const nlohmann::json& segs = member(strokes[s], "segments", ws, source);
    if (!segs.is_array()) throw InputError(source, ws + ".segments: expected an array");
    for (size_t k = 0; k < segs.size(); ++k) {
      const std::string wk = ws + " segment " + std::to_string(k);
      if (!segs[k].is_array() || segs[k].size() != 2)
        throw InputError(source, wk + ": expected an array of two {face, bary} points");
      const SurfacePoint a = readPoint(segs[k][0], body, wk + " point 0", source);
      const SurfacePoint b = readPoint(segs[k][1], body, wk + " point 1", source);
      if (a.face != b.face)
        throw InputError(source, wk + ": its points lie in different faces (" + std::to_string(a.face) + ", " +
                                     std::to_string(b.face) + ")");
      stroke.segments.push_back(FaceSegment{a.face, a.bary, b.bary});
    }
    set.strokes.push_back(std::move(stroke));
  }
  return set;
}

void writeStrokes(const std::string& path, const Body& body, const StrokeSet& strokes) {
  writeFileAtomically(path, strokesToJson(body, strokes).dump() + "\n");
}

StrokeSet readStrokes(const std::string& path, const Body& body) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, "cannot open file");
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception& e) {
    throw InputError(path, std::string("not valid JSON: ") + e.what());
  }
  return strokesFromJson(j, body, path);
}

} // namespace stylevo
