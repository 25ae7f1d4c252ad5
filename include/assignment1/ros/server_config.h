// The mission server's parameters (config/server.yaml, doc/server.md): read once at start; the
// live ones are server_tuning.h's. The node itself is src/nodes/mission_server.*.
#pragma once

#include <string>
#include <vector>

#include "assignment1/mission/cluster_plot.h"
#include "assignment1/mission/mission.h"
#include "assignment1/ros/lockstep_participant.h"
#include "assignment1/ros/param_reader.h"

namespace assignment1 {

struct ServerConfig {
  mission::MissionConfig mission;
  std::string global_frame = "map";      // Pose_B's frame
  double feedback_grace = 0.2;           // wall s between the last feedback line and the result
  double clock_stall_timeout = 5.0;      // wall s of sim time standing still during a goal: abort; 0: never
  std::string plot_path;                 // default: $ROS_HOME/assignment1_clusters.png
  mission::PlotConfig plot;              // the robot view
  mission::MapPlotConfig map_plot;       // the map view
  bool plot_in_map = true;               // plot_view: map (over the occupancy map) or robot
  std::string base_frame = "base_link";  // the robot's frame: its path and disc in the picture
  double plot_path_spacing = 0.05;       // m between the path's poses kept for the picture
  std::string action_name = "info";      // where Info.action is served (the seed's client's name)
  std::string move_base_action = "move_base";
  std::vector<std::string> plan_topics;  // move_base's global plan (nav_msgs/Path) on any of these; none: none
  LockstepMode lockstep_mode = LockstepMode::kFollow;  // ~lockstep: true, false, auto (doc/lockstep.md, "Parameters")
  bool lockstep = false;                               // taking part (lockstep_mode resolved when the node starts)
  double lockstep_period = 0.25;                       // sim s between turns while a goal runs, besides one per scan
};

/// Every private parameter of the server, with its default (config/server.yaml lists them).
ServerConfig readServerConfig(ParamReader& params);

}  // namespace assignment1
