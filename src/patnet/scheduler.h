#pragma once
// The operating system PaT-Nets run under (§4.3): every net instance advances on one
// simulation clock, in the order the nets were invoked, so a run repeats exactly. Nets can
// invoke and kill each other, sleep until a time or a condition, wait for another net to
// finish, and wait on or signal shared counting semaphores (FIFO). The clock jumps to the
// next wake-up time; while some net waits on a condition (or sits at a node whose arcs all
// fail) it advances by at most `tick`, the rate at which conditions are polled.
#include <deque>
#include <limits>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "core/rng.h"
#include "patnet/net.h"
#include "patnet/trace.h"

namespace animconv::patnet {

class Scheduler {
 public:
  explicit Scheduler(Rng rng, double tick = 1.0 / 100.0, double startTime = 0);
  ~Scheduler();
  Scheduler(const Scheduler&) = delete;
  Scheduler& operator=(const Scheduler&) = delete;

  double now() const { return now_; }
  double tick() const { return tick_; }
  Rng& rng() { return rng_; }

  // Adds a net; it enters its initial node at the current instant. `by` is the invoking net.
  Net& invoke(std::unique_ptr<Net> net, const Net* by = nullptr);
  template <class N, class... Args>
  N& invoke(Args&&... args) {
    return static_cast<N&>(invoke(std::make_unique<N>(std::forward<Args>(args)...)));
  }
  // Stops a net at once, in the middle of its action if it is waiting.
  void kill(Net& net, const Net* by = nullptr);

  void setSemaphore(const std::string& name, int count);
  void signal(const std::string& name, const Net* by = nullptr);
  int semaphoreCount(const std::string& name) const;

  // Runs every net until none is left running, nothing can change any more, or the clock
  // would pass `until`. Returns the clock's time.
  double run(double until = std::numeric_limits<double>::infinity());
  bool idle() const;  // no net is running

  const std::vector<std::unique_ptr<Net>>& nets() const { return nets_; }
  Net* findNet(int id) const;
  const std::vector<Transition>& trace() const { return trace_; }
  void record(const Net& net, std::string from, std::string to, std::string why);

 private:
  friend class Net;
  struct Semaphore {
    int count = 0;
    std::deque<int> waiters;   // net ids, first come first served
  };
  bool waitOver(Net& net);
  bool step(Net& net);
  void enter(Net& net, const std::string& node, std::string why);
  void finish(Net& net, std::string why);
  bool acquire(Net& net, const std::string& semaphore);

  Rng rng_;
  double tick_;
  double now_;
  std::vector<std::unique_ptr<Net>> nets_;
  std::map<std::string, Semaphore> semaphores_;
  std::vector<Transition> trace_;
};

}  // namespace animconv::patnet
