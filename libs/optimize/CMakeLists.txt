# Trajectory optimisation (spec/70): collocation over the dynamics and time-optimal path
# parameterisation. Ipopt is private: no public header includes it.
trajkit_add_module(optimize DEPS trajkit::dynamics trajkit::planning PRIVATE_DEPS PkgConfig::IPOPT)
