#pragma once
// Which joints a closing finger moves, and where they head: the start of every closing sweep.
#include <vector>

#include "graspgen/core/types.hpp"

namespace graspgen {

struct HandModel;

// the joints of the finger that close: not locked (by a finger placed before, sharing them), not
// its abduction
void closingJoints(const HandModel& hand, const std::vector<bool>& locked, int finger, std::vector<int>& moving);
// q0 with each moving joint at its limit farther from q0 (where closing heads)
void farLimits(const HandModel& hand, const std::vector<int>& moving, const VecX& q0, VecX& q1);

}  // namespace graspgen
