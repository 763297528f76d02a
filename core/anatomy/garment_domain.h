#pragma once
// The garment domain: the open surface a garment covers, cut from the body along clean loops (cut planes at
// constant height along a limb/torso axis), as its own Body with maps back to the body mesh.
//
// DECISION (all modules): streamlines, designs and evolution live on the domain's `surface` Body. Their files
// store domain face indices and the domain Body's fingerprint. To move a design to another body with the same
// template (generated bodies), the domain of the new body has the same connectivity (same fingerprint
// connectivity hash), so barycentric coordinates carry over unchanged.
#include "core/anatomy/anatomy.h"
#include "core/mesh/body.h"

#include <vector>

namespace stylevo {

enum class GarmentKind {
  FullSuit,  // all but head, neck, hands, feet; boundary loops: neck, 2 wrists, 2 ankles (5) — the default
  Shorty,    // short sleeves (mid upper arm) and short legs (mid thigh): neck, 2 sleeves, 2 legs (5)
  RashGuard, // torso and arms: neck, 2 wrists, hip bottom (4)
  Leggings,  // waist down to the ankles: waist, 2 ankles (3)
};
std::string garmentKindName(GarmentKind k);            // "full_suit", "shorty", "rash_guard", "leggings"
GarmentKind parseGarmentKind(const std::string& text); // throws Error for unknown text
// The cuts bounding the kind, and how many boundary loops its domain has.
std::vector<CutName> garmentCuts(GarmentKind k);

struct GarmentDomain {
  GarmentKind kind = GarmentKind::FullSuit;
  Body surface; // open manifold, its own Body (name "<body>:<kind>")
  // Domain vertex -> body vertex, or -1 for a vertex made by cutting a face (loaded bodies only);
  // vertexToBodyPoint gives every domain vertex as a body surface point.
  std::vector<int> vertexToBody;
  std::vector<SurfacePoint> vertexToBodyPoint;
  std::vector<int> faceToBody;   // domain face -> the body face containing it
  std::vector<int> bodyToVertex; // body vertex -> domain vertex, -1 outside
  // Restricted to the domain: vertexRegion per domain vertex, landmarks as domain surface points (projected
  // onto the domain when they lie on/just outside its boundary), midlines clipped to the domain, mirror map as
  // domain surface points, mirrorVertex in domain indices (when exact), cuts with edgeLoop in domain indices.
  Anatomy anatomy;

  explicit GarmentDomain(Body s) : surface(std::move(s)) {}

  // Body surface point -> domain surface point (closest point on the domain surface; always valid).
  SurfacePoint toDomain(const Body& body, const SurfacePoint& bodyPoint) const;
  // Domain surface point -> body surface point.
  SurfacePoint toBody(const Body& body, const SurfacePoint& domainPoint) const;
};

// Throws Error naming the cut when a loop cannot be found around its anchor or the result is not an open
// manifold with the expected number of boundary loops.
GarmentDomain makeGarmentDomain(const Body& body, const Anatomy& anatomy, GarmentKind kind = GarmentKind::FullSuit);

} // namespace stylevo
