// mission::Mission on plain inputs: the stage order, the feedback texts, every limit and
// every way a goal ends. The closed-loop tests (test_mission.cpp) drive the same class
// through the simulator.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "assignment1/mission/mission.h"

using namespace assignment1;
using namespace assignment1::mission;

namespace {

using Outcome = Mission::Outcome;
using Stage = Mission::Stage;

// Tiago's laser: 666 beams over +-1.9199 rad; walls on both sides at +-half_width (m); taken at `stamp`.
Scan corridorScan(double half_width, double stamp) {
  Scan s;
  s.stamp = stamp;
  s.angle_min = -1.9199;
  s.angle_increment = 2 * 1.9199 / 665;
  s.range_min = 0.05;
  s.range_max = 25.0;
  for (int i = 0; i < 666; ++i) {
    const double sb = std::abs(std::sin(s.bearing(size_t(i))));
    s.ranges.push_back(sb > half_width / 25.0 ? float(half_width / sb) : INFINITY);
  }
  return s;
}

// A laser that is always found, 1 m ahead of the map's origin.
bool locateAtOrigin(const std::string&, double, Pose2D* laser, std::string*) {
  *laser = {1.0, 0.0, 0.0};
  return true;
}

MissionConfig config() {
  MissionConfig c;
  c.result_frame = "map";
  c.scan_topic = "/scan";
  c.move_base_name = "/move_base";
  c.detection_scans = 5;  // the cases below feed five
  return c;
}

std::vector<std::string> feedbackOf(const std::vector<Mission::Step>& steps) {
  std::vector<std::string> out;
  for (const Mission::Step& s : steps) out.insert(out.end(), s.feedback.begin(), s.feedback.end());
  return out;
}

// Drives a mission without the law to the start of detection at t = 3 s.
void toDetection(Mission* m, std::vector<Mission::Step>* steps) {
  steps->push_back(m->start({2.0, 0.0, 0.5, false}, 0.0));
  steps->push_back(m->tick(0.1, true));
  steps->push_back(m->onMoveBaseFeedback({0.0, 0.0}, 0.2));
  steps->push_back(m->onMoveBaseDone(true, "SUCCEEDED", "Goal reached.", 3.0));
}

}  // namespace

TEST(Mission, RefusesGoalsWithNonFiniteFields) {
  EXPECT_EQ(Mission::goalProblem({1.0, 2.0, 0.3, true}), "");
  EXPECT_NE(Mission::goalProblem({NAN, 2.0, 0.3, true}).find("pose_B_x"), std::string::npos);
  EXPECT_NE(Mission::goalProblem({1.0, 2.0, INFINITY, true}).find("pose_B_yaw is inf"), std::string::npos);
}

