#include "core/pattern/pattern_export.h"

#include "core/pattern/pattern_drawing.h"
#include "core/util/atomic_file.h"
#include "core/util/error.h"

#include <cstdio>
#include <filesystem>
#include <utility>

namespace stylevo {

nlohmann::json sewingJson(const Pattern& pattern) {
  nlohmann::json j;
  j["format"] = "stylevo-sewing";
  j["version"] = 1;
  j["design"] = {{"name", pattern.designName}, {"id", pattern.designId}};
  j["size"] = pattern.sizeLabel;
  j["units"] = "cm";
  j["options"] = {{"seamAllowance", pattern.options.seamAllowance},
                  {"hemAllowance", pattern.options.hemAllowance},
                  {"notchEvery", pattern.options.notchEvery},
                  {"reductionAlong", pattern.options.reductionAlong},
                  {"reductionAcross", pattern.options.reductionAcross}};
  j["marker"] = {{"sheetWidth", pattern.layout.sheetWidth},
                 {"length", pattern.layout.length},
                 {"utilisation", pattern.layout.utilisation}};
  j["pieces"] = nlohmann::json::array();
  for (int i = 0; i < static_cast<int>(pattern.pieces.size()); ++i) {
    const PatternPiece& p = pattern.pieces[i];
    nlohmann::json pj = {{"id", pieceId(pattern, i)},
                         {"name", p.name},
                         {"panel", p.panel},
                         {"quantity", p.quantity},
                         {"area3d", p.area3d},
                         {"area2d", p.area2d},
                         {"areaRatio", p.distortion.areaRatio},
                         {"maxStretch", p.distortion.maxStretch},
                         {"p95Stretch", p.distortion.p95Stretch},
                         {"flagged", p.distortion.flagged},
                         {"offset", {p.offset.x(), p.offset.y()}},
                         {"turned", p.turned}};
    if (p.distortion.flagged) pj["flagReason"] = p.distortion.flagReason;
    if (p.mirrorPiece >= 0) pj["mirror"] = pieceId(pattern, p.mirrorPiece);
    pj["edges"] = nlohmann::json::array();
    for (int k = 0; k < static_cast<int>(p.edges.size()); ++k) {
      const PieceEdge& e = p.edges[k];
      nlohmann::json ej = {{"edge", k},
                           {"kind", edgeKindName(e.kind)},
                           {"length3d", e.length3d},
                           {"length2d", e.length2d},
                           {"allowance", e.allowance}};
      if (e.seam >= 0) {
        ej["seam"] = e.seam;
        ej["sewsTo"] = {{"piece", pieceId(pattern, e.otherPiece)}, {"edge", e.otherEdge}};
      }
      pj["edges"].push_back(ej);
    }
    for (const PanelCutPath& c : p.cuts) pj["tubeCuts"].push_back({{"length", c.length}});
    j["pieces"].push_back(pj);
  }
  j["seams"] = nlohmann::json::array();
  for (int s = 0; s < static_cast<int>(pattern.seams.size()); ++s) {
    const Seam& sm = pattern.seams[s];
    j["seams"].push_back({{"seam", s},
                          {"a", {{"piece", pieceId(pattern, sm.pieceA)}, {"edge", sm.edgeA}}},
                          {"b", {{"piece", pieceId(pattern, sm.pieceB)}, {"edge", sm.edgeB}}},
                          {"length3d", sm.length3d},
                          {"length2dA", sm.length2dA},
                          {"length2dB", sm.length2dB},
                          {"notches", sm.notchArcLengths}});
  }
  return j;
}

std::string patternSummary(const Pattern& pattern) {
  std::string out;
  char line[800];
  for (const PatternPiece& p : pattern.pieces) {
    int seams = 0;
    for (const PieceEdge& e : p.edges) seams += e.kind != EdgeKind::Garment;
    std::snprintf(line, sizeof line,
                  "%-28s %8.1f -> %8.1f cm^2  area %+5.1f %%  stretch p95 %4.1f %% max %5.1f %%  %2d seams  %s%s\n",
                  p.name.c_str(), p.area3d, p.area2d, 100.0 * (p.distortion.areaRatio - 1.0),
                  100.0 * p.distortion.p95Stretch, 100.0 * p.distortion.maxStretch, seams, p.quantity.c_str(),
                  p.distortion.flagged ? ("  [" + p.distortion.flagReason + "]").c_str() : "");
    out += line;
  }
  std::snprintf(line, sizeof line, "marker: %.1f cm on a %.0f cm sheet, utilisation %.1f %%, %zu pieces, %zu seams\n",
                pattern.layout.length, pattern.layout.sheetWidth, 100.0 * pattern.layout.utilisation,
                pattern.pieces.size(), pattern.seams.size());
  out += line;
  return out;
}

ExportResult exportPattern(const Pattern& pattern, const std::string& directory) {
  if (pattern.pieces.empty()) throw Error("pattern export: the pattern has no pieces");
  // Everything in memory first: a failure here leaves the directory untouched.
  std::vector<std::pair<std::string, std::string>> files;
  files.emplace_back("pieces.svg", patternSvg(pattern));
  files.emplace_back("pieces.dxf", patternDxf(pattern));
  files.emplace_back("pieces.pdf", patternPdf(pattern));
  files.emplace_back("pieces-tiled-a4.pdf", patternTiledPdf(pattern, PaperSize::A4));
  files.emplace_back("pieces-tiled-letter.pdf", patternTiledPdf(pattern, PaperSize::Letter));
  files.emplace_back("sewing.json", sewingJson(pattern).dump(2) + "\n");
  std::error_code ec;
  std::filesystem::create_directories(directory, ec);
  if (ec) throw InputError(directory, "cannot create the directory (" + ec.message() + ")");
  ExportResult result;
  for (const auto& [name, text] : files) {
    const std::string path = (std::filesystem::path(directory) / name).string();
    writeFileAtomically(path, text);
    result.files.push_back(path);
  }
  return result;
}

} // namespace stylevo
