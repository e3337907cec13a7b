# FCL scenes and robot geometry, OMPL planning in joint space, certification (spec/80).
# FCL, OMPL and Boost stay in src/: the public headers use Eigen and trajkit types only.
trajkit_add_module(collision DEPS trajkit::planning trajkit::optimize PRIVATE_DEPS fcl trajkit_ompl)
