#pragma once
// One function per problem kind, each in its own file of this folder.
#include <vector>

#include "trajkit/io/problem.hpp"

namespace trajkit::io {

ProblemKind kinematicsFkKind();
ProblemKind kinematicsIkKind();
ProblemKind dynamicsInverseKind();
ProblemKind dynamicsSimulateKind();
ProblemKind planJointKind();
ProblemKind planCartesianKind();
ProblemKind planCollisionFreeKind();
ProblemKind designLqrKind();
ProblemKind designPlaceKind();
ProblemKind designKalmanKind();
ProblemKind designC2dKind();
ProblemKind designObserverKind();
ProblemKind designDecoupleKind();
ProblemKind designPidKind();
ProblemKind designRobotServoKind();
ProblemKind designRobotTrackingKind();
ProblemKind optimizeTrajectoryKind();
ProblemKind optimizePathTimingKind();
ProblemKind controlSimulateKind();
ProblemKind underactuatedSimulateKind();
ProblemKind underactuatedRelativeDegreeKind();
ProblemKind identifyExcitationKind();
ProblemKind identifyParametersKind();

/// The registry, in listing order (problem_kinds.cpp).
std::vector<ProblemKind> allProblemKinds();

}  // namespace trajkit::io
