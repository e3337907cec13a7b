// ceres::Jet<double, N> instantiations of TRAJKIT_INSTANTIATE_DYNAMICS_ENERGY_REGRESSOR (detail/instantiate.hpp)
// for every N of TRAJKIT_DYNAMICS_JET_SIZES (jet.hpp); the other groups: instantiate_jet_*.cpp.
#include "trajkit/dynamics/jet.hpp"
#include "trajkit/dynamics/detail/instantiate.hpp"

namespace trajkit {

#define TRAJKIT_INSTANTIATE_JET(N) TRAJKIT_INSTANTIATE_DYNAMICS_ENERGY_REGRESSOR(JetN<N>)
TRAJKIT_DYNAMICS_JET_SIZES(TRAJKIT_INSTANTIATE_JET)
#undef TRAJKIT_INSTANTIATE_JET

}  // namespace trajkit