TEST(Mission, RunsTheStagesInTheReportsOrder) {
  Mission m(config(), locateAtOrigin);
  std::vector<Mission::Step> steps;
  steps.push_back(m.start({2.0, 0.0, 0.5, true}, 0.0));
  EXPECT_EQ(m.stage(), Stage::kCorridor);
  double t = 0.0;
  // 30 scans between near walls (in the corridor), then wide ones: the end on the 3rd.
  for (int i = 0; i < 30; ++i) {
    const Mission::Step s = m.onScan(corridorScan(0.45, t += 0.1), "laser", t += 0.1);
    ASSERT_TRUE(s.cmd.has_value());
    EXPECT_DOUBLE_EQ(s.cmd->v, 0.1);
    steps.push_back(s);
  }
  for (int i = 0; i < 3; ++i) steps.push_back(m.onScan(corridorScan(1.5, t += 0.1), "laser", t += 0.1));
  ASSERT_EQ(m.stage(), Stage::kWaitingForMoveBase);
  ASSERT_TRUE(steps.back().cmd.has_value());
  EXPECT_DOUBLE_EQ(steps.back().cmd->v, 0.0) << "the scan that shows the end commands a stop, not the law";
  EXPECT_FALSE(m.tick(t += 0.1, false).move_base_goal) << "no goal before move_base answers";
  const Mission::Step go = m.tick(t += 0.1, true);
  ASSERT_TRUE(go.move_base_goal.has_value());
  EXPECT_DOUBLE_EQ(go.move_base_goal->x, 2.0);
  EXPECT_DOUBLE_EQ(go.move_base_goal->yaw, 0.5);
  steps.push_back(go);
  // move_base's feedback at 20 Hz: a distance line at most once a second.
  int distance_lines = 0;
  for (int i = 0; i < 60; ++i) {
    const Mission::Step s = m.onMoveBaseFeedback({2.0 - 3.0 / (i + 1), 0.0}, t += 0.05);
    distance_lines += int(s.feedback.size());
    if (i == 0) {
      EXPECT_EQ(s.feedback.at(0), "Distance to Pose_B: 3.00 m (straight line, no plan)");
    }
  }
  EXPECT_EQ(distance_lines, 3);  // at 0, 1 and 2 s of the 3 s
  steps.push_back(m.onMoveBaseDone(true, "SUCCEEDED", "Goal reached.", t += 0.05));
  EXPECT_EQ(m.stage(), Stage::kDetection);
  Mission::Step last;
  for (int i = 0; i < 5; ++i) last = m.onScan(corridorScan(1.5, t += 0.1), "laser", t += 0.1);
  steps.push_back(last);
  EXPECT_EQ(last.outcome, Outcome::kSucceeded);
  EXPECT_EQ(last.text, "Found 0 tables (map frame)");
  EXPECT_DOUBLE_EQ(last.laser.x, 1.0);
  EXPECT_EQ(last.scan_frame, "laser");
  std::vector<std::string> fixed_lines, progress;
  for (const std::string& line : feedbackOf(steps)) (isProgressLine(line) ? progress : fixed_lines).push_back(line);
  EXPECT_EQ(fixed_lines, (std::vector<std::string>{kStartedLaw, kCorridorEnd, kStartedMoveBase, kArrived,
                                                   kStartingDetection, kFinishedDetection}));
  // 6.6 s in the corridor, the first scan's command 0.1 m/s from 0.2 s on: one line at 5 s.
  EXPECT_EQ(progress.at(0), "In the corridor: 0.5 m driven in 5 s (commanded speed x time)");
  EXPECT_EQ(progress.size(), 1u) << "one (the distance lines are counted above)";
  EXPECT_FALSE(m.active());
}

TEST(Mission, ADistanceLineIsNotRepeated) {
  // The final turn on the spot at Pose_B: the distance stays the same, so does the line.
  Mission m(config(), locateAtOrigin);
  m.start({2.0, 0.0, 0.5, false}, 0.0);
  ASSERT_TRUE(m.tick(0.1, true).move_base_goal.has_value());
  std::vector<std::string> lines;
  double t = 0.1;
  for (int i = 0; i < 80; ++i) {  // 4 s at 20 Hz standing 0.09 m short, then 1 s a little nearer
    const Mission::Step s = m.onMoveBaseFeedback({i < 60 ? 1.91 : 1.95, 0.0}, t += 0.05);
    lines.insert(lines.end(), s.feedback.begin(), s.feedback.end());
  }
  EXPECT_EQ(lines, (std::vector<std::string>{"Distance to Pose_B: 0.09 m (straight line, no plan)",
                                             "Distance to Pose_B: 0.05 m (straight line, no plan)"}));
}

TEST(Mission, WithoutTheLawItStartsWithMoveBase) {
  Mission m(config(), locateAtOrigin);
  std::vector<Mission::Step> steps;
  toDetection(&m, &steps);
  EXPECT_EQ(feedbackOf(steps),
            (std::vector<std::string>{kStartedMoveBase, "Distance to Pose_B: 2.00 m (straight line, no plan)", kArrived,
                                      kStartingDetection}));
}

TEST(Mission, RemainingLengthFollowsThePlanFromItsNearestPoint) {
  // An L: 3 m east, then 2 m north.
  const std::vector<Vec2> plan = {{0.0, 0.0}, {3.0, 0.0}, {3.0, 2.0}};
  EXPECT_DOUBLE_EQ(remainingLength(plan, {0.0, 0.0}), 5.0);
  EXPECT_DOUBLE_EQ(remainingLength(plan, {1.0, 0.0}), 4.0) << "on the plan";
  EXPECT_DOUBLE_EQ(remainingLength(plan, {1.0, 0.3}), 0.3 + 4.0) << "beside it: the straight bit, then along";
  EXPECT_DOUBLE_EQ(remainingLength(plan, {-1.0, 0.0}), 1.0 + 5.0) << "before its start";
  EXPECT_DOUBLE_EQ(remainingLength(plan, {3.2, 1.0}), 0.2 + 1.0) << "nearest the second leg";
  EXPECT_DOUBLE_EQ(remainingLength(plan, {3.0, 2.5}), 0.5) << "past its end";
  EXPECT_DOUBLE_EQ(remainingLength({{1.0, 1.0}}, {1.0, 4.0}), 3.0) << "a plan of one pose";
  EXPECT_DOUBLE_EQ(remainingLength({{1.0, 1.0}, {1.0, 1.0}, {2.0, 1.0}}, {1.0, 1.0}), 1.0) << "a repeated pose";
  EXPECT_TRUE(std::isnan(remainingLength({}, {0.0, 0.0})));
  // Round a partition: the straight line to the goal grows, the way along the plan shrinks.
  const std::vector<Vec2> around = {{0.0, 0.0}, {0.0, -2.0}, {2.0, -2.0}, {2.0, 0.0}};
  EXPECT_GT(norm(Vec2{0.0, -2.0} - Vec2{2.0, 0.0}), norm(Vec2{0.0, 0.0} - Vec2{2.0, 0.0}));
  EXPECT_LT(remainingLength(around, {0.0, -2.0}), remainingLength(around, {0.0, 0.0}));
}

