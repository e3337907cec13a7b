# Identification of inertial parameters and friction (spec/90): regressor in the identification
# layout, base parameters, excitation, preprocessing, OLS/WLS and the physically consistent
# Ceres fit. Ceres is used only inside src/ (nls.cpp), Ipopt only through optimize::solveNlp
# (excitation.cpp); public headers hold Eigen types only.
trajkit_add_module(identify DEPS trajkit::dynamics trajkit::planning PRIVATE_DEPS trajkit::optimize Ceres::ceres)
