#include "claw/cylinder.h"

namespace clawplan::claw {

const char* CylinderName(Cylinder c) {
  switch (c) {
    case Cylinder::kUpper: return "upper";
    case Cylinder::kLower: return "lower";
    case Cylinder::kLeft: return "left";
    case Cylinder::kRight: return "right";
  }
  return "unknown";
}

const char* ValveCommandName(ValveCommand command) {
  switch (command) {
    case ValveCommand::kHold: return "hold";
    case ValveCommand::kInflate: return "inflate";
    case ValveCommand::kVent: return "vent";
  }
  return "unknown";
}

}  // namespace clawplan::claw