TEST(Mission, TheDistanceLineGoesAlongMoveBasesPlanOnceThereIsOne) {
  Mission m(config(), locateAtOrigin);
  m.start({2.0, 0.0, 0.5, false}, 0.0);
  m.onPlan({{0.0, 0.0}, {2.0, 0.0}});  // before move_base has a goal of ours: not this goal's plan
  ASSERT_TRUE(m.tick(0.1, true).move_base_goal.has_value());
  std::vector<std::string> lines;
  auto feed = [&](Vec2 robot, double t) {
    const Mission::Step s = m.onMoveBaseFeedback(robot, t);
    lines.insert(lines.end(), s.feedback.begin(), s.feedback.end());
  };
  feed({0.0, 0.0}, 0.2);
  m.onPlan({{0.0, 0.0}, {0.0, -1.0}, {2.0, -1.0}, {2.0, 0.0}});  // round something
  feed({0.0, -0.5}, 1.2);
  m.onPlan({});  // a plan that went: the straight line again
  feed({0.0, -0.5}, 2.2);
  EXPECT_EQ(lines, (std::vector<std::string>{"Distance to Pose_B: 2.00 m (straight line, no plan)",
                                             "Distance to Pose_B: 3.50 m along move_base's plan",
                                             "Distance to Pose_B: 2.06 m (straight line, no plan)"}));
}

TEST(Mission, TheCorridorSaysHowFarItDroveEveryPeriod) {
  MissionConfig c = config();
  c.corridor_progress_period = 2.0;
  Mission m(c, locateAtOrigin);
  m.start({2.0, 0.0, 0.5, true}, 10.0);
  std::vector<std::string> lines;
  std::vector<double> at;
  for (int i = 1; i <= 61; ++i) {
    const double t = 10.0 + 0.1 * i;
    const Mission::Step s = m.onScan(corridorScan(0.45, t), "laser", t);
    for (const std::string& l : s.feedback) {
      lines.push_back(l);
      at.push_back(t);
    }
  }
  ASSERT_EQ(m.stage(), Stage::kCorridor);
  // 0.1 m/s from the first scan's command (at 10.1 s) on; a line at the first scan 2, 4, 6 s in.
  ASSERT_EQ(lines.size(), 3u);
  EXPECT_EQ(lines[0], "In the corridor: 0.2 m driven in 2 s (commanded speed x time)");
  EXPECT_EQ(lines[2], "In the corridor: 0.6 m driven in 6 s (commanded speed x time)");
  EXPECT_NEAR(at[1], 14.0, 0.11);
  for (const std::string& l : lines) EXPECT_TRUE(isProgressLine(l));
  EXPECT_FALSE(isProgressLine(kStartedLaw));

  c.corridor_progress_period = 0.0;  // none
  Mission quiet(c, locateAtOrigin);
  quiet.start({2.0, 0.0, 0.5, true}, 0.0);
  for (double t = 0.1; t < 12.0; t += 0.1)
    EXPECT_TRUE(quiet.onScan(corridorScan(0.45, t), "laser", t).feedback.empty());
}

