# Closed-loop simulation: continuous plant (forward dynamics) + sampled controller, and the
# controllers designed on the control module's models (LQG servo).
# Boost.Odeint is header-only and used only inside src/simulate.cpp.
trajkit_add_module(sim DEPS trajkit::dynamics trajkit::control PRIVATE_DEPS Boost::headers)
