#include "robot/driver/cylinder.h"

#include <string>

namespace clawplan::claw {

Status CheckCylinder(Cylinder c) {
  if (!IsValidCylinder(c)) {
    return InvalidArgument("cylinder index " + std::to_string(CylinderIndex(c)) + " is not 0..3");
  }
  return Status::Ok();
}

const char* CylinderName(Cylinder c) {
  switch (c) {
    case Cylinder::kUpper:
      return "upper";
    case Cylinder::kLower:
      return "lower";
    case Cylinder::kLeft:
      return "left";
    case Cylinder::kRight:
      return "right";
  }
  return "unknown";
}

const char* ValveCommandName(ValveCommand command) {
  switch (command) {
    case ValveCommand::kHold:
      return "hold";
    case ValveCommand::kInflate:
      return "inflate";
    case ValveCommand::kVent:
      return "vent";
  }
  return "unknown";
}

}  // namespace clawplan::claw
