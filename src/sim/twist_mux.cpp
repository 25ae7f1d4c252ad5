#include "assignment1/sim/twist_mux.h"
namespace assignment1::sim {

bool TwistMux::accept(size_t i, double now) {
  if (i >= inputs_.size()) return false;
  last_[i] = now;
  const TwistMuxInput& in = inputs_[i];
  if (in.direct) return true;
  for (size_t j = 0; j < inputs_.size(); ++j) {
    const TwistMuxInput& other = inputs_[j];
    if (j != i && !other.direct && other.priority > in.priority && now - last_[j] <= other.timeout) return false;
  }
  return true;
}

std::vector<TwistMuxInput> tiagoTwistMux() {
  // tiago_bringup/config/twist_mux/twist_mux_topics.yaml (PAL Robotics), timeouts all 0.5 s.
  return {{"mobile_base_controller/cmd_vel", 0, 0.5, true},
          {"cmd_vel", 0, 0.5, true},
          {"nav_vel", 10, 0.5, false},
          {"servoing_cmd_vel", 20, 0.5, false},
          {"key_vel", 90, 0.5, false},
          {"rviz_joy_vel", 95, 0.5, false},
          {"phone_vel", 98, 0.5, false},
          {"marker_vel", 99, 0.5, false},
          {"joy_vel", 100, 0.5, false},
          {"tab_vel", 100, 0.5, false}};
}

}  // namespace assignment1::sim
