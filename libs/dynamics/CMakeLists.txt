trajkit_add_module(dynamics DEPS trajkit::kinematics Ceres::ceres)
