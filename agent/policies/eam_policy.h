// Policies that keep an Environmental Attributes Map (agent/eam): its
// parameters (room classifier by name, propagation, diffusion and its sampler)
// and the factory the shared loop calls each episode. "eam-frontier" explores
// the nearest frontier as "frontier" does while keeping the EAM, so its room
// map is scored (SUC, EPP) in every episode; with explore_only=1 it is the
// paper's component validation (`zsonbench eval eam`). The MHR policy reads
// the same EAM.
#pragma once

#include <vector>

#include "agent/eam/inpainter_input.h"
#include "agent/policies/navigation_loop.h"
#include "agent/policies/policy.h"

namespace zsn::agent {

// The EAM's declared parameters (with defaults): the room classifier's
// (room_classifier and each registered kind's own flags), then the map's and
// the inpainter's.
std::vector<ParamSpec> EamParams();
// The inpainter's wall rule from the eam_wall_* parameters.
eam::WallRule WallRuleFrom(const Params& params, const std::vector<ParamSpec>& specs);
// The factory for an EAM with the flags in `given` (absent ones at their
// defaults); the classifier and the diffusion model are loaded once per
// process and shared. Unknown classifier names are errors naming the known
// ones.
EamFactory EamFactoryFrom(const Params& given);

}  // namespace zsn::agent
