#pragma once
// URDF robots: import a serial chain of a URDF model into a Robot of general joints (origin +
// axis), export any Robot as URDF, and write a Robot as a robot file (YAML). The URDF parser
// (liburdfdom) stays inside io's sources.
#include <string>
#include <vector>

#include "trajkit/model/robot.hpp"

namespace trajkit {

/// Which chain of the URDF tree becomes the robot. Empty base_link: the tree's root; empty
/// tip_link: the single leaf below base_link (BadInput naming the leaves when there are several).
struct UrdfChainOptions {
  std::string base_link;
  std::string tip_link;
};

/// What an import or export could not carry over, one sentence per item.
using UrdfWarnings = std::vector<std::string>;

/// Reads the chain base_link → tip_link of a URDF file (see importUrdfText).
Robot importUrdf(const std::string& path, const UrdfChainOptions& chain = {}, UrdfWarnings* warnings = nullptr);

/// The chain base_link → tip_link of a URDF document as a Robot with general joints:
///  - revolute, continuous and prismatic joints become joints (origin = the URDF origin composed
///    with every fixed joint since the previous moving one; axis normalised), K_0 = base_link's frame;
///  - fixed joints are merged: their child link's inertia joins the moving link before them
///    (links before the first moving joint are the base and carry no dynamics), and fixed joints
///    after the last moving joint make the tool frame;
///  - limits: lower/upper → q (none for continuous, or when lower == upper), velocity → qd,
///    effort → tau (0 means unbounded);
///  - <transmission> mechanicalReduction → G, <dynamics> damping → B = damping/G², friction →
///    Tc = ±friction/|G| (URDF's damping and friction act on the joint side);
///  - link inertials (origin, mass, inertia in the inertial frame) → centre of mass and
///    inertia in the link frame. Gravity is the default (0, 0, −9.81) in base_link's frame.
/// Floating and planar joints in the chain are BadInput; mimic tags are ignored with a warning.
Robot importUrdfText(const std::string& xml, const std::string& file, const UrdfChainOptions& chain = {},
                     UrdfWarnings* warnings = nullptr);

/// The robot as a URDF document: links base, link0 … link<m>, tool; a fixed joint base → link0
/// with T_{B,0}, joint1 … joint<m> (the DH rows re-expressed by toGeneralJoints), a fixed joint
/// link<m> → tool with the tool frame. G goes into a SimpleTransmission's mechanicalReduction,
/// G²B and |G|Tc into <dynamics damping friction>; rotor inertia, asymmetric Coulomb
/// friction (written as its mean), its regularisation, the motor circuit and a gravity
/// other than the default are not representable and are reported in `warnings`.
std::string exportUrdf(const Robot& robot, UrdfWarnings* warnings = nullptr);

/// The robot as a robot file (YAML, the form loadRobot reads), numbers written to round-trip.
std::string robotFileText(const Robot& robot);

}  // namespace trajkit
