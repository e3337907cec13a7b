#include "kinds.hpp"

namespace trajkit::io {

ProblemKind optimizeTrajectoryKind();  // optimize_trajectory.cpp

std::vector<ProblemKind> allProblemKinds() {
  return {
      kinematicsFkKind(),
      kinematicsIkKind(),
      dynamicsInverseKind(),
      dynamicsSimulateKind(),
      planJointKind(),
      planCartesianKind(),
      designC2dKind(),
      designPlaceKind(),
      designLqrKind(),
      designKalmanKind(),
      designObserverKind(),
      designDecoupleKind(),
      designPidKind(),
      designRobotServoKind(),
      designRobotTrackingKind(),
      optimizeTrajectoryKind(),
  };
}

}  // namespace trajkit::io
