#include "core/design/design_io.h"

#include "core/util/error.h"

#include <atomic>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <unistd.h>

namespace stylevo {
namespace {

using json = nlohmann::json;

constexpr const char* kFormat = "stylevo-design";
constexpr int kVersion = 1;

std::string hex64(std::uint64_t v) {
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(v));
  return buf;
}

struct Reader {
  const std::string& source;
  [[noreturn]] void fail(const std::string& fault) const { throw InputError(source, fault); }

  const json& key(const json& obj, const char* name, const std::string& where) const {
    if (!obj.is_object()) fail(where + " is not an object");
    auto it = obj.find(name);
    if (it == obj.end()) fail(where + " has no \"" + name + "\"");
    return *it;
  }
  double number(const json& v, const std::string& where) const {
    if (!v.is_number()) fail(where + " is not a number");
    const double x = v.get<double>();
    if (!std::isfinite(x)) fail(where + " is NaN or infinite");
    return x;
  }
  long long integer(const json& v, const std::string& where) const {
    if (!v.is_number_integer()) fail(where + " is not an integer");
    return v.get<long long>();
  }
  const std::string& string(const json& v, const std::string& where) const {
    if (!v.is_string()) fail(where + " is not a string");
    return v.get_ref<const std::string&>();
  }
  const json& array(const json& v, const std::string& where) const {
    if (!v.is_array()) fail(where + " is not an array");
    return v;
  }
  std::uint64_t hex(const json& v, const std::string& where) const {
    const std::string& s = string(v, where);
    if (s.size() != 16 || s.find_first_not_of("0123456789abcdefABCDEF") != std::string::npos)
      fail(where + " is not 16 hex digits");
    return std::stoull(s, nullptr, 16);
  }

  SurfacePoint point(const json& v, const Body& body, const std::string& where) const {
    const long long f = integer(key(v, "face", where), where + ".face");
    if (f < 0 || f >= body.numFaces())
      fail(where + ": face index " + std::to_string(f) + " out of range [0, " + std::to_string(body.numFaces()) + ")");
    const json& b = array(key(v, "bary", where), where + ".bary");
    if (b.size() != 3) fail(where + ".bary has " + std::to_string(b.size()) + " values, not 3");
    Eigen::Vector3d bary;
    for (int k = 0; k < 3; ++k) bary[k] = number(b[k], where + ".bary[" + std::to_string(k) + "]");
    if (bary.minCoeff() < -1e-6 || std::abs(bary.sum() - 1.0) > 1e-6) {
      std::ostringstream os;
      os << where << ": barycentrics (" << bary[0] << ", " << bary[1] << ", " << bary[2]
         << ") are not a convex combination";
      fail(os.str());
    }
    bary = bary.cwiseMax(0.0);
    bary /= bary.sum();
    return SurfacePoint(static_cast<int>(f), bary);
  }
};

BodyFingerprint fingerprintFromJson(const Reader& r, const json& j) {
  const json& b = r.key(j, "body", "design");
  BodyFingerprint fp;
  fp.vertices = static_cast<int>(r.integer(r.key(b, "vertices", "body"), "body.vertices"));
  fp.faces = static_cast<int>(r.integer(r.key(b, "faces", "body"), "body.faces"));
  fp.connectivityHash = r.hex(r.key(b, "hash", "body"), "body.hash");
  if (b.contains("geometry")) fp.geometryHash = r.hex(b["geometry"], "body.geometry");
  return fp;
}

json parseFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, "cannot open the file");
  std::stringstream ss;
  ss << in.rdbuf();
  try {
    return json::parse(ss.str());
  } catch (const json::exception& e) {
    throw InputError(path, std::string("not valid JSON: ") + e.what());
  }
}

} // namespace

json designToJson(const Design& design, const Body& body) {
  const BodyFingerprint& fp = body.fingerprint();
  json j;
  j["format"] = kFormat;
  j["version"] = kVersion;
  j["name"] = design.name;
  j["body"] = {
      {"vertices", fp.vertices}, {"faces", fp.faces}, {"hash", fp.hex()}, {"geometry", hex64(fp.geometryHash)}};
  auto point = [](int face, const Eigen::Vector3d& b) { return json{{"face", face}, {"bary", {b[0], b[1], b[2]}}}; };
  json curves = json::array();
  for (const Curve& c : design.curves.curves) {
    json segs = json::array();
    for (const FaceSegment& s : c.segments) segs.push_back(json::array({point(s.face, s.a), point(s.face, s.b)}));
    curves.push_back({{"segments", segs}});
  }
  j["curves"] = curves;
  if (design.field) {
    json f = json::array();
    for (int i = 0; i < design.field->size(); ++i) f.push_back((*design.field)[i]);
    j["field"] = f;
  }
  j["fitness"] = design.fitness ? json(*design.fitness) : json(nullptr);
  j["lineage"] = {{"parents", design.lineage.parents},
                  {"operators", design.lineage.operators},
                  {"generation", design.lineage.generation}};
  return j;
}

