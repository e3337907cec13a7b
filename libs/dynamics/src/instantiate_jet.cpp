// ceres::Jet<double, N> instantiations for every N of TRAJKIT_DYNAMICS_JET_SIZES (jet.hpp).
#include "trajkit/dynamics/jet.hpp"
#include "trajkit/dynamics/detail/instantiate.hpp"

namespace trajkit {

#define TRAJKIT_INSTANTIATE_JET(N) TRAJKIT_INSTANTIATE_DYNAMICS(JetN<N>)
TRAJKIT_DYNAMICS_JET_SIZES(TRAJKIT_INSTANTIATE_JET)
#undef TRAJKIT_INSTANTIATE_JET

}  // namespace trajkit
