#pragma once
// Streamlines file (DESIGN.md "File formats"): JSON, versioned, tied to a body by its fingerprint.
//
// {"format": "stylevo-streamlines", "version": 1,
//  "body": {"vertices": V, "faces": F, "hash": "<connectivity hash, 16 hex>", "geometry_hash": "<16 hex>"},
//  "symmetry": 4 | 2,
//  "strokes": [{"weight": w, "segments": [[{"face": f, "bary": [b0, b1, b2]}, {"face": f, "bary": [...]}], ...]}]}
//
// A file matches a body when vertices, faces and the connectivity hash agree (the geometry hash is informative:
// a file made on the default body loads on any generated body, whose domain has the same connectivity).
// Reading validates everything before returning, so nothing is half-loaded: InputError(file, fault) for another
// body, a face out of range, barycentrics that are not a convex combination (tolerance 1e-6), NaN, missing keys
// or wrong types.
#include "core/mesh/body.h"
#include "core/streamlines/anchor_stroke.h"

#include <nlohmann/json.hpp>
#include <string>

namespace stylevo {

nlohmann::json strokesToJson(const Body& body, const StrokeSet& strokes);
StrokeSet strokesFromJson(const nlohmann::json& j, const Body& body, const std::string& source = "streamlines json");

// Writes atomically (a temporary file beside `path`, then rename). Throws InputError(path, ...) on I/O failure.
void writeStrokes(const std::string& path, const Body& body, const StrokeSet& strokes);
StrokeSet readStrokes(const std::string& path, const Body& body);

} // namespace stylevo
