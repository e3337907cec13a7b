trajkit_add_module(kinematics DEPS trajkit::model)
