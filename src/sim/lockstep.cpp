#include "assignment1/sim/lockstep.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace assignment1::sim {

namespace {
constexpr double kEps = 1e-6;  // instants are whole steps; this absorbs their round trip through ros::Time

std::string atTime(double t) {
  char text[32];
  std::snprintf(text, sizeof text, "%.3f s", t);
  return text;
}
}  // namespace

LockstepScheduler::LockstepScheduler(std::string self, std::set<std::string> inputs) : self_(std::move(self)) {
  own_.node = self_;
  own_.inputs = std::move(inputs);
}

std::string LockstepScheduler::onReport(const LockstepReport& report) {
  if (const auto d = dropped_.find(report.node); d != dropped_.end()) {
    if (d->second.incarnation == report.incarnation && report.seq <= d->second.seq) return "";  // an old one, repeated
    dropped_.erase(d);
  }
  auto it = reports_.find(report.node);
  const bool fresh = it == reports_.end() || it->second.incarnation != report.incarnation;
  reports_[report.node] = report;
  if (!fresh) return "";
  turn_given_.erase(report.node);
  resetBaselines(report.node);
  return "lockstep: " + report.node + " joined (" + std::to_string(reports_.size()) + " participant" +
         (reports_.size() == 1 ? "" : "s") + ")";
}

void LockstepScheduler::onReceived(const std::string& topic, const std::string& publisher) {
  ++own_.received[{topic, publisher}];
}

uint64_t LockstepScheduler::receivedBy(const std::string& receiver, const std::string& topic,
                                       const std::string& sender) const {
  const LockstepReport& r = receiver == self_ ? own_ : reports_.at(receiver);
  const auto it = r.received.find({topic, sender});
  return it == r.received.end() ? 0 : it->second;
}

void LockstepScheduler::resetBaselines(const std::string& node) {
  // What was sent before this node (re)joined, or by its former self, is never delivered: count
  // from now on, for every pair it is one side of.
  std::vector<std::string> others{self_};
  for (const auto& [name, r] : reports_) others.push_back(name);
  for (const std::string& other : others) {
    if (other == node) continue;
    for (const auto& [receiver, sender] : {std::pair{other, node}, std::pair{node, other}}) {
      if (sender == self_) continue;  // the simulator sends only data, which turns wait for themselves
      const LockstepReport& s = reports_.at(sender);
      const LockstepReport& r = receiver == self_ ? own_ : reports_.at(receiver);
      std::set<std::string> topics;
      for (const auto& [topic, count] : s.sent) topics.insert(topic);
      for (const auto& [key, count] : r.received)
        if (key.second == sender) topics.insert(key.first);
      for (const std::string& topic : topics) {
        const auto sent = s.sent.find(topic);
        baseline_[{receiver, topic, sender}] =
            int64_t(sent == s.sent.end() ? 0 : sent->second) - int64_t(receivedBy(receiver, topic, sender));
      }
    }
  }
}

std::string LockstepScheduler::blocker(double now, double wall, std::string* node) {
  std::string why, who;
  for (const auto& [name, r] : reports_) {
    const auto given = turn_given_.find(name);
    const bool idle = r.next <= 0.0 && r.wake_topics.empty();  // it will not take the turn
    if (given != turn_given_.end() && std::abs(given->second - now) <= kEps && std::abs(r.done - now) > kEps && !idle) {
      who = name;
      why = name + " has not finished its turn at " + atTime(now);
      break;
    }
  }
  for (auto s = reports_.begin(); who.empty() && s != reports_.end(); ++s) {
    for (const auto& [topic, count] : s->second.sent) {
      std::vector<std::string> receivers;
      if (own_.inputs.count(topic)) receivers.push_back(self_);
      for (const auto& [name, r] : reports_)
        if (name != s->first && r.inputs.count(topic)) receivers.push_back(name);
      for (const std::string& receiver : receivers) {
        const auto b = baseline_.find({receiver, topic, s->first});
        const int64_t got = int64_t(receivedBy(receiver, topic, s->first)) + (b == baseline_.end() ? 0 : b->second);
        if (got >= int64_t(count)) continue;
        // A receiver that is slow to say so is the one waited for; for the simulator's own
        // inputs, it is the sender whose messages do not come.
        who = receiver == self_ ? s->first : receiver;
        why = receiver + " has received " + std::to_string(got) + " of the " + std::to_string(count) +
              " messages " + s->first + " sent on " + topic;
        break;
      }
      if (!who.empty()) break;
    }
  }
  if (who != waiting_on_) {
    waiting_on_ = who;
    waiting_since_ = wall;
  }
  *node = who;
  return why;
}

double LockstepScheduler::waitedFor(const std::string& node, double wall) const {
  return node == waiting_on_ ? wall - waiting_since_ : 0.0;
}

bool LockstepScheduler::drop(const std::string& node) {
  const auto it = reports_.find(node);
  if (it == reports_.end()) return false;
  dropped_[node] = it->second;
  reports_.erase(it);
  turn_given_.erase(node);
  for (auto it = baseline_.begin(); it != baseline_.end();) {
    if (std::get<0>(it->first) == node || std::get<2>(it->first) == node) it = baseline_.erase(it);
    else ++it;
  }
  if (waiting_on_ == node) waiting_on_.clear();
  return true;
}

std::string LockstepScheduler::nextTurn(double now, const std::set<std::string>& published_now) {
  for (const auto& [name, r] : reports_) {  // in name order: the same order on every run
    if (std::abs(r.done - now) <= kEps) continue;  // (a later `done` is from before a restart)
    const auto given = turn_given_.find(name);
    if (given != turn_given_.end() && std::abs(given->second - now) <= kEps) continue;
    const bool asked = r.next > 0.0 && r.next <= now + kEps;
    const bool woken = std::any_of(r.wake_topics.begin(), r.wake_topics.end(),
                                   [&](const std::string& t) { return published_now.count(t) != 0; });
    if (!asked && !woken) continue;
    turn_given_[name] = now;
    return name;
  }
  return "";
}

size_t LockstepScheduler::senders(const std::string& topic) const {
  return size_t(std::count_if(reports_.begin(), reports_.end(), [&](const auto& p) { return p.second.sent.count(topic) != 0; }));
}

bool LockstepScheduler::timeNeeded() const {
  return std::any_of(reports_.begin(), reports_.end(), [](const auto& p) { return p.second.next > 0.0; });
}

}  // namespace assignment1::sim