TEST(Mission, DetectionAveragesComparableScansOnly) {
  Mission m(config(), locateAtOrigin);
  std::vector<Mission::Step> steps;
  toDetection(&m, &steps);
  Scan shorter = corridorScan(1.5, 3.2);
  shorter.ranges.resize(600);
  EXPECT_EQ(m.onScan(corridorScan(1.5, 2.9), "laser", 3.05).outcome, Outcome::kActive);  // taken before arrival
  EXPECT_EQ(m.onScan(corridorScan(1.5, 3.1), "laser", 3.1).outcome, Outcome::kActive);
  for (int i = 0; i < 6; ++i) {
    EXPECT_EQ(m.onScan(shorter, "laser", 3.2).outcome, Outcome::kActive);
    EXPECT_EQ(m.onScan(corridorScan(1.5, 3.2), "other_laser", 3.2).outcome, Outcome::kActive);
  }
  for (int i = 0; i < 3; ++i) EXPECT_EQ(m.onScan(corridorScan(1.5, 3.3), "laser", 3.3).outcome, Outcome::kActive);
  EXPECT_EQ(m.onScan(corridorScan(1.5, 3.4), "laser", 3.4).outcome, Outcome::kSucceeded);
}

TEST(Mission, AbortsWhenTheTablesCannotBeLocated) {
  Mission m(config(), [](const std::string&, double, Pose2D*, std::string* why) {
    *why = "no tf from laser to map";
    return false;
  });
  std::vector<Mission::Step> steps;
  toDetection(&m, &steps);
  Mission::Step s;
  for (int i = 0; i < 5; ++i) s = m.onScan(corridorScan(1.5, 3.1 + 0.1 * i), "laser", 3.1 + 0.1 * i);
  EXPECT_EQ(s.outcome, Outcome::kAborted);
  EXPECT_EQ(s.text, "Cannot express the tables in 'map': no tf from laser to map");
  EXPECT_TRUE(s.feedback.empty()) << "no 'finished' line for a detection that failed";
}

TEST(Mission, MoveBaseFailingAbortsWithItsStateAndText) {
  Mission m(config(), locateAtOrigin);
  m.start({2.0, 0.0, 0.5, false}, 0.0);
  m.tick(0.1, true);
  const Mission::Step s = m.onMoveBaseDone(false, "ABORTED", "The goal is in an occupied cell", 1.0);
  EXPECT_EQ(s.outcome, Outcome::kAborted);
  EXPECT_EQ(s.text, "move_base did not reach Pose_B (ABORTED): The goal is in an occupied cell");
  EXPECT_FALSE(s.cancel_move_base) << "its goal is over already";
  ASSERT_TRUE(s.cmd.has_value());
  EXPECT_DOUBLE_EQ(s.cmd->v, 0.0);
}

TEST(Mission, EveryStageHasItsLimit) {
  struct Case {
    bool law;
    double at;       // when the mission is ticked (nothing else happens)
    bool connected;  // move_base answering
    bool reach_navigation;
    std::string text;
    bool cancels_move_base;
  };
  const MissionConfig c = config();
  const std::vector<Case> cases = {
      {true, 2.5, true, false, "No laser scan on /scan for 2.0 s", false},
      {false, 10.5, false, false, "No move_base action server at /move_base within 10.0 s", false},
      {false, 301.0, true, true, "move_base did not reach Pose_B within 300.0 s (navigation_time_limit)", true},
  };
  for (const Case& k : cases) {
    Mission m(c, locateAtOrigin);
    m.start({2.0, 0.0, 0.5, k.law}, 0.0);
    if (k.reach_navigation) {
      ASSERT_TRUE(m.tick(0.0, true).move_base_goal.has_value());
    }
    EXPECT_EQ(m.tick(k.at - 1.0, k.connected).outcome, Outcome::kActive);
    const Mission::Step s = m.tick(k.at, k.connected);
    EXPECT_EQ(s.outcome, Outcome::kAborted) << k.text;
    EXPECT_EQ(s.text, k.text);
    EXPECT_EQ(s.cancel_move_base, k.cancels_move_base) << k.text;
  }
  // The corridor's own limit, with scans coming all along.
  Mission m(c, locateAtOrigin);
  m.start({2.0, 0.0, 0.5, true}, 0.0);
  Mission::Step s;
  for (double t = 0.1; t < 201.0 && s.outcome == Outcome::kActive; t += 0.1)
    s = m.onScan(corridorScan(0.45, t), "laser", t);
  EXPECT_EQ(s.text, "The robot did not reach the end of the corridor within 200.0 s (corridor_time_limit)");
  // Detection: one scan, then scans from another laser only.
  Mission d(c, locateAtOrigin);
  std::vector<Mission::Step> steps;
  toDetection(&d, &steps);
  Mission::Step e = d.onScan(corridorScan(1.5, 3.05), "laser", 3.05);
  for (double t = 3.1; t < 24.0 && e.outcome == Outcome::kActive; t += 0.1) e = d.onScan(corridorScan(1.5, t), "x", t);
  EXPECT_EQ(e.text, "The detection did not finish within 20.0 s (detection_time_limit)");
}

