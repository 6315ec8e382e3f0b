#include "exo/kinematics.hpp"

namespace exo {

const char* segmentName(SegmentId s) {
  switch (s) {
    case SegmentId::Pelvis:
      return "pelvis";
    case SegmentId::RThigh:
      return "right thigh";
    case SegmentId::RShank:
      return "right shank";
    case SegmentId::RFoot:
      return "right foot";
    case SegmentId::LThigh:
      return "left thigh";
    case SegmentId::LShank:
      return "left shank";
    case SegmentId::LFoot:
      return "left foot";
  }
  return "?";
}

const char* jointName(Joint j) {
  switch (j) {
    case Joint::Hip:
      return "hip";
    case Joint::Knee:
      return "knee";
    case Joint::Ankle:
      return "ankle";
  }
  return "?";
}

}  // namespace exo
