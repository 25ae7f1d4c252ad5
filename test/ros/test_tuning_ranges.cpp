// The live parameters' ranges (cfg/ServerTuning.cfg, which dynamic_reconfigure clamps to) are
// readServerConfig's: each bound is accepted at start and a value just past it refused, so a
// value dynamic_reconfigure takes is one the server would have started with, and the reverse.
#include <gtest/gtest.h>
#include <ros/ros.h>

#include <boost/any.hpp>

#include <cmath>
#include <map>
#include <string>
#include <vector>

#include "assignment1/ros/server_tuning.h"
#include "mission_server.h"

using namespace assignment1;

namespace {

const std::string kNs = "/ranges_server";

// The problems readServerConfig finds with `params` set under kNs (and nothing else).
std::vector<std::string> problemsWith(const std::map<std::string, XmlRpc::XmlRpcValue>& params) {
  ros::NodeHandle nh(kNs);
  ros::param::del(kNs);
  for (auto [name, value] : params) nh.setParam(name, value);
  ParamReader reader(nh);
  readServerConfig(reader);
  return reader.problems();
}

bool names(const std::vector<std::string>& problems, const std::string& name) {
  for (const std::string& p : problems)
    if (p.rfind(kNs + "/" + name + ":", 0) == 0) return true;
  return false;
}

// The other parameter a bound needs so that only this one is tested.
std::map<std::string, XmlRpc::XmlRpcValue> withPartner(const std::string& name, XmlRpc::XmlRpcValue v) {
  std::map<std::string, XmlRpc::XmlRpcValue> p{{name, v}};
  if (name == "max_table_radius") p["min_table_radius"] = 1e-3;  // its lower bound is min_table_radius
  if (name == "min_table_radius") p["max_table_radius"] = 10.0;
  return p;
}

}  // namespace

TEST(TuningRanges, EveryBoundIsReadServerConfigs) {
  const ServerTuningConfig lo = ServerTuningConfig::__getMin__(), hi = ServerTuningConfig::__getMax__();
  ASSERT_TRUE(problemsWith({}).empty()) << "the defaults are accepted";
  int checked = 0;
  for (const auto& p : ServerTuningConfig::__getParamDescriptions__()) {
    if (p->type == "str") continue;  // the modes: below
    boost::any a, b;
    p->getValue(lo, a);
    p->getValue(hi, b);
    for (const bool upper : {false, true}) {
      const boost::any& bound = upper ? b : a;
      XmlRpc::XmlRpcValue at, past;
      if (p->type == "double") {
        const double v = boost::any_cast<double>(bound);
        at = v;
        past = v + (upper ? 1 : -1) * 1e-9 * std::max(1.0, std::abs(v));
      } else {
        const int v = boost::any_cast<int>(bound);
        at = v;
        past = v + (upper ? 1 : -1);
      }
      const std::string which = p->name + (upper ? " at its max" : " at its min");
      EXPECT_FALSE(names(problemsWith(withPartner(p->name, at)), p->name)) << which << " is refused at start";
      EXPECT_TRUE(names(problemsWith(withPartner(p->name, past)), p->name))
          << which << ": just past it is taken at start";
      ++checked;
    }
  }
  EXPECT_EQ(checked, 2 * 27);  // the 29 but the two modes
  for (const auto& [name, good] : std::map<std::string, std::vector<std::string>>{
           {"control_law_mode", {"centering", "report"}}, {"detector_mode", {"circle_fit", "report"}}}) {
    for (const std::string& v : good) EXPECT_FALSE(names(problemsWith({{name, v}}), name)) << name << " " << v;
    EXPECT_TRUE(names(problemsWith({{name, std::string("fast")}}), name)) << name;
  }
}

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_tuning_ranges");
  ros::NodeHandle nh;  // starts the node's connection to the master
  return RUN_ALL_TESTS();
}
