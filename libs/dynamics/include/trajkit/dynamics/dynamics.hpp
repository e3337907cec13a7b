#pragma once
// The dynamics module in one include (no Ceres; see jet.hpp for ceres::Jet).
#include "trajkit/dynamics/coriolis.hpp"
#include "trajkit/dynamics/crba.hpp"
#include "trajkit/dynamics/energy.hpp"
#include "trajkit/dynamics/forward_dynamics.hpp"
#include "trajkit/dynamics/friction.hpp"
#include "trajkit/dynamics/lagrange.hpp"
#include "trajkit/dynamics/options.hpp"
#include "trajkit/dynamics/regressor.hpp"
#include "trajkit/dynamics/rnea.hpp"
#include "trajkit/dynamics/rnea_derivatives.hpp"
#include "trajkit/dynamics/workspace.hpp"
