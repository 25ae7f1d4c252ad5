#include "assignment1/ros/mission_events.h"

namespace assignment1 {

void MissionEvents::open() {
  std::lock_guard<std::mutex> lock(mutex_);
  events_.clear();
  open_ = true;
}

void MissionEvents::close() {
  std::lock_guard<std::mutex> lock(mutex_);
  open_ = false;
  events_.clear();
  ++move_base_goal_;
}

bool MissionEvents::isOpen() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return open_;
}

void MissionEvents::push(MissionEvent e) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (!open_) return;
    events_.push_back(std::move(e));
  }
  cv_.notify_all();
}

unsigned MissionEvents::newMoveBaseGoal() {
  std::lock_guard<std::mutex> lock(mutex_);
  return ++move_base_goal_;
}

bool MissionEvents::isStale(const MissionEvent& e) const {
  std::lock_guard<std::mutex> lock(mutex_);
  return e.fromMoveBase() && e.move_base_goal != move_base_goal_;
}

std::deque<MissionEvent> MissionEvents::take(std::chrono::milliseconds timeout) {
  std::unique_lock<std::mutex> lock(mutex_);
  if (timeout.count() > 0) cv_.wait_for(lock, timeout, [this] { return !events_.empty(); });
  std::deque<MissionEvent> taken;
  taken.swap(events_);
  return taken;
}

}  // namespace assignment1
