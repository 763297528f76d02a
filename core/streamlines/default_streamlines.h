#pragma once
// Default anchor streamlines in the spirit of Loomis' muscle lines (paper Fig. 3): limbs lengthwise (front, back,
// outer, inner), hamstrings, the spine (back midline and erector lines) and the front midline, pectoral and
// deltoid fans, the abdominal V and the obliques, gluteal lines. Built from the garment domain's anatomy (frame,
// skeleton joints, landmarks, midlines): every guide point is a ray from a joint or a torso axis point in a
// direction given in the body frame, so the lines follow the body's size; the points where the rays leave the
// domain surface (FaceBvh) are joined by surface paths (SurfacePathTracer). On loaded bodies the joints are
// estimates that may lie outside a limb or just under its skin: a ray origin less than 1.5 cm inside is moved to
// the middle of the body's chord through its closest surface point, so every ray starts well inside.
#include "core/anatomy/garment_domain.h"
#include "core/streamlines/anchor_stroke.h"

#include <string>
#include <vector>

namespace stylevo {

// Rebuilds the default streamlines on any domain with anatomy (4-direction symmetry). Throws Error naming the
// line when fewer than two of its guide rays leave the surface on the line's side of the sagittal plane.
StrokeSet defaultStreamlines(const GarmentDomain& domain);
// Names of the strokes defaultStreamlines returns, in order ("left_arm_front", ..., "right_gluteal_lower").
std::vector<std::string> defaultStreamlineNames();

// assets/streamlines/default.json.
std::string defaultStreamlinesPath();
// The stored default streamlines when the file matches the domain's connectivity, else defaultStreamlines(domain).
StrokeSet loadDefaultStreamlines(const GarmentDomain& domain);

} // namespace stylevo
