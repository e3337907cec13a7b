# Control design: state-space models, conversions, canonical forms, pole placement,
# observers, decoupling (spec/50 D, E, F), LQ and Kalman (G, H).
trajkit_add_module(control DEPS trajkit::dynamics)
