// TIAGo's twist_mux in front of the simulated base: which command reaches it.
#include <gtest/gtest.h>

#include "assignment1/sim/twist_mux.h"

namespace assignment1::sim {
namespace {

size_t indexOf(const TwistMux& mux, const std::string& topic) {
  for (size_t i = 0; i < mux.inputs().size(); ++i)
    if (mux.inputs()[i].topic == topic) return i;
  ADD_FAILURE() << topic << " is no input";
  return mux.inputs().size();
}

TEST(TwistMux, AHigherPriorityInputHoldsALowerOneBackForItsTimeout) {
  TwistMux mux(tiagoTwistMux());
  const size_t nav = indexOf(mux, "nav_vel"), key = indexOf(mux, "key_vel");
  EXPECT_TRUE(mux.accept(nav, 0.0));   // navigation alone drives
  EXPECT_TRUE(mux.accept(key, 0.1));   // teleoperation (90) overrides it (10)
  EXPECT_FALSE(mux.accept(nav, 0.2));  // and holds it back
  EXPECT_FALSE(mux.accept(nav, 0.6));  // 0.5 s after the last key_vel: still held
  EXPECT_TRUE(mux.accept(nav, 0.61));  // then navigation drives again
  EXPECT_TRUE(mux.accept(key, 0.7));   // a lower input never holds a higher one back
}

TEST(TwistMux, TheBasesOwnTopicAndCmdVelBypassTheMux) {
  TwistMux mux(tiagoTwistMux());
  const size_t joy = indexOf(mux, "joy_vel"), nav = indexOf(mux, "nav_vel");
  const size_t base = indexOf(mux, "mobile_base_controller/cmd_vel"), cmd = indexOf(mux, "cmd_vel");
  EXPECT_TRUE(mux.accept(joy, 0.0));
  EXPECT_TRUE(mux.accept(base, 0.1));  // the controller takes the latest command, whoever sent it
  EXPECT_TRUE(mux.accept(cmd, 0.1));
  EXPECT_TRUE(mux.accept(nav, 0.7));  // and they hold no mux input back
}

TEST(TwistMux, InputsOfEqualPriorityDoNotHoldEachOtherBack) {
  TwistMux mux(tiagoTwistMux());
  EXPECT_TRUE(mux.accept(indexOf(mux, "joy_vel"), 0.0));
  EXPECT_TRUE(mux.accept(indexOf(mux, "tab_vel"), 0.1));  // both 100
  EXPECT_TRUE(mux.accept(indexOf(mux, "joy_vel"), 0.2));
}

}  // namespace
}  // namespace assignment1::sim
