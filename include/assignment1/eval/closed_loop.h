// The core libraries closing their loops on the simulation core, with no ROS in between:
// the navigator as the move_base_lite node runs it, and the whole mission as the server
// node runs it (with the navigator as its move_base), for tests, benchmarks and evaluation.
// The loops themselves are in src/eval/closed_loop.cpp (library assignment1_eval).
#pragma once

#include <string>
#include <vector>

#include "assignment1/common/grid.h"
#include "assignment1/mission/mission.h"
#include "assignment1/nav/costmap.h"
#include "assignment1/nav/navigator.h"
#include "assignment1/sim/simulation.h"

namespace assignment1::closed_loop {

/// The map the simulator node publishes (its default 0.5 m margin).
Grid staticMapOf(const sim::World& world, double resolution = 0.05);

struct DriveResult {
  nav::Navigator::Outcome outcome = nav::Navigator::Outcome::kActive;
  std::string text;
  double seconds = 0.0;  // sim time taken
  uint32_t collisions = 0;
};

/// nav::Navigator driving the simulated robot to `goal`, as move_base_lite drives it, at
/// `controller_frequency`, for at most `timeout` of sim time.
DriveResult driveTo(sim::Simulation& sim, const Pose2D& goal, const nav::NavigatorConfig& nav_config = {},
                    const nav::CostmapConfig& costmap_config = {}, double timeout = 200.0,
                    double controller_frequency = 20.0);

/// `count` noisy scans that the simulator's laser takes from a robot standing at `pose`.
std::vector<Scan> laserScans(const sim::World& world, const Pose2D& pose, int count, unsigned seed);

struct MissionRun {
  mission::Mission::Outcome outcome = mission::Mission::Outcome::kActive;
  std::string text;                    // the goal's final status text
  std::vector<std::string> feedback;   // every line, in order
  std::vector<mission::Table> tables;  // in the map frame
  bool corridor_done = false;          // the law's stage ended at the corridor's end
  double corridor_seconds = 0.0;       // sim time from the goal to the corridor's end
  Pose2D corridor_end_pose;            // ground truth when it ended
  double seconds = 0.0;                // sim time from the goal to its end
  uint32_t collisions = 0;
};

/// The whole mission in-process: mission::Mission (what the server node runs) fed by the
/// simulator's scans, with nav::Navigator (what move_base_lite runs) as its move_base, at
/// the controller rate. `corridor_only` stops when the corridor stage is over.
MissionRun runMission(sim::Simulation& sim, const mission::MissionGoal& goal, mission::MissionConfig config,
                      bool corridor_only = false, const nav::NavigatorConfig& nav_config = {},
                      const nav::CostmapConfig& costmap_config = {}, double controller_frequency = 20.0);

/// The mission's corridor stage alone: the law from the robot's pose to the corridor's end.
MissionRun driveCorridor(sim::Simulation& sim, const mission::CorridorLawConfig& law);

}  // namespace assignment1::closed_loop
