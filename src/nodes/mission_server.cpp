#include "mission_server.h"

#include <geometry_msgs/Twist.h>
#include <sensor_msgs/Image.h>
#include <tf2_msgs/TFMessage.h>
#include <visualization_msgs/MarkerArray.h>
#include <boost/make_shared.hpp>

#include <opencv2/imgcodecs.hpp>

#include "assignment1/ros/conversions.h"
#include "assignment1/ros/mission_conversions.h"
#include "assignment1/ros/server_tuning.h"
#include "assignment1/ros/sim_clock_stall.h"

namespace assignment1 {

namespace {

double now() { return ros::Time::now().toSec(); }

}  // namespace

MissionServer::MissionServer(const ServerConfig& config, const ros::NodeHandle& nh, const ros::NodeHandle& pnh)
    : cfg_(withLockstepResolved(config, nh)),
      nh_(nh),
      pnh_(pnh),
      lockstep_(cfg_.lockstep, nh_, pnh_.getNamespace()),
      move_base_nh_([this] {
        ros::NodeHandle nh(nh_);
        nh.setCallbackQueue(&move_base_queue_);
        return nh;
      }()),
      path_(cfg_.plot_path_spacing) {
  // Every topic lockstep counts is declared once, through lockstep_. nh_'s queue is served by
  // the node's spinner thread: tf lookups may wait.
  tf_.setUsingDedicatedThread(true);
  listener_ = lockstep_.feedTf(tf_, nh_);
  // TIAGo's base controller input, as the seed's server drives the corridor (doc/tiago.md).
  cmd_pub_ = lockstep_.advertise<geometry_msgs::Twist>(nh_, "mobile_base_controller/cmd_vel", 10);
  image_pub_ = pnh_.advertise<sensor_msgs::Image>("clusters_image", 1, true);
  markers_pub_ = pnh_.advertise<visualization_msgs::MarkerArray>("tables", 1, true);
  terms_pub_ = pnh_.advertise<CorridorLawTerms>("corridor_law_terms", 100);
  scan_sub_ = lockstep_.subscribe(nh_, "scan", 5, &MissionServer::onScan, this);
  if (cfg_.plot_in_map) map_sub_ = lockstep_.subscribe(nh_, "map", 1, &MissionServer::onMap, this);  // the picture's
  // move_base's news, on its own queue: feedback and result through the action client, and
  // the plan (counted like them).
  for (const std::string& topic : cfg_.plan_topics)
    plan_subs_.push_back(lockstep_.subscribe<nav_msgs::Path>(
        move_base_nh_, topic, 10, [this, topic](const nav_msgs::Path::ConstPtr& m) { onPlan(topic, m); }));
  const std::string mb = cfg_.move_base_action;
  lockstep_.libraryInput<move_base_msgs::MoveBaseActionFeedback>(move_base_nh_, mb + "/feedback");
  lockstep_.libraryInput<move_base_msgs::MoveBaseActionResult>(move_base_nh_, mb + "/result", [this] {
    if (events_.isOpen()) lockstep_.turnSoon();  // the next stage starts at once, not at the next period
  });
  lockstep_.libraryOutput<move_base_msgs::MoveBaseActionGoal>(nh_, mb + "/goal");
  lockstep_.libraryOutput<actionlib_msgs::GoalID>(nh_, mb + "/cancel");
  move_base_ = std::make_unique<MoveBaseClient>(move_base_nh_, cfg_.move_base_action, false);
  server_ = makeActionServer();
  move_base_spinner_.start();
  cfg_.mission.scan_topic = scan_sub_.getTopic();
  cfg_.mission.move_base_name = nh_.resolveName(cfg_.move_base_action);
  // Clients print the frame of the positions they get: it lives beside the action.
  nh_.setParam(cfg_.action_name + "/result_frame", cfg_.mission.result_frame);
  nh_.setParam(cfg_.action_name + "/cluster_image", cfg_.plot_path);
  nh_.setParam(cfg_.action_name + "/tables_topic", markers_pub_.getTopic());
  // Live tuning: dynamic_reconfigure starts from the parameter server, where readServerConfig
  // has just checked every value (and written the defaults of the unset ones), so its first
  // configuration is the one read: the .cfg's ranges are readServerConfig's.
  live_ = cfg_.mission;
  tuning_ = toTuning(live_);
  ros::NodeHandle tuning_nh(pnh_);
  tuning_nh.setCallbackQueue(&tuning_queue_);
  tuning_server_ = std::make_unique<dynamic_reconfigure::Server<ServerTuningConfig>>(tuning_mutex_, tuning_nh);
  tuning_server_->setCallback([this](ServerTuningConfig& c, uint32_t level) { onTuning(c, level); });
  tuning_spinner_.start();
  server_->start();
  lockstep_.start();
  // Sim time going back (a simulator restart) must not leave the action server refusing every
  // new goal as older than the last one (actionlib's goal-stamp rule): watch it in wall time.
  clock_watch_ = nh_.createWallTimer(ros::WallDuration(0.25), [this](const ros::WallTimerEvent&) { watchClock(); });
  ROS_INFO("mission server ready at %s (control law: %s, detector: %s, results in %s)",
           nh_.resolveName(cfg_.action_name).c_str(), mission::modeName(cfg_.mission.law.mode),
           mission::modeName(cfg_.mission.detector.mode), cfg_.mission.result_frame.c_str());
  if (cfg_.lockstep) ROS_INFO("taking part in the simulator's lockstep");
}

std::unique_ptr<MissionServer::ActionServer> MissionServer::makeActionServer() {
  // Each server's goals run against that server, even while watchClock replaces server_.
  auto self = std::make_shared<ActionServer*>(nullptr);
  auto server = std::make_unique<ActionServer>(
      nh_, cfg_.action_name, [this, self](const InfoGoalConstPtr& goal) { execute(*self, goal); }, false);
  *self = server.get();
  return server;
}

void MissionServer::watchClock() {
  const ros::Time now = ros::Time::now();
  if (now.toSec() < clock_seen_.toSec() - cfg_.mission.time_jump_tolerance) jumped_back_ = true;
  clock_seen_ = now;
  // A running goal aborts on the jump by itself (the mission checks time); once none runs,
  // a fresh action server forgets the old goals' stamps, so the next goal is taken.
  if (!jumped_back_ || server_->isActive()) return;
  jumped_back_ = false;
  // The old server's destructor joins its goal thread, which may still be finishing a goal
  // (it holds its own pointer, goal_server_); a goal it took meanwhile ends with it.
  server_.reset();
  server_ = makeActionServer();
  server_->start();
  ROS_WARN(
      "sim time went back (did the simulator restart?): the action server was restarted, so that new "
      "goals are not refused as older than the last one");
}

void MissionServer::onScan(const sensor_msgs::LaserScan::ConstPtr& msg) {
  const std::string why = ros_conversions::scanProblem(*msg, tf_);
  MissionEvent e(MissionEvent::Kind::kScan);
  if (!why.empty()) {
    // Dropped before any algorithm sees it; the mission counts it, to say why if it runs short.
    ROS_WARN_THROTTLE(5.0, "dropping a scan on %s: %s", scan_sub_.getTopic().c_str(), why.c_str());
    e.kind = MissionEvent::Kind::kRejectedScan;
    e.text = why;
  }
  e.scan = msg;
  events_.push(std::move(e));
}

void MissionServer::onPlan(const std::string& topic, const nav_msgs::Path::ConstPtr& msg) {
  MissionEvent e(MissionEvent::Kind::kPlan);
  // The robot's position in move_base's feedback is in the global frame: a plan that cannot be
  // measured against it leaves the distance lines to the straight line.
  if (const std::string why = ros_conversions::fromPathMsg(*msg, cfg_.global_frame, &e.plan); !why.empty())
    ROS_WARN_THROTTLE(10.0, "ignoring the plan on %s: %s", topic.c_str(), why.c_str());
  events_.push(std::move(e));
}

void MissionServer::onTuning(ServerTuningConfig& config, uint32_t level) {
  const std::string fixed = fixTuning(&config, tuning_);  // what goes back to the caller
  if (!fixed.empty()) ROS_WARN("live tuning: %s", fixed.c_str());
  const std::string changes = tuningChanges(tuning_, config);
  tuning_ = config;
  if (level == ~0u) {  // the first call, from setCallback: the parameters as read at start
    if (!changes.empty())
      ROS_WARN("live tuning starts from other values than the parameters read: %s", changes.c_str());
  } else if (!changes.empty()) {
    ROS_INFO("live tuning: %s", changes.c_str());
  }
  MissionEvent e(MissionEvent::Kind::kTuning);
  {
    std::lock_guard<std::mutex> lock(mutex_);
    live_ = withTuning(live_, config);
    e.tuning = std::make_shared<const mission::MissionConfig>(live_);
  }
  events_.push(std::move(e));  // a running goal takes it at its next event (in lockstep: its next turn)
}

void MissionServer::onMap(const nav_msgs::OccupancyGrid::ConstPtr& msg) {
  const size_t cells = size_t(msg->info.width) * size_t(msg->info.height);
  if (msg->data.size() != cells || !(msg->info.resolution > 0.0f)) {
    ROS_WARN("ignoring a map on %s: %zu cells for %u x %u, resolution %g", map_sub_.getTopic().c_str(),
             msg->data.size(), msg->info.width, msg->info.height, double(msg->info.resolution));
    return;
  }
  std::lock_guard<std::mutex> lock(mutex_);
  map_ = msg;
}

void MissionServer::recordPath(double stamp) {
  geometry_msgs::TransformStamped t;
  try {
    t = tf_.lookupTransform(cfg_.global_frame, cfg_.base_frame, ros::Time(stamp));
  } catch (const tf2::TransformException&) {
    try {  // the scan came before the tf of its instant: the latest will do for a picture
      t = tf_.lookupTransform(cfg_.global_frame, cfg_.base_frame, ros::Time(0));
    } catch (const tf2::TransformException& e) {
      ROS_WARN_THROTTLE(10.0, "the picture's path misses a pose: %s", e.what());
      return;
    }
  }
  path_.add(ros_conversions::toPose2D(t.transform));
}

bool MissionServer::locateLaser(const std::string& frame, double stamp, Pose2D* laser, std::string* why) {
  try {
    const geometry_msgs::TransformStamped t =
        // In lockstep the data is in before the turn, and sim time stands still: no wait.
        tf_.lookupTransform(cfg_.mission.result_frame, frame, ros::Time(stamp),
                            ros::Duration(cfg_.lockstep ? 0.0 : 1.0));
    *laser = ros_conversions::toPose2D(t.transform);
    return true;
  } catch (const tf2::TransformException& e) {
    *why = e.what();
    return false;
  }
}

void MissionServer::sendMoveBaseGoal(const Pose2D& pose_b) {
  move_base_msgs::MoveBaseGoal goal;
  goal.target_pose.header.frame_id = cfg_.global_frame;
  goal.target_pose.header.stamp = ros::Time::now();
  goal.target_pose.pose = ros_conversions::toPoseMsg(pose_b);
  // The callbacks may run after this goal is over, even in the next mission's time: they only
  // queue events, stamped with the goal they belong to (the goal's thread drops an older one's).
  const unsigned id = events_.newMoveBaseGoal();
  move_base_->sendGoal(
      goal,
      [this, id](const actionlib::SimpleClientGoalState& state, const move_base_msgs::MoveBaseResultConstPtr&) {
        MissionEvent e(MissionEvent::Kind::kMoveBaseDone, id);
        e.succeeded = state == actionlib::SimpleClientGoalState::SUCCEEDED;
        e.state = state.toString();
        e.text = state.getText();
        events_.push(std::move(e));
      },
      MoveBaseClient::SimpleActiveCallback(),
      [this, id](const move_base_msgs::MoveBaseFeedbackConstPtr& f) {
        MissionEvent e(MissionEvent::Kind::kMoveBaseFeedback, id);
        e.robot = {f->base_position.pose.position.x, f->base_position.pose.position.y};
        events_.push(std::move(e));
      });
}

bool MissionServer::apply(const mission::Mission::Step& step) {
  if (step.cmd) {
    lockstep_.publish(cmd_pub_, boost::make_shared<geometry_msgs::Twist>(ros_conversions::toTwistMsg(*step.cmd)));
  }
  if (step.cancel_move_base) {
    lockstep_.expectOwn(move_base_nh_.resolveName(cfg_.move_base_action + "/cancel"));
    move_base_->cancelGoal();
  }
  for (const std::string& line : step.feedback) {
    ROS_INFO("%s", line.c_str());
    InfoFeedback f;
    f.status = line;
    goal_server_->publishFeedback(f);
    last_feedback_ = ros::WallTime::now();
  }
  if (step.move_base_goal) sendMoveBaseGoal(*step.move_base_goal);
  if (step.law) {
    std_msgs::Header header;
    header.stamp = ros::Time(step.law->stamp);
    header.frame_id = step.law->frame;
    terms_pub_.publish(ros_conversions::toLawTermsMsg(step.law->terms, law_mode_, header));
  }
  if (step.outcome == mission::Mission::Outcome::kActive) return false;
  endTurn(0.0);  // the result's wait for the last feedback line holds up no one
  finish(step);
  return true;
}

void MissionServer::endTurn(double next) {
  if (next <= 0.0) lockstep_.wakeOn({});
  lockstep_.endTurn(next);
}

void MissionServer::finish(const mission::Mission::Step& step) {
  using Outcome = mission::Mission::Outcome;
  if (step.outcome == Outcome::kPreempted) {
    goal_server_->setPreempted(InfoResult(), step.text);
    return;
  }
  if (step.outcome == Outcome::kAborted) {
    ROS_WARN("goal aborted: %s", step.text.c_str());
    goal_server_->setAborted(InfoResult(), step.text);
    return;
  }
  for (size_t i = 0; i < step.tables.size(); ++i) {
    const mission::Table& t = step.tables[i];
    ROS_INFO("table %zu at (%.3f, %.3f) in %s, radius %.3f m", i + 1, t.position.x, t.position.y,
             cfg_.mission.result_frame.c_str(), t.radius);
  }
  publishPictures(step);
  // Feedback and result travel on separate topics, and actionlib clients drop feedback
  // that arrives after the result: give the last line time to get there first (counted from
  // when it went out: the pictures took some of it).
  const ros::WallDuration left = last_feedback_ + ros::WallDuration(cfg_.feedback_grace) - ros::WallTime::now();
  if (left > ros::WallDuration(0)) left.sleep();
  goal_server_->setSucceeded(ros_conversions::toInfoResult(step.tables), step.text);
}

void MissionServer::execute(ActionServer* server, const InfoGoalConstPtr& goal) {
  // The server running this goal: watchClock may replace server_ while the old one still
  // finishes this goal (its destructor joins this thread).
  goal_server_ = server;
  mission::MissionGoal g;
  if (std::string why = ros_conversions::toMissionGoal(*goal, &g); !why.empty()) {
    ROS_WARN("%s", why.c_str());
    goal_server_->setAborted(InfoResult(), why);
    return;
  }
  ROS_INFO("new goal: Pose_B (%.3f, %.3f, %.1f deg), control law %s", g.x, g.y, goal->pose_B_yaw,
           g.motion_control_law ? "on" : "off");
  path_.clear();
  pose_b_ = {g.x, g.y, g.yaw};
  events_.open();
  mission::MissionConfig config;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    config = live_;  // with every change so far; later ones come through the queue
  }
  law_mode_ = config.law.mode;
  detector_mode_ = config.detector.mode;
  mission::Mission mission(config, [this](const std::string& frame, double stamp, Pose2D* laser, std::string* why) {
    return locateLaser(frame, stamp, laser, why);
  });
  // Lockstep: a turn at each scan while scans steer the mission, at move_base's result, and
  // every lockstep_period; the mission sees only what came before the turn, and sim time
  // stands still until the turn is done.
  const auto wake = [&] {
    lockstep_.wakeOn(mission.readsEveryScan() ? std::vector<std::string>{scan_sub_.getTopic()}
                                              : std::vector<std::string>{});
  };
  bool over = apply(mission.start(g, now()));
  wake();
  if (!over) lockstep_.schedule(now() + cfg_.lockstep_period);
  SimClockStall clock(cfg_.clock_stall_timeout);
  while (!over) {
    if (!lockstep_.enabled())
      over = dispatch(events_.take(std::chrono::milliseconds(20)), mission);
    else if (lockstep_.waitTurn(ros::WallDuration(0.02)))
      over = dispatch(events_.take(), mission);
    if (over) break;
    if (goal_server_->isPreemptRequested() || !ros::ok())
      over = apply(mission.cancel());
    else if (clock.stalled())
      over = apply(mission.onClockStalled(cfg_.clock_stall_timeout));
    else if (lockstep_.inTurn() || !lockstep_.enabled())
      over = apply(mission.tick(now(), move_base_->isServerConnected()));
    if (!over && lockstep_.inTurn()) {
      // Connecting to move_base takes wall time, which sim time in lockstep does not wait for:
      // while the mission waits for its action server, a turn holds sim time for up to a
      // period of wall time, so that move_base_timeout is as many wall seconds at least.
      if (mission.stage() == mission::Mission::Stage::kWaitingForMoveBase)
        holdForMoveBase(ros::WallDuration(cfg_.lockstep_period));
      wake();
      endTurn(lockstep_.turnTime() + cfg_.lockstep_period);
    }
  }
  endTurn(0.0);
  events_.close();
}

