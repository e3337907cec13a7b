#pragma once
// Pieces shared by the URDF reader's two halves (urdf_import.cpp: the chain through urdfdom;
// urdf_geometry.cpp: the <collision> elements through TinyXML, which knows their lines).
#include <map>
#include <string>
#include <vector>

#include <urdf_model/pose.h>

#include "trajkit/io/urdf.hpp"

namespace trajkit::urdf_detail {

/// A URDF pose (xyz, quaternion from rpy) as a Frame.
Frame toFrame(const urdf::Pose& pose);

/// Name suffixes of the two end spheres that stand for a capsule's caps in an exported URDF
/// (URDF has no capsule): "<name>__cap_a" at the −z end, "<name>__cap_b" at the +z end.
inline const char* const kCapsuleCapA = "__cap_a";
inline const char* const kCapsuleCapB = "__cap_b";

/// The <collision> shapes of every <link> of a URDF document, keyed by link name, poses in the
/// link's URDF frame (box, cylinder along local z centred at the origin, sphere, mesh with
/// scale; the <origin>). A cylinder with the two end spheres of kCapsuleCapA/B (same radius,
/// centres at ∓length/2 on its axis) is read back as one capsule. Mesh files are relative to
/// the document's folder; file:// is stripped; package://PKG/... is looked up in ROS_PACKAGE_PATH.
/// Bad geometry (unknown shape, missing or non-positive sizes, unreadable meshes) is BadInput at
/// file:line:column of the element. An unparsable document gives an empty map (urdfdom reports it).
std::map<std::string, std::vector<ShapeSpec>> readCollisions(const std::string& xml, const std::string& file);

}  // namespace trajkit::urdf_detail
