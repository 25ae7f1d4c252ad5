// A planar velocity: what a controller commands and what odometry measures.
#pragma once

namespace assignment1 {

struct Twist {
  double v = 0.0;  // forward, m/s
  double w = 0.0;  // counter-clockwise, rad/s
};

}  // namespace assignment1
