# The underactuated planar free-floating space robot (spec/60): model, momentum, servo-constraint
# control, Wen–Bayard, relative degree.
trajkit_add_module(underactuated DEPS trajkit::dynamics trajkit::control trajkit::sim)
