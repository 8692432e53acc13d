#pragma once
// A vortexPlate time folder read back as the start of a run (startFrom latestTime, or startTime <t>), so that the
// run continues bit for bit. The state (VortexFlowState) is spread over the folder VortexOutput writes:
//   <time>/vortexElements.vtp   the blobs in their order: position, circulation, core (double, exact)
//   <time>/freeSurface.vtp      under a free surface: eta and Phi on every surface panel (double, exact)
//   <time>/uniform/vortexFlow   the rest, 17 significant digits: time, the impulse at the start of the last step
//                               and its time, the last force, sheet circulation and creation report, and the
//                               element, body-panel and surface-panel counts the other files are checked against
//   <time>/uniform/time         the time state (core/time/Time.hpp)
#include <filesystem>
#include <string>

#include "core/time/Time.hpp"
#include "vortex/flow/VortexFlow.hpp"

namespace op::vortex {

// True when the run starts from a written time folder (<case>/<start>/uniform/time exists). A start time other
// than 0 without one is an InputError naming controlDict: vortexPlate has no other way to start there.
bool startsFromTimeFolder(const Time& time);

// The state in <case>/<time.startTimeName()>, checked against the case the flow was read from. Every fault (a
// missing or unreadable file, a count that differs from the case's or between the files, a time that differs from
// uniform/time) is an InputError naming the file and what is wrong; nothing is written.
VortexFlowState readVortexRestart(const Time& time, const VortexFlow& flow);

// The text of <time>/uniform/vortexFlow for the flow's current state.
std::string vortexFlowDictionary(const VortexFlow& flow, const std::string& timeName);

}  // namespace op::vortex
