#pragma once
// The task-frame graph of spec/30 §S2 (book §4.1, fig. 4.1–4.2) and the via-point format of
// §4.5: a Cartesian goal is T_{0,m} = COORD(s)·POS·TOOL⁻¹ (4.5), (4.46), where COORD may ride
// on a conveyor whose belt frame moves on a straight line, T_{B,CONV}(s) (4.118).
#include <functional>
#include <optional>
#include <string>

#include "trajkit/core/frame.hpp"

namespace trajkit {

/// The conveyor's geometry, (4.118): T_{B,CONV}(s) = [[A_{B,CONV}, b_CONV + e_CONV·s], [0, 1]].
/// The belt does not rotate, so A_{B,CONV} and e_CONV are constant.
struct ConveyorModel {
  Mat3 A_B_CONV = Mat3::Identity();   ///< belt-frame orientation in K_B
  Vec3 b_CONV = Vec3::Zero();         ///< belt-frame origin at s = 0, in K_B
  Vec3 e_CONV = Vec3::UnitX();        ///< unit direction of travel, in K_B

  /// Belt plane and travel parallel to the base plane [x_B, y_B]   (4.119)–(4.120):
  /// A_{B,CONV} = Rot(z, φ_CONV), e_CONV = (C_φ, S_φ, 0).
  static ConveyorModel planar(double phiConv, const Vec3& bConv);

  Frame T_B_CONV(double s) const;  ///< (4.118)
  /// Throws (bad input) unless ‖e_CONV‖ = 1 and A_{B,CONV} is a rotation.
  void validate() const;
};

/// The conveyor's motion at one instant: measured s(t) and its derivatives (4.121)–(4.122).
struct ConveyorState {
  double s = 0;    ///< belt travel, m
  double sd = 0;   ///< ṡ, m/s
  double sdd = 0;  ///< s̈, m/s²
};

/// s(t) as a function of absolute time (the measured signal, or a test profile).
using ConveyorSignal = std::function<ConveyorState(double t)>;

/// s(t) = s₀ + v t + ½ a t² (a = 0: constant speed; v = a = 0: stopped).
ConveyorSignal conveyorProfile(double s0, double v, double a = 0.0);
/// Runs at speed v until t_stop, then decelerates at `decel` (> 0) to rest and stays there.
ConveyorSignal conveyorStopping(double s0, double v, double tStop, double decel);

/// A COORD frame: either fixed in K₀, or COORD(s) = T_{B,0}⁻¹·T_{B,CONV}(s)·T_{CONV,X} (4.2)
/// [FIX-E1], where T_{CONV,X} is the chain T_{CONV,BLOCK}·T_{BLOCK,HOLE} (or T_{CONV,FEAT}).
struct CoordFrame {
  Frame fixed;                          ///< COORD in K₀ when not on a conveyor
  std::optional<ConveyorModel> conveyor;
  Frame T_B_0;                          ///< robot base in K_B (conveyor case)
  Frame T_CONV_X;                       ///< the chain from the belt frame (conveyor case)

  static CoordFrame stationary(const Frame& T_0_coord);
  static CoordFrame onConveyor(const Frame& T_B_0, const ConveyorModel& conveyor,
                               const Frame& T_CONV_X);

  bool moving() const { return conveyor.has_value(); }
  /// COORD(s)   (4.2); s is ignored when stationary.
  Frame at(double s) const;
  /// Velocity and acceleration of COORD's origin in K₀: A_{B,0}ᵀe_CONV ṡ and A_{B,0}ᵀe_CONV s̈,
  /// the first terms of (4.124)–(4.125); zero when stationary. COORD never rotates.
  Vec3 originVelocity(double sd) const;
  Vec3 originAcceleration(double sdd) const;
};

/// The peg-in-hole frame graph of fig. 4.1.
struct TaskGraph {
  Frame T_B_0;          ///< robot base in the world
  Frame T_m_E;          ///< end effector in the flange
  ConveyorModel conveyor;
  Frame T_CONV_BLOCK;
  Frame T_BLOCK_HOLE;
  Frame T_HOLE_OBJ;     ///< the object (peg) relative to the hole
  Frame T_E_OBJ;        ///< the object in the gripper (after grasping)

  /// COORD(s) = T_{B,0}⁻¹ T_{B,CONV}(s) T_{CONV,BLOCK} T_{BLOCK,HOLE}   (4.2) [FIX-E1]
  CoordFrame coord() const;
  /// POS = T_{HOLE,OBJ}   (4.3)
  Frame pos() const { return T_HOLE_OBJ; }
  /// TOOL = T_{m,E} before grasping, T_{m,E}·T_{E,OBJ} after   (4.4)
  Frame tool(bool grasped) const { return grasped ? T_m_E * T_E_OBJ : T_m_E; }
  /// T_{0,m} = T_{B,0}⁻¹ T_{B,CONV} T_{CONV,BLOCK} T_{BLOCK,HOLE} T_{HOLE,OBJ} T_{E,OBJ}⁻¹ T_{m,E}⁻¹
  /// written out link by link   (4.1)
  Frame T0mChain(double s) const;
  /// The same by the compact scheme COORD(s)·POS·TOOL⁻¹ with TOOL after grasping   (4.5)
  Frame T0mCompact(double s) const;
};

/// T_{0,m} = COORD·POS·TOOL⁻¹   (4.5), (4.46)
inline Frame flangeGoal(const Frame& coord, const Frame& pos, const Frame& tool) {
  return coord * pos * tool.inverse();
}

/// POS re-expressed in another COORD and TOOL so that the flange pose is unchanged   (4.70)–(4.72):
/// POS_dst = COORD_dst⁻¹·COORD_src·POS_src·TOOL_src⁻¹·TOOL_dst.
Frame reexpress(const Frame& coordSrc, const Frame& pos, const Frame& toolSrc,
                const Frame& coordDst, const Frame& toolDst);

/// Keeping POS while the conveyor moves   (4.6)/(4.7):
/// T_{0,m}(s₂) = COORD(s₂)·COORD(s₁)⁻¹·T_{0,m}(s₁).
Frame conveyorTransfer(const Frame& coordS2, const Frame& coordS1, const Frame& T0mS1);

/// One Cartesian via point (goal frame) of §4.5: COORD, POS, TOOL.
struct CartesianViaPoint {
  CoordFrame coord;
  Frame pos;
  Frame tool;              ///< TOOL: T_{m,E}, or T_{m,E}·T_{E,OBJ} after grasping
  std::string label;       ///< named in errors and in the output ("APPROACH", "MOVE", ...)
  /// Optional minimum duration of the segment ARRIVING at this point (S2.5 [IMPL]); the stop
  /// copy of an exact / the final point always takes 2τ (§S3.2 [DER]).
  double Tmin = 0;
  bool exact = false;      ///< pass exactly (stop): the point is duplicated   (4.22)

  /// T_{0,m} of the goal for conveyor travel s   (4.46)
  Frame T0m(double s) const { return flangeGoal(coord.at(s), pos, tool); }
};

}  // namespace trajkit
