#pragma once
// Design files (DESIGN.md "File formats"): JSON
//   {"format": "stylevo-design", "version": 1, "name": "...",
//    "body": {"vertices": V, "faces": F, "hash": "<16 hex digits, connectivity>", "geometry": "<16 hex>"},
//    "curves": [ {"segments": [ [{"face": f, "bary": [u, v, w]}, {"face": f, "bary": [u, v, w]}], ... ]}, ... ],
//    "field": [V numbers] (optional), "fitness": number or null,
//    "lineage": {"parents": [...], "operators": [...], "generation": g}}
// Every segment is a pair of {face, bary} points in the same face; consecutive segments meet within 1.5 mm
// (curves joined at a welded node may keep a gap up to the weld distance). The junction graph is not stored: it is
// rebuilt on read (CurveNetwork::fromPolylines). Validated on read: another body (vertex/face counts or
// connectivity hash differ), a face index out of range, barycentrics that are not a convex combination, NaN
// anywhere, missing keys or wrong types: InputError(file, fault), and nothing is returned half-loaded.
// Written atomically (a temporary file beside the target, then rename).
#include "core/design/design.h"
#include "core/mesh/body.h"
#include "core/util/atomic_file.h" // writeFileAtomically, used by the design writers

#include <nlohmann/json.hpp>
#include <string>

namespace stylevo {

nlohmann::json designToJson(const Design& design, const Body& body);
// `source` names the file (or object) in error messages.
Design designFromJson(const nlohmann::json& j, const Body& body, const std::string& source = "design json");

void writeDesign(const std::string& path, const Design& design, const Body& body);
Design readDesign(const std::string& path, const Body& body);

// The fingerprint stored in a design file, without validating the rest (for picking the body to load).
BodyFingerprint readDesignFingerprint(const std::string& path);

} // namespace stylevo
