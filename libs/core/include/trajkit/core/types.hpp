#pragma once
// Fixed-size Eigen aliases used throughout trajkit, templated on the scalar so that the same
// kinematics and dynamics code runs on double and on ceres::Jet (exact derivatives).
#include <Eigen/Core>

namespace trajkit {

template <class S> using Vec3T = Eigen::Matrix<S, 3, 1>;
template <class S> using Vec6T = Eigen::Matrix<S, 6, 1>;
template <class S> using Mat3T = Eigen::Matrix<S, 3, 3>;
template <class S> using Mat4T = Eigen::Matrix<S, 4, 4>;
template <class S> using Mat6T = Eigen::Matrix<S, 6, 6>;
template <class S> using VecXT = Eigen::Matrix<S, Eigen::Dynamic, 1>;
template <class S> using MatXT = Eigen::Matrix<S, Eigen::Dynamic, Eigen::Dynamic>;
/// 6 x n Jacobian, linear rows first: [v; ω] = J q̇.
template <class S> using Mat6XT = Eigen::Matrix<S, 6, Eigen::Dynamic>;

using Vec3 = Vec3T<double>;
using Vec6 = Vec6T<double>;
using Mat3 = Mat3T<double>;
using Mat4 = Mat4T<double>;
using Mat6 = Mat6T<double>;
using VecX = VecXT<double>;
using MatX = MatXT<double>;
using Mat6X = Mat6XT<double>;

}  // namespace trajkit