void MissionServer::holdForMoveBase(ros::WallDuration most) {
  const ros::WallTime until = ros::WallTime::now() + most;
  while (!move_base_->isServerConnected() && ros::WallTime::now() < until && ros::ok())
    ros::WallDuration(0.005).sleep();
}

bool MissionServer::dispatch(std::deque<MissionEvent> events, mission::Mission& mission) {
  using Kind = MissionEvent::Kind;
  // The latest plan first: a plan and move_base's feedback come on separate connections, so
  // their order within one turn's events is chance; a plan applies from the turn it came in.
  for (auto it = events.rbegin(); it != events.rend(); ++it)
    if (it->kind == Kind::kPlan) {
      mission.onPlan(it->plan);
      break;
    }
  for (const MissionEvent& e : events) {
    if (events_.isStale(e)) continue;  // of an older move_base goal
    bool over = false;
    switch (e.kind) {
      case Kind::kScan:
        if (cfg_.plot_in_map) recordPath(e.scan->header.stamp.toSec());
        over = apply(mission.onScan(ros_conversions::toScan(*e.scan), e.scan->header.frame_id, now()));
        break;
      case Kind::kRejectedScan:
        over = apply(mission.onRejectedScan(e.text, now()));
        break;
      case Kind::kMoveBaseFeedback:
        over = apply(mission.onMoveBaseFeedback(e.robot, now()));
        break;
      case Kind::kMoveBaseDone:
        over = apply(mission.onMoveBaseDone(e.succeeded, e.state, e.text, now()));
        break;
      case Kind::kPlan:
        break;  // applied above
      case Kind::kTuning:
        mission.setLawConfig(e.tuning->law);
        mission.setDetectorConfig(e.tuning->detector);
        law_mode_ = e.tuning->law.mode;
        detector_mode_ = e.tuning->detector.mode;
        break;
    }
    if (over) return true;
  }
  return false;
}

}  // namespace assignment1
