#include "trajkit/model/joint_form.hpp"

namespace trajkit {

Robot toGeneralJoints(const Robot& robot) {
  Robot out = robot;
  out.ik_family.clear();
  Frame postPrev;  // P_{i−1}: K_{i−1} in L_{i−1} (identity for the reference frame K_0)
  for (int i = 0; i < robot.dof(); ++i) {
    const DHJoint& j = robot.joints[i];
    if (j.general()) {
      DHJoint g = j;
      g.origin = postPrev * j.origin;
      out.joints[i] = g;
      postPrev = Frame();
      continue;
    }
    const Frame T0 = dhTransform(j, 0.0);
    const bool zType = j.variable == JointVariable::Theta || j.variable == JointVariable::D;
    DHJoint g;
    g.limits = j.limits;
    g.variable = j.revolute() ? JointVariable::Revolute : JointVariable::Prismatic;
    g.axis = zType ? Vec3::UnitZ() : Vec3::UnitX();
    g.origin = zType ? postPrev : postPrev * T0;
    const Frame post = zType ? T0 : Frame();
    // Link i from K_i into L_i = K_i · P_i⁻¹: r_L = P_i r_K, I_L = A_P I_K A_Pᵀ (about the centre of mass)
    LinkInertia& L = out.links[i];
    L.com = post.R * robot.links[i].com + post.p;
    L.inertia = post.R * robot.links[i].inertia * post.R.transpose();
    // and its collision shapes likewise: T_{L_i,s} = P_i · T_{K_i,s}
    if (i + 1 < static_cast<int>(out.geometry.links.size()))
      for (ShapeSpec& s : out.geometry.links[i + 1]) s.pose = post * s.pose;
    out.joints[i] = g;
    postPrev = post;
  }
  out.tool = postPrev * robot.tool;
  return out;
}

}  // namespace trajkit
