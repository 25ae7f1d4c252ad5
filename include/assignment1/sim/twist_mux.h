// Which velocity command reaches the base when several nodes send one: TIAGo's twist_mux
// (tiago_bringup) in front of its base controller, as plain data. Inputs with a priority and a
// timeout; a message on an input goes through unless an input of higher priority sent one within
// its timeout. Direct inputs (the controller's own topic) always go through: the controller
// takes the latest command, whoever sent it.
#pragma once

#include <string>
#include <vector>

namespace assignment1::sim {

struct TwistMuxInput {
  std::string topic;     // as the node resolves it
  int priority = 0;      // higher wins; ignored for a direct input
  double timeout = 0.5;  // s without a message: the input no longer holds the others back
  bool direct = false;   // the controller's own input: bypasses the mux
};

class TwistMux {
 public:
  explicit TwistMux(std::vector<TwistMuxInput> inputs) : inputs_(std::move(inputs)), last_(inputs_.size(), -1e300) {}

  const std::vector<TwistMuxInput>& inputs() const { return inputs_; }
  /// A message came on input `i` at time `now` (s): whether it goes to the base. An input of
  /// equal priority does not hold another back (the latest of them goes through).
  bool accept(size_t i, double now);

 private:
  std::vector<TwistMuxInput> inputs_;
  std::vector<double> last_;  // when each input last sent
};

/// TIAGo's: mobile_base_controller/cmd_vel and cmd_vel straight to the base, then twist_mux's
/// inputs with tiago_bringup's priorities (navigation's nav_vel 10, the joystick 100, ...), all
/// with its 0.5 s timeout.
std::vector<TwistMuxInput> tiagoTwistMux();

}  // namespace assignment1::sim