Design designFromJson(const json& j, const Body& body, const std::string& source) {
  const Reader r{source};
  if (!j.is_object()) r.fail("the document is not a JSON object");
  if (r.string(r.key(j, "format", "design"), "format") != kFormat)
    r.fail("format is not \"" + std::string(kFormat) + "\"");
  const long long version = r.integer(r.key(j, "version", "design"), "version");
  if (version != kVersion) r.fail("unsupported version " + std::to_string(version) + " (expected 1)");
  const BodyFingerprint fp = fingerprintFromJson(r, j);
  const BodyFingerprint& mine = body.fingerprint();
  if (!fp.sameConnectivity(mine))
    r.fail("made for another body (" + std::to_string(fp.vertices) + " vertices, " + std::to_string(fp.faces) +
           " faces, hash " + fp.hex() + "), not " + body.name() + " (" + std::to_string(mine.vertices) + " vertices, " +
           std::to_string(mine.faces) + " faces, hash " + mine.hex() + ")");

  Design d;
  if (j.contains("name")) d.name = r.string(j["name"], "name");
  const json& curves = r.array(r.key(j, "curves", "design"), "curves");
  std::vector<SurfacePolyline> polylines;
  for (size_t ci = 0; ci < curves.size(); ++ci) {
    const std::string cw = "curves[" + std::to_string(ci) + "]";
    const json& segs = r.array(r.key(curves[ci], "segments", cw), cw + ".segments");
    if (segs.empty()) r.fail(cw + " has no segments");
    SurfacePolyline line;
    for (size_t si = 0; si < segs.size(); ++si) {
      const std::string sw = cw + ".segments[" + std::to_string(si) + "]";
      const json& s = r.array(segs[si], sw);
      if (s.size() != 2) r.fail(sw + " has " + std::to_string(s.size()) + " points, not 2");
      const SurfacePoint a = r.point(s[0], body, sw + "[0]");
      const SurfacePoint b = r.point(s[1], body, sw + "[1]");
      if (a.face != b.face)
        r.fail(sw + " has its ends in different faces (" + std::to_string(a.face) + ", " + std::to_string(b.face) +
               ")");
      if (!line.empty()) {
        const double gap = (body.position(line.back().end()) - body.position(a)).norm();
        if (gap > 0.15)
          r.fail(sw + " does not start where the previous segment ends (gap " + std::to_string(gap) + " cm)");
      }
      line.push_back(FaceSegment{a.face, a.bary, b.bary});
    }
    polylines.push_back(std::move(line));
  }
  d.curves = CurveNetwork::fromPolylines(body, polylines);

  if (j.contains("field") && !j["field"].is_null()) {
    const json& f = r.array(j["field"], "field");
    if (static_cast<int>(f.size()) != body.numVertices())
      r.fail("field has " + std::to_string(f.size()) + " values for " + std::to_string(body.numVertices()) +
             " vertices");
    DesignField field(body.numVertices());
    for (size_t i = 0; i < f.size(); ++i)
      field[static_cast<int>(i)] = r.number(f[i], "field[" + std::to_string(i) + "]");
    d.field = std::move(field);
  }
  if (j.contains("fitness") && !j["fitness"].is_null()) d.fitness = r.number(j["fitness"], "fitness");
  if (j.contains("lineage")) {
    const json& l = j["lineage"];
    const json& parents = r.array(r.key(l, "parents", "lineage"), "lineage.parents");
    for (size_t i = 0; i < parents.size(); ++i)
      d.lineage.parents.push_back(r.string(parents[i], "lineage.parents[" + std::to_string(i) + "]"));
    const json& ops = r.array(r.key(l, "operators", "lineage"), "lineage.operators");
    for (size_t i = 0; i < ops.size(); ++i)
      d.lineage.operators.push_back(r.string(ops[i], "lineage.operators[" + std::to_string(i) + "]"));
    d.lineage.generation = static_cast<int>(r.integer(r.key(l, "generation", "lineage"), "lineage.generation"));
  } else {
    r.fail("design has no \"lineage\"");
  }
  return d;
}

void writeDesign(const std::string& path, const Design& design, const Body& body) {
  writeFileAtomically(path, designToJson(design, body).dump(1) + "\n");
}

Design readDesign(const std::string& path, const Body& body) {
  return designFromJson(parseFile(path), body, path);
}

BodyFingerprint readDesignFingerprint(const std::string& path) {
  const Reader r{path};
  return fingerprintFromJson(r, parseFile(path));
}

} // namespace stylevo
