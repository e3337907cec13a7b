# Closed-loop simulation: continuous plant (forward dynamics) + sampled controller.
# Boost.Odeint is header-only and used only inside src/simulate.cpp.
trajkit_add_module(sim DEPS trajkit::dynamics PRIVATE_DEPS Boost::headers)
