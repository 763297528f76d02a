#pragma once
// Internal to core/anatomy: landmark finding, cut planes, region labelling, midlines and measurements, all in
// the canonical frame (x left, y up, z front, floor at y = 0, cm) on raw mesh arrays.
#include "core/anatomy/anatomy.h"
#include "core/anatomy/body_measurements.h"
#include "core/anatomy/mesh_slice.h"

#include <Eigen/Dense>
#include <array>
#include <string>
#include <vector>

namespace stylevo::anatomy_detail {

// q = R (p - origin); the rows of R are left, up, front.
struct Frame {
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
  Eigen::Vector3d origin = Eigen::Vector3d::Zero();
  Eigen::Vector3d toCanonical(const Eigen::Vector3d& p) const { return R * (p - origin); }
  Eigen::Vector3d toBody(const Eigen::Vector3d& q) const { return R.transpose() * q + origin; }
  Eigen::Vector3d dirToBody(const Eigen::Vector3d& d) const { return R.transpose() * d; }
};
Frame frameOf(const Anatomy& a);
Eigen::MatrixX3d canonicalPositions(const Eigen::MatrixX3d& P, const Frame& f);
Skeleton transformSkeleton(const Skeleton& s, const std::function<Eigen::Vector3d(const Eigen::Vector3d&)>& fn);
Landmarks transformLandmarks(const Landmarks& l, const std::function<Eigen::Vector3d(const Eigen::Vector3d&)>& fn);
PartialLandmarks transformLandmarks(const PartialLandmarks& l,
                                    const std::function<Eigen::Vector3d(const Eigen::Vector3d&)>& fn);

// Why a landmark could not be found ("" = found or given), landmarkNames() order.
using LandmarkFaults = std::array<std::string, kLandmarkCount>;

// Landmarks of a body in the canonical frame, guided by an (approximate) skeleton. The known landmarks of `L` are
// kept and guide the others (a given armpit starts the shoulder point's search, a given neck base bounds it); each
// that cannot be found stays unknown and its fault is the Error naming it ("left_armpit: no arm-torso gap ..."); one
// whose fault is set on entry (an earlier stage could not find it) is not searched.
void findLandmarks(const MeshArrays& m, const Skeleton& sk, PartialLandmarks& L, LandmarkFaults& faults);
// All of them (the generator's template): throws the first landmark's fault when one cannot be found.
Landmarks findLandmarks(const MeshArrays& m, const Skeleton& sk);

// Heights derived from the landmarks (shared by cuts, regions and measurements).
struct TrunkLevels {
  double waist = 0, hipBottom = 0, underbust = 0, chin = 0, shoulderCap = 0;
};
TrunkLevels trunkLevels(const Landmarks& l, double height);

// The kCutCount cut planes (canonical, edgeLoop empty), anchors inside the limb/torso.
std::vector<CutLoop> makeCutPlanes(const Landmarks& l, const Skeleton& sk, double height);

// Level 3 region per vertex (canonical positions).
std::vector<Region> labelRegions(const MeshArrays& m, const VertexGraph& g, const Landmarks& l, const Skeleton& sk,
                                 double height);

// Keep the largest connected piece of each region; smaller pieces join the region most of their neighbours have.
void makeRegionsConnected(const VertexGraph& g, std::vector<Region>& regions);

// Front (neck base -> crotch) and back (neck back -> crotch) midlines on the plane x = sagX.
void findMidlines(const MeshArrays& m, const Landmarks& l, const Skeleton& sk, double sagX, SurfacePolyline& front,
                  SurfacePolyline& back);

// Measurements (body_measurements.h definitions) in the canonical frame.
BodyMeasurements measureCanonical(const MeshArrays& m, const Landmarks& l, const Skeleton& sk);

} // namespace stylevo::anatomy_detail