TEST(Mission, AStageShortOfScansSaysHowManyWereRejected) {
  Mission m(config(), locateAtOrigin);
  std::vector<Mission::Step> steps;
  toDetection(&m, &steps);
  EXPECT_EQ(m.onScan(corridorScan(1.5, 3.125), "laser", 3.125).outcome, Outcome::kActive);
  Mission::Step s;
  for (double t = 3.25; t < 14.0 && s.outcome == Outcome::kActive; t += 0.25)  // binary fractions: exact
    s = m.onRejectedScan("1998 ranges for 666 angles", t);
  EXPECT_EQ(s.outcome, Outcome::kAborted);
  EXPECT_EQ(s.text,
            "No laser scan on /scan for 2.0 s: 8 of the last 9 scans were rejected (1998 ranges for 666 angles)");
  EXPECT_TRUE(s.tables.empty()) << "never a result from scans it should not trust";
}

TEST(Mission, MoveBaseGoingAwayWhileDrivingStopsTheRobot) {
  Mission m(config(), locateAtOrigin);
  m.start({2.0, 0.0, 0.5, false}, 0.0);
  ASSERT_TRUE(m.tick(0.0, true).move_base_goal.has_value());
  EXPECT_EQ(m.tick(1.0, false).outcome, Outcome::kActive);
  EXPECT_EQ(m.tick(1.5, true).outcome, Outcome::kActive) << "back within the patience: forgotten";
  EXPECT_EQ(m.tick(2.0, false).outcome, Outcome::kActive);
  EXPECT_EQ(m.tick(2.75, false).outcome, Outcome::kActive);
  const Mission::Step s = m.tick(3.25, false);
  EXPECT_EQ(s.outcome, Outcome::kAborted);
  EXPECT_EQ(s.text,
            "The move_base action server at /move_base went away while the robot drove to Pose_B (no server "
            "for 1.0 s, move_base_lost_patience); the robot was stopped");
  ASSERT_TRUE(s.cmd.has_value());
  EXPECT_DOUBLE_EQ(s.cmd->v, 0.0);
}

TEST(Mission, AStalledClockEndsTheGoal) {
  Mission m(config(), locateAtOrigin);
  m.start({2.0, 0.0, 0.5, false}, 0.0);
  ASSERT_TRUE(m.tick(0.0, true).move_base_goal.has_value());
  const Mission::Step s = m.onClockStalled(5.0);
  EXPECT_EQ(s.outcome, Outcome::kAborted);
  EXPECT_EQ(s.text,
            "Sim time stood still for 5.0 s of wall time (is the simulator running?); the robot was told to stop");
  EXPECT_TRUE(s.cancel_move_base);
  ASSERT_TRUE(s.cmd.has_value());
}

TEST(Mission, CancelStopsTheRobotAndMoveBase) {
  Mission m(config(), locateAtOrigin);
  m.start({2.0, 0.0, 0.5, false}, 0.0);
  m.tick(0.1, true);
  const Mission::Step s = m.cancel();
  EXPECT_EQ(s.outcome, Outcome::kPreempted);
  EXPECT_TRUE(s.cancel_move_base);
  ASSERT_TRUE(s.cmd.has_value());
  EXPECT_DOUBLE_EQ(s.cmd->w, 0.0);
  EXPECT_EQ(m.cancel().outcome, Outcome::kActive) << "a goal ends once";
  EXPECT_EQ(m.onScan(corridorScan(1.5, 0.7), "laser", 0.7).outcome, Outcome::kActive);
}

TEST(Mission, TimeJumpingBackAbortsAndTheNextGoalRuns) {
  Mission m(config(), locateAtOrigin);
  m.start({2.0, 0.0, 0.5, true}, 50.0);
  m.onScan(corridorScan(0.45, 50.1), "laser", 50.1);
  const Mission::Step s = m.onScan(corridorScan(0.45, 0.1), "laser", 0.1);
  EXPECT_EQ(s.outcome, Outcome::kAborted);
  EXPECT_EQ(s.text, "Time jumped back from 50.1 s to 0.1 s (did the simulator restart?)");
  m.start({2.0, 0.0, 0.5, true}, 0.2);
  const Mission::Step next = m.onScan(corridorScan(0.45, 0.3), "laser", 0.3);
  EXPECT_EQ(next.outcome, Outcome::kActive);
  ASSERT_TRUE(next.cmd.has_value());
  EXPECT_DOUBLE_EQ(next.cmd->v, 0.1);
}
