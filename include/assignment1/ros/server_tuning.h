// Live tuning of the mission server (doc/server.md, "Live tuning"): its dynamic_reconfigure
// parameters (cfg/ServerTuning.cfg: the corridor law's gains and terms, the detector's
// thresholds) to and from the mission's configuration. The other parameters are read once, at
// start.
#pragma once

#include <string>

#include "assignment1/ServerTuningConfig.h"
#include "assignment1/mission/mission.h"

namespace assignment1 {

/// The live parameters' values in `m`.
ServerTuningConfig toTuning(const mission::MissionConfig& m);
/// `m` with its live parameters from `t`, everything else kept.
mission::MissionConfig withTuning(mission::MissionConfig m, const ServerTuningConfig& t);
/// What the .cfg's ranges cannot say: a mode must be one of the two (else the one before
/// stays), max_table_radius at least min_table_radius (else raised to it). Fixes `t`, and
/// returns one line per fix ("" when none).
std::string fixTuning(ServerTuningConfig* t, const ServerTuningConfig& before);
/// "kp 1 -> 1.2, detector_mode circle_fit -> report" ("" when nothing changed).
std::string tuningChanges(const ServerTuningConfig& before, const ServerTuningConfig& after);

}  // namespace assignment1
