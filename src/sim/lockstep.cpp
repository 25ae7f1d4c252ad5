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

std::string LockstepScheduler::callerOf(const std::string& node) const {
  const auto it = reports_.find(node);
  return it == reports_.end() || it->second.publisher.empty() ? node : it->second.publisher;
}

uint64_t LockstepScheduler::sentBy(const std::string& caller, const std::string& topic,
                                   const std::string& receiver) const {
  uint64_t n = 0;
  for (const auto& [name, r] : reports_) {
    if (name == receiver || callerOf(name) != caller) continue;
    if (const auto it = r.sent.find(topic); it != r.sent.end()) n += it->second;
  }
  return n;
}

uint64_t LockstepScheduler::receivedBy(const std::string& receiver, const std::string& topic,
                                       const std::string& caller) const {
  const LockstepReport& r = receiver == self_ ? own_ : reports_.at(receiver);
  const auto it = r.received.find({topic, caller});
  return it == r.received.end() ? 0 : it->second;
}

std::vector<std::string> LockstepScheduler::readersOf(const std::string& topic) const {
  std::vector<std::string> readers;
  if (own_.inputs.count(topic)) readers.push_back(self_);
  for (const auto& [name, r] : reports_)
    if (r.inputs.count(topic)) readers.push_back(name);
  return readers;
}

void LockstepScheduler::resetBaseline(const std::string& receiver, const std::string& topic,
                                      const std::string& caller) {
  baseline_[{receiver, topic, caller}] =
      int64_t(sentBy(caller, topic, receiver)) - int64_t(receivedBy(receiver, topic, caller));
}

void LockstepScheduler::resetBaselines(const std::string& node) {
  // What was sent before this node (re)joined, or by its former self, is never delivered: count
  // from now on, for every pair it is one side of.
  const std::string caller = callerOf(node);
  std::set<std::pair<std::string, std::string>> sent;  // (caller, topic) of every participant
  for (const auto& [name, r] : reports_)
    for (const auto& [topic, count] : r.sent) sent.insert({callerOf(name), topic});
  for (const auto& [c, topic] : sent)
    for (const std::string& receiver : readersOf(topic))
      if (receiver == node || c == caller) resetBaseline(receiver, topic, c);
  // Also what receivers had counted on topics no one of those senders lists (yet).
  std::vector<std::string> receivers{self_};
  for (const auto& [name, r] : reports_) receivers.push_back(name);
  for (const std::string& receiver : receivers) {
    const LockstepReport& r = receiver == self_ ? own_ : reports_.at(receiver);
    for (const auto& [key, count] : r.received)
      if ((receiver == node || key.second == caller) && !sent.count({key.second, key.first}))
        resetBaseline(receiver, key.first, key.second);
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
  // Per publisher (caller id) and topic, what its participants sent, in a fixed order.
  std::map<std::pair<std::string, std::string>, std::string> sent;  // -> the first participant sending it
  for (const auto& [name, r] : reports_)
    for (const auto& [topic, count] : r.sent) sent.emplace(std::pair{callerOf(name), topic}, name);
  for (auto s = sent.begin(); who.empty() && s != sent.end(); ++s) {
    const auto& [caller, topic] = s->first;
    for (const std::string& receiver : readersOf(topic)) {
      const int64_t count = int64_t(sentBy(caller, topic, receiver));
      if (count == 0) continue;
      const auto b = baseline_.find({receiver, topic, caller});
      const int64_t got = int64_t(receivedBy(receiver, topic, caller)) + (b == baseline_.end() ? 0 : b->second);
      if (got >= count) continue;
      // A receiver that is slow to say so is the one waited for; for the simulator's own
      // inputs, it is the sender whose messages do not come.
      who = receiver == self_ ? s->second : receiver;
      why = receiver + " has received " + std::to_string(got) + " of the " + std::to_string(count) + " messages " +
            caller + " sent on " + topic;
      break;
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
  const std::string caller = callerOf(node);
  dropped_[node] = it->second;
  reports_.erase(it);
  turn_given_.erase(node);
  for (auto it = baseline_.begin(); it != baseline_.end();) {
    if (std::get<0>(it->first) == node || std::get<2>(it->first) == node)
      it = baseline_.erase(it);
    else
      ++it;
  }
  // Those that publish as it did count on from here: what it sent may never arrive.
  for (const auto& [name, r] : reports_)
    if (callerOf(name) == caller) {
      resetBaselines(name);
      break;
    }
  if (waiting_on_ == node) waiting_on_.clear();
  return true;
}

std::string LockstepScheduler::nextTurn(double now, const std::set<std::string>& published_now) {
  for (const auto& [name, r] : reports_) {         // in name order: the same order on every run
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
  std::set<std::string> callers;
  for (const auto& [name, r] : reports_)
    if (r.sent.count(topic)) callers.insert(callerOf(name));
  return callers.size();
}

bool LockstepScheduler::timeNeeded() const {
  return std::any_of(reports_.begin(), reports_.end(), [](const auto& p) { return p.second.next > 0.0; });
}

}  // namespace assignment1::sim
