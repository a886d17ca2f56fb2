#include "patnet/scheduler.h"

#include <algorithm>

#include <fmt/format.h>

#include "core/error.h"

namespace animconv::patnet {

namespace {
// Transitions allowed at one instant before a net is taken to loop without time passing.
constexpr long kMaxStepsPerInstant = 1'000'000;

std::string label(const Net* net) { return net ? fmt::format("{}#{}", net->name(), net->id()) : "the host"; }
}  // namespace

Scheduler::Scheduler(Rng rng, double tick, double startTime) : rng_(rng), tick_(tick), now_(startTime) {
  if (!(tick > 0)) throw Error("PaT-Net scheduler: the tick must be positive");
}
Scheduler::~Scheduler() = default;

Net& Scheduler::invoke(std::unique_ptr<Net> net, const Net* by) {
  if (!net) throw Error("PaT-Net scheduler: invoked an empty net");
  if (net->scheduler_) throw Error(fmt::format("PaT-Net '{}' is already running", net->name()));
  if (net->nodes_.empty()) throw Error(fmt::format("PaT-Net '{}' has no nodes", net->name()));
  net->scheduler_ = this;
  net->id_ = static_cast<int>(nets_.size());
  net->startedBy_ = by ? "invoked by " + label(by) : "invoked";
  nets_.push_back(std::move(net));
  return *nets_.back();
}

Net* Scheduler::findNet(int id) const {
  return id >= 0 && id < static_cast<int>(nets_.size()) ? nets_[id].get() : nullptr;
}

void Scheduler::record(const Net& net, std::string from, std::string to, std::string why) {
  trace_.push_back(Transition{now_, net.id(), net.name(), std::move(from), std::move(to), std::move(why)});
}

void Scheduler::kill(Net& net, const Net* by) {
  if (net.done()) return;
  const bool inAction = net.status_ == NetStatus::Waiting;
  if (net.wait_.kind == Net::WaitKind::Semaphore)
    for (auto& [name, sem] : semaphores_) std::erase(sem.waiters, net.id());
  net.status_ = NetStatus::Killed;
  net.wait_ = {};
  std::string why = "killed by " + label(by);
  if (inAction) why += fmt::format(" during the action of '{}'", net.current_);
  record(net, net.current_, "(killed)", std::move(why));
  net.onKilled(net.current_, inAction);
}

void Scheduler::setSemaphore(const std::string& name, int count) { semaphores_[name].count = count; }

int Scheduler::semaphoreCount(const std::string& name) const {
  auto it = semaphores_.find(name);
  return it == semaphores_.end() ? 0 : it->second.count;
}

bool Scheduler::acquire(Net& net, const std::string& name) {
  Semaphore& sem = semaphores_[name];
  if (sem.count > 0 && sem.waiters.empty()) {
    --sem.count;
    return true;
  }
  sem.waiters.push_back(net.id());
  return false;
}

void Scheduler::signal(const std::string& name, const Net* by) {
  Semaphore& sem = semaphores_[name];
  while (!sem.waiters.empty()) {
    Net* waiter = findNet(sem.waiters.front());
    sem.waiters.pop_front();
    if (!waiter || waiter->done()) continue;
    // The semaphore passes straight to the first waiter: its wait is over.
    waiter->wait_ = {};
    waiter->wait_.what = fmt::format("semaphore {} signalled by {}", name, label(by));
    return;
  }
  ++sem.count;
}

bool Scheduler::waitOver(Net& net) {
  switch (net.wait_.kind) {
    case Net::WaitKind::None: return true;
    case Net::WaitKind::Clock: return now_ >= net.wait_.time;
    case Net::WaitKind::Predicate: return net.wait_.condition();
    case Net::WaitKind::OtherNet: {
      const Net* other = findNet(net.wait_.net);
      return !other || other->done();
    }
    case Net::WaitKind::Semaphore: return false;  // cleared by signal()
  }
  return false;
}

void Scheduler::enter(Net& net, const std::string& node, std::string why) {
  record(net, net.current_, node, std::move(why));
  net.current_ = node;
  net.wait_ = {};
  net.status_ = NetStatus::Running;
  const Net::Node* n = net.findNode(node);
  if (n && n->action) n->action();
  if (net.done()) return;
  if (net.wait_.kind != Net::WaitKind::None) net.status_ = NetStatus::Waiting;
}

void Scheduler::finish(Net& net, std::string why) {
  net.status_ = NetStatus::Finished;
  record(net, net.current_, "(exit)", std::move(why));
  net.onFinished();
}

bool Scheduler::step(Net& net) {
  if (net.status_ == NetStatus::NotStarted) {
    enter(net, net.initial_, net.startedBy_);
    return true;
  }
  bool progressed = false;
  if (net.status_ == NetStatus::Waiting) {
    if (!waitOver(net)) return false;
    net.wait_ = {};
    net.status_ = NetStatus::Running;
    progressed = true;
  }
  if (net.exitRequest_) {
    finish(net, *net.exitRequest_);
    return true;
  }
  const Net::Node* node = net.findNode(net.current_);
  if (!node || node->arcs.empty()) {
    finish(net, fmt::format("'{}' is a final node", net.current_));
    return true;
  }
  for (const auto& arc : node->arcs) {
    if (arc.condition && arc.condition()) {
      std::string to = arc.to;  // the node list is not touched by actions, but be safe
      enter(net, to, arc.why);
      return true;
    }
  }
  double total = 0;
  for (const auto& arc : node->arcs)
    if (!arc.condition) total += arc.weight;
  if (total > 0) {
    const double u = rng_.uniform();
    double cumulative = 0;
    const Net::Arc* chosen = nullptr;
    for (const auto& arc : node->arcs) {
      if (arc.condition) continue;
      cumulative += arc.weight / total;
      chosen = &arc;
      if (u < cumulative) break;
    }
    std::string why = fmt::format("p={:.3f}, drew {:.3f}", chosen->weight / total, u);
    if (!chosen->why.empty()) why = chosen->why + " (" + why + ")";
    std::string to = chosen->to;
    enter(net, to, std::move(why));
    return true;
  }
  return progressed;
}

bool Scheduler::idle() const {
  return std::all_of(nets_.begin(), nets_.end(), [](const auto& n) { return n->done(); });
}

double Scheduler::run(double until) {
  while (true) {
    long steps = 0;
    for (bool progress = true; progress;) {
      progress = false;
      for (size_t i = 0; i < nets_.size(); ++i) {  // nets invoked now join this pass
        Net& net = *nets_[i];
        if (net.done() || !step(net)) continue;
        progress = true;
        if (++steps > kMaxStepsPerInstant)
          throw Error(fmt::format("PaT-Net '{}' loops at node '{}' without time passing", net.name(),
                                  net.currentNode()));
      }
    }
    if (idle()) break;
    double next = std::numeric_limits<double>::infinity();
    bool polling = false;
    for (const auto& net : nets_) {
      if (net->done()) continue;
      if (net->status_ == NetStatus::Waiting && net->wait_.kind == Net::WaitKind::Clock)
        next = std::min(next, net->wait_.time);
      else if (net->status_ == NetStatus::Running ||
               (net->status_ == NetStatus::Waiting && net->wait_.kind == Net::WaitKind::Predicate))
        polling = true;
    }
    // Conditions are polled every tick; with no horizon and nothing timed, nothing can change.
    if (polling && (next < std::numeric_limits<double>::infinity() || until < std::numeric_limits<double>::infinity()))
      next = std::min(next, now_ + tick_);
    if (next == std::numeric_limits<double>::infinity()) break;
    if (next > until) {
      now_ = std::max(now_, until);
      break;
    }
    now_ = next;
  }
  return now_;
}

}  // namespace animconv::patnet
