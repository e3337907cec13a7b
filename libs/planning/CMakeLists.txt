trajkit_add_module(planning DEPS trajkit::kinematics)
