// The server's live parameters (cfg/ServerTuning.cfg) against the mission's configuration:
// the .cfg's defaults are the C++ defaults, every live parameter reaches its field and back,
// and the limits the .cfg cannot say are kept. No master needed.
#include <gtest/gtest.h>

#include <dynamic_reconfigure/Config.h>

#include <string>

#include "assignment1/ros/server_tuning.h"

using namespace assignment1;

TEST(Tuning, TheCfgDefaultsAreTheCodesDefaults) {
  const ServerTuningConfig defaults = ServerTuningConfig::__getDefault__();
  EXPECT_EQ(tuningChanges(toTuning(mission::MissionConfig{}), defaults), "")
      << "cfg/ServerTuning.cfg's defaults (right) differ from MissionConfig{}'s (left)";
  EXPECT_EQ(defaults.__getParamDescriptions__().size(), 29u) << "13 of the law, 16 of the detector";
}

TEST(Tuning, EveryLiveParameterReachesItsFieldAndComesBack) {
  // Every number a distinct value (within its range), both modes the non-default one.
  dynamic_reconfigure::Config msg;
  int k = 0;
  for (const auto& p : ServerTuningConfig::__getParamDescriptions__()) {
    ++k;
    if (p->type == "double") {
      dynamic_reconfigure::DoubleParameter d;
      d.name = p->name;
      d.value = 0.5 + 0.01 * k;
      msg.doubles.push_back(d);
    } else if (p->type == "int") {
      dynamic_reconfigure::IntParameter i;
      i.name = p->name;
      i.value = 10 + k;
      msg.ints.push_back(i);
    } else {
      ASSERT_EQ(p->type, "str") << p->name;
      dynamic_reconfigure::StrParameter s;
      s.name = p->name;
      s.value = "report";
      msg.strs.push_back(s);
    }
  }
  ServerTuningConfig t = ServerTuningConfig::__getDefault__();
  ASSERT_TRUE(t.__fromMessage__(msg));
  mission::MissionConfig base;
  base.law.ignored_beams = 7;  // not live: kept
  base.law.laser_offset = 0.3;
  base.detection_scans = 3;
  const mission::MissionConfig m = withTuning(base, t);
  EXPECT_EQ(tuningChanges(t, toTuning(m)), "");
  EXPECT_EQ(m.law.mode, mission::CorridorLawConfig::Mode::kReport);
  EXPECT_EQ(m.detector.mode, mission::DetectorConfig::Mode::kReport);
  EXPECT_EQ(m.law.kp, t.kp);
  EXPECT_EQ(m.detector.max_range, t.max_detection_range);
  EXPECT_EQ(m.law.ignored_beams, 7);
  EXPECT_EQ(m.law.laser_offset, 0.3);
  EXPECT_EQ(m.detection_scans, 3);
}

TEST(Tuning, WhatTheRangesCannotSayIsFixedAndSaid) {
  const ServerTuningConfig before = ServerTuningConfig::__getDefault__();
  ServerTuningConfig t = before;
  EXPECT_EQ(fixTuning(&t, before), "");
  t.control_law_mode = "fast";
  t.detector_mode = "";
  t.min_table_radius = 0.3;
  t.max_table_radius = 0.2;
  const std::string why = fixTuning(&t, before);
  EXPECT_EQ(t.control_law_mode, "centering");
  EXPECT_EQ(t.detector_mode, "circle_fit");
  EXPECT_EQ(t.max_table_radius, 0.3);
  EXPECT_NE(why.find("control_law_mode must be 'centering' or 'report', got 'fast'"), std::string::npos) << why;
  EXPECT_NE(why.find("detector_mode"), std::string::npos) << why;
  EXPECT_NE(why.find("max_table_radius 0.2 is below min_table_radius 0.3"), std::string::npos) << why;
  EXPECT_EQ(tuningChanges(before, t), "min_table_radius 0.1 -> 0.3, max_table_radius 0.4 -> 0.3");
}
