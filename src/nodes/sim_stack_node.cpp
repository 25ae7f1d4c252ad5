// sim_stack: the simulator, with move_base_lite and the mission server hosted in the same
// process (doc/sim_stack.md, "One process"). Each hosted node keeps its own name, parameters,
// private topics and callback queue, served by a thread of its own, as in a process of its own;
// they still talk only through topics, actions and tf. What changes is the transport: roscpp
// hands a message to a subscriber in the same process directly, where between processes each
// one passes through both nodes' network threads, and in lockstep that hand-over is most of a
// turn's cost. They also share the simulator's clock instead of waiting for /clock.
#include <ros/callback_queue.h>
#include <ros/ros.h>

#include <unistd.h>

#include <atomic>
#include <csignal>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <memory>
#include <sstream>
#include <thread>
#include <type_traits>

#include "assignment1/ros/param_reader.h"
#include "mission_server.h"
#include "move_base_lite.h"
#include "simulator_ros.h"

namespace {

// Whether the master was started by the roslaunch that started this process, which stops it
// right after this node: unregistering each of the hosted nodes' topics and services from it
// on the way out (one call at a time, about 0.3 s) would then change nothing.
bool masterEndsWithOurLaunch() {
  XmlRpc::XmlRpcValue args, result, payload;
  args[0] = ros::this_node::getName();
  if (!ros::master::execute("getPid", args, result, payload, false) ||
      payload.getType() != XmlRpc::XmlRpcValue::TypeInt)
    return false;
  const auto read = [](const std::string& path) {
    std::ifstream f(path);
    return std::string(std::istreambuf_iterator<char>(f), {});
  };
  const int pid = int(payload);
  if (read("/proc/" + std::to_string(getppid()) + "/cmdline").find("roslaunch") == std::string::npos ||
      read("/proc/" + std::to_string(pid) + "/cmdline").find("rosmaster") == std::string::npos)
    return false;
  std::istringstream stat(read("/proc/" + std::to_string(pid) + "/stat"));
  std::string pid_field, comm, state;
  int ppid = -1;
  stat >> pid_field >> comm >> state >> ppid;  // (rosmaster's comm has no spaces)
  return ppid == getppid();
}

// A hosted node: its handles (namespace "/", private namespace <stack's namespace>/<name>) on
// one callback queue, and the thread that serves it.
struct Hosted {
  explicit Hosted(const std::string& name, const ros::M_string& remappings = {})
      : nh("", remappings), pnh(ros::NodeHandle("", remappings), name) {
    nh.setCallbackQueue(&queue);
    pnh.setCallbackQueue(&queue);
  }
  ros::CallbackQueue queue;
  ros::NodeHandle nh, pnh;
  // One thread: lockstep counts a message as handled once the callbacks before it have run.
  ros::AsyncSpinner spinner{1, &queue};
};

}  // namespace

int main(int argc, char** argv) {
  setvbuf(stdout, nullptr, _IOLBF, 0);
  ros::init(assignment1::simulatorRemappings(argc, argv), "simulator", ros::init_options::NoSigintHandler);
  std::signal(SIGINT, [](int) { assignment1::SimulatorNode::requestStop(); });
  ros::NodeHandle private_nh("~");
  assignment1::ParamReader params(private_nh);
  const assignment1::SimulatorConfig config = assignment1::readSimulatorConfig(params);
  // The hosted nodes' names, relative to this node's namespace; "" hosts none.
  const std::string move_base_name = params.text("host_move_base", "move_base");
  const std::string server_name = params.text("host_server", "server");
  if (params.failed()) return 1;
  std::unique_ptr<assignment1::sim::Simulation> sim = assignment1::loadSimulation(config);
  if (!sim) return 1;
  // The simulator first: its lockstep subscriptions are there when the hosted nodes join.
  assignment1::SimulatorNode node(config, std::move(sim));

  // The hosted nodes start on a thread of their own, since they wait for sim time to start
  // (actionlib does), which the simulator's loop gives them. move_base_lite reads the
  // simulator's collision count and drives nav_vel (TIAGo's twist_mux input), as
  // simulation.launch remaps them.
  std::unique_ptr<Hosted> move_base_host, server_host;
  std::unique_ptr<assignment1::MoveBaseLite> move_base;
  std::unique_ptr<assignment1::MissionServer> server;
  std::atomic<bool> hosted_failed{false};
  // One hosted node from its parameters; with bad ones (their lines logged) the process stops.
  const auto host = [&](auto* node_ptr, std::unique_ptr<Hosted>* h, const std::string& name,
                        const ros::M_string& remappings, auto read_config) {
    *h = std::make_unique<Hosted>(name, remappings);
    assignment1::ParamReader p((*h)->pnh);
    const auto config = read_config(p);
    if (p.failed()) {
      hosted_failed = true;
      assignment1::SimulatorNode::requestStop();
      return false;
    }
    using Node = typename std::remove_reference_t<decltype(*node_ptr)>::element_type;
    *node_ptr = std::make_unique<Node>(config, (*h)->nh, (*h)->pnh);
    (*h)->spinner.start();
    return true;
  };
  std::thread starter([&] {
    if (!move_base_name.empty() && !host(&move_base, &move_base_host, move_base_name,
                                         {{"collisions", private_nh.resolveName("collisions")}, {"cmd_vel", "nav_vel"}},
                                         assignment1::readMoveBaseLiteConfig))
      return;
    if (!server_name.empty()) host(&server, &server_host, server_name, {}, assignment1::readServerConfig);
  });
  node.onStopped([&] {
    if (hosted_failed || !masterEndsWithOurLaunch()) return;
    std::fflush(nullptr);
    ::_exit(0);
  });
  // Until Ctrl-C; it shuts ROS down, which ends the hosted nodes' goals (and a start still
  // waiting for sim time).
  const int code = node.run();
  starter.join();
  for (Hosted* h : {server_host.get(), move_base_host.get()})
    if (h) h->spinner.stop();
  server.reset();
  move_base.reset();
  if (hosted_failed) return 1;
  return code;
}
