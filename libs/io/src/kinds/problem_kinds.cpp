#include "kinds.hpp"

namespace trajkit::io {

std::vector<ProblemKind> allProblemKinds() {
  return {
      kinematicsFkKind(),
      kinematicsIkKind(),
      dynamicsInverseKind(),
      dynamicsSimulateKind(),
      planJointKind(),
      planCartesianKind(),
      planCollisionFreeKind(),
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
      optimizePathTimingKind(),
      controlSimulateKind(),
      underactuatedSimulateKind(),
      underactuatedRelativeDegreeKind(),
      identifyExcitationKind(),
      identifyParametersKind(),
  };
}

}  // namespace trajkit::io
