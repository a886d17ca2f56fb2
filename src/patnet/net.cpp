#include "patnet/net.h"

#include <fmt/format.h>

#include "core/error.h"
#include "patnet/scheduler.h"

namespace animconv::patnet {

Net::Net(std::string name) : name_(std::move(name)) {}
Net::~Net() = default;

Scheduler& Net::scheduler() const {
  if (!scheduler_) throw Error(fmt::format("PaT-Net '{}' is not running under a scheduler", name_));
  return *scheduler_;
}

double Net::now() const { return scheduler().now(); }
Rng& Net::rng() const { return scheduler().rng(); }

bool Net::hasNode(const std::string& node) const { return findNode(node) != nullptr; }

const Net::Node* Net::findNode(const std::string& name) const {
  for (const auto& n : nodes_)
    if (n.name == name) return &n;
  return nullptr;
}

Net::Node& Net::nodeNamed(const std::string& name) {
  for (auto& n : nodes_)
    if (n.name == name) return n;
  throw Error(fmt::format("PaT-Net '{}' has no node '{}'", name_, name));
}

void Net::node(const std::string& name, Action action) {
  if (findNode(name)) throw Error(fmt::format("PaT-Net '{}' declares node '{}' twice", name_, name));
  nodes_.push_back(Node{name, std::move(action), {}});
  if (initial_.empty()) initial_ = name;
}

void Net::setInitial(const std::string& name) {
  nodeNamed(name);
  initial_ = name;
}

void Net::arc(const std::string& from, const std::string& to, Condition condition, std::string why) {
  nodeNamed(to);
  nodeNamed(from).arcs.push_back(Arc{to, std::move(condition), 0, std::move(why)});
}

void Net::always(const std::string& from, const std::string& to, std::string why) {
  arc(from, to, [] { return true; }, std::move(why));
}

void Net::probable(const std::string& from, const std::string& to, double weight, std::string why) {
  if (!(weight >= 0)) throw Error(fmt::format("PaT-Net '{}': arc {} -> {} has a negative weight", name_, from, to));
  nodeNamed(to);
  nodeNamed(from).arcs.push_back(Arc{to, {}, weight, std::move(why)});
}

void Net::replaceAction(const std::string& node, Action action) { nodeNamed(node).action = std::move(action); }

void Net::clearArcs(const std::string& from) { nodeNamed(from).arcs.clear(); }

static void requireNoWait(const std::string& net, bool waiting) {
  if (waiting) throw Error(fmt::format("PaT-Net '{}': an action may start only one wait", net));
}

void Net::sleepUntil(double time) {
  requireNoWait(name_, wait_.kind != WaitKind::None);
  wait_ = Wait{WaitKind::Clock, time, {}, fmt::format("until {:.4f}", time), -1};
}

void Net::sleepFor(double seconds) { sleepUntil(now() + seconds); }

void Net::waitUntil(Condition condition, std::string what) {
  requireNoWait(name_, wait_.kind != WaitKind::None);
  wait_ = Wait{WaitKind::Predicate, 0, std::move(condition), std::move(what), -1};
}

void Net::waitFor(const Net& other) {
  requireNoWait(name_, wait_.kind != WaitKind::None);
  wait_ = Wait{WaitKind::OtherNet, 0, {}, fmt::format("{}#{} to finish", other.name(), other.id()), other.id()};
}

void Net::waitOn(const std::string& semaphore) {
  requireNoWait(name_, wait_.kind != WaitKind::None);
  if (!scheduler().acquire(*this, semaphore))
    wait_ = Wait{WaitKind::Semaphore, 0, {}, "semaphore " + semaphore, -1};
}

void Net::signal(const std::string& semaphore) { scheduler().signal(semaphore, this); }

Net& Net::invoke(std::unique_ptr<Net> net) { return scheduler().invoke(std::move(net), this); }

void Net::kill(Net& other) { scheduler().kill(other, this); }

void Net::exitNet(std::string why) { exitRequest_ = std::move(why); }

}  // namespace animconv::patnet
