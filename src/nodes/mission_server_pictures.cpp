// The mission server's pictures: the cluster image (written and published) and the tables'
// markers, once a detection is done.
#include <opencv2/imgcodecs.hpp>

#include "assignment1/ros/conversions.h"
#include "assignment1/ros/mission_conversions.h"
#include "mission_server.h"

namespace assignment1 {

bool MissionServer::mapPicture(const mission::Mission::Step& step, mission::MapPlotInput* in, std::string* why) {
  const ros::Time stamp(step.scan_stamp);
  try {
    // The tables and the laser come in result_frame; the picture is in the global frame.
    const Pose2D to_map =
        ros_conversions::toPose2D(tf_.lookupTransform(cfg_.global_frame, cfg_.mission.result_frame, stamp).transform);
    in->laser = to_map.compose(step.laser);
    for (const mission::Table& t : step.tables) in->tables.push_back({to_map.transform(t.position), t.radius});
    in->robot = ros_conversions::toPose2D(tf_.lookupTransform(cfg_.global_frame, cfg_.base_frame, stamp).transform);
  } catch (const tf2::TransformException& e) {
    *why = e.what();
    return false;
  }
  nav_msgs::OccupancyGrid::ConstPtr map;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    map = map_;
  }
  if (map && map->header.frame_id == cfg_.global_frame)
    in->map = ros_conversions::toGrid(*map);
  else if (map)
    ROS_WARN("the map is in %s, not %s: the picture is drawn without it", map->header.frame_id.c_str(),
             cfg_.global_frame.c_str());
  else
    ROS_WARN("no map on %s: the picture is drawn without one", map_sub_.getTopic().c_str());
  in->path = path_.poses();
  in->pose_b = pose_b_;
  in->detection = step.detection;
  in->frame = cfg_.global_frame;
  in->base_frame = cfg_.base_frame;
  in->detector_mode = mission::modeName(detector_mode_);
  in->sim_time = ros::Time::now().toSec();
  return true;
}

void MissionServer::publishPictures(const mission::Mission::Step& step) {
  std_msgs::Header header;  // the frame the picture is drawn in; the markers' is result_frame
  header.stamp = ros::Time(step.scan_stamp);
  cv::Mat img;
  mission::MapPlotInput in;
  std::string why;
  if (cfg_.plot_in_map && mapPicture(step, &in, &why)) {
    img = mission::plotClustersInMap(in, cfg_.map_plot);
    header.frame_id = cfg_.global_frame;
  } else {
    if (cfg_.plot_in_map) ROS_WARN("the picture falls back to the robot view: %s", why.c_str());
    mission::PlotConfig plot = cfg_.plot;
    plot.frame = step.scan_frame;
    plot.base_frame = cfg_.base_frame;
    try {  // where the laser sits on the base: the disc is the base's
      plot.laser_in_base = ros_conversions::toPose2D(
          tf_.lookupTransform(cfg_.base_frame, step.scan_frame, ros::Time(step.scan_stamp)).transform);
    } catch (const tf2::TransformException&) {
      // laser_offset ahead of the base, as the law assumes
    }
    img = mission::plotClusters(step.detection, plot);
    header.frame_id = step.scan_frame;
  }
  try {
    if (cv::imwrite(cfg_.plot_path, img))
      ROS_INFO("cluster image written to %s", cfg_.plot_path.c_str());
    else
      ROS_WARN("could not write the cluster image to %s", cfg_.plot_path.c_str());
  } catch (const cv::Exception& e) {
    ROS_WARN("could not write the cluster image to %s: %s", cfg_.plot_path.c_str(), e.what());
  }
  image_pub_.publish(ros_conversions::toImageMsg(img, header));
  // The markers in the global frame, where they stay put when the robot drives on (and where
  // clients read the tables in map: doc/client.md, "What it prints"); in result_frame without tf.
  header.frame_id = cfg_.mission.result_frame;
  Pose2D to_global;
  try {
    to_global = ros_conversions::toPose2D(
        tf_.lookupTransform(cfg_.global_frame, cfg_.mission.result_frame, header.stamp).transform);
    header.frame_id = cfg_.global_frame;
  } catch (const tf2::TransformException& e) {
    ROS_WARN("the table markers stay in %s: %s", cfg_.mission.result_frame.c_str(), e.what());
  }

  const double radius = cfg_.plot.table_radius;  // for a table reported without one
  markers_pub_.publish(ros_conversions::toTableMarkers(step.tables, to_global, header, radius));
}

}  // namespace assignment1
