// The PaT-Net operating system (§4.3): invoking and killing nets, waiting for a net to
// finish, and synchronizing on a shared semaphore.
#include <catch2/catch.hpp>

#include "patnet/scheduler.h"

using namespace animconv;
using namespace animconv::patnet;

namespace {

// Works for a while, then exits; records when it started and ended.
class WorkNet : public Net {
 public:
  WorkNet(std::string name, double duration) : Net(std::move(name)), duration_(duration) {
    node("work", [this] {
      started = now();
      sleepFor(duration_);
    });
    node("done", [this] { ended = now(); });
    always("work", "done", "work over");
  }
  double started = -1, ended = -1;
  bool killedInAction = false;
  std::string killedAt;

 protected:
  void onKilled(const std::string& node, bool inAction) override {
    killedAt = node;
    killedInAction = inAction;
  }

 private:
  double duration_;
};

// Composition: a net that runs two sub-nets one after the other and waits for each.
class SequenceNet : public Net {
 public:
  SequenceNet() : Net("sequence") {
    node("first", [this] { waitFor(*(first = &invoke<WorkNet>("first", 0.4))); });
    node("second", [this] { waitFor(*(second = &invoke<WorkNet>("second", 0.6))); });
    node("end", [this] { ended = now(); });
    always("first", "second", "first finished");
    always("second", "end", "second finished");
  }
  WorkNet* first = nullptr;
  WorkNet* second = nullptr;
  double ended = -1;
};

}  // namespace

TEST_CASE("a net invokes others and waits for each to finish") {
  Scheduler s(Rng(1, "test"));
  auto& seq = s.invoke<SequenceNet>();
  s.run();
  REQUIRE(seq.first);
  REQUIRE(seq.second);
  CHECK(seq.first->started == Approx(0.0));
  CHECK(seq.first->ended == Approx(0.4));
  CHECK(seq.second->started == Approx(0.4));
  CHECK(seq.ended == Approx(1.0));
  bool sawInvoke = false;
  for (const auto& t : s.trace())
    if (t.net == "second" && t.why == "invoked by sequence#0") sawInvoke = true;
  CHECK(sawInvoke);
}

TEST_CASE("a net killed in the middle of an action stops at once") {
  Scheduler s(Rng(1, "test"));
  auto& worker = s.invoke<WorkNet>("worker", 2.0);
  class Killer : public Net {
   public:
    explicit Killer(Net& victim) : Net("killer") {
      node("sleep", [this] { sleepUntil(0.7); });
      node("kill", [this, &victim] { kill(victim); });
      always("sleep", "kill");
    }
  };
  // Another net waits for the worker: a killed net counts as finished for it.
  class Watcher : public Net {
   public:
    explicit Watcher(Net& watched) : Net("watcher") {
      node("watch", [this, &watched] { waitFor(watched); });
      node("seen", [this] { seenAt = now(); });
      always("watch", "seen");
    }
    double seenAt = -1;
  };
  s.invoke<Killer>(worker);
  auto& watcher = s.invoke<Watcher>(worker);
  s.run();
  CHECK(worker.status() == NetStatus::Killed);
  CHECK(worker.started == Approx(0.0));
  CHECK(worker.ended == -1);  // its next node never ran
  CHECK(worker.killedInAction);
  CHECK(worker.killedAt == "work");
  CHECK(watcher.seenAt == Approx(0.7));
  CHECK(s.now() == Approx(0.7));  // the worker's wake-up at 2.0 was cancelled
  const auto& t = s.trace();
  auto it = std::find_if(t.begin(), t.end(), [](const Transition& x) { return x.to == "(killed)"; });
  REQUIRE(it != t.end());
  CHECK(it->net == "worker");
  CHECK(it->from == "work");
  CHECK(it->time == Approx(0.7));
  CHECK(it->why == "killed by killer#1 during the action of 'work'");
}

namespace {
// Producer/consumer: the consumer waits on "ready" until the producer signals it.
class Producer : public Net {
 public:
  Producer(std::vector<double> times) : Net("producer"), times_(std::move(times)) {
    node("sleep", [this] { sleepUntil(times_[i_]); });
    node("signal", [this] {
      signal("ready");
      ++i_;
    });
    node("end");
    always("sleep", "signal", "time to signal");
    arc("signal", "end", [this] { return i_ >= times_.size(); }, "all signalled");
    always("signal", "sleep", "more to signal");
  }

 private:
  std::vector<double> times_;
  size_t i_ = 0;
};

class Consumer : public Net {
 public:
  Consumer(std::string name, int wanted) : Net(std::move(name)), wanted_(wanted) {
    node("wait", [this] { waitOn("ready"); });
    node("take", [this] { taken.push_back(now()); });
    node("end");
    always("wait", "take", "semaphore acquired");
    arc("take", "end", [this] { return static_cast<int>(taken.size()) >= wanted_; }, "took enough");
    always("take", "wait", "want more");
  }
  std::vector<double> taken;

 private:
  int wanted_;
};
}  // namespace

TEST_CASE("two nets synchronize on a shared semaphore") {
  Scheduler s(Rng(1, "test"));
  auto& consumer = s.invoke<Consumer>("consumer", 3);
  s.invoke<Producer>(std::vector<double>{0.2, 0.5, 0.9});
  s.run();
  REQUIRE(consumer.taken.size() == 3);
  CHECK(consumer.taken[0] == Approx(0.2));
  CHECK(consumer.taken[1] == Approx(0.5));
  CHECK(consumer.taken[2] == Approx(0.9));
  CHECK(consumer.status() == NetStatus::Finished);
  CHECK(s.semaphoreCount("ready") == 0);
}

TEST_CASE("a semaphore's count is kept and waiters are served first come first served") {
  Scheduler s(Rng(1, "test"));
  s.setSemaphore("ready", 1);
  auto& a = s.invoke<Consumer>("a", 1);  // takes the initial count at once
  auto& b = s.invoke<Consumer>("b", 1);
  auto& c = s.invoke<Consumer>("c", 1);
  s.invoke<Producer>(std::vector<double>{0.3, 0.6, 1.0});
  s.run();
  REQUIRE(a.taken.size() == 1);
  REQUIRE(b.taken.size() == 1);
  REQUIRE(c.taken.size() == 1);
  CHECK(a.taken[0] == Approx(0.0));
  CHECK(b.taken[0] == Approx(0.3));
  CHECK(c.taken[0] == Approx(0.6));
  CHECK(s.semaphoreCount("ready") == 1);  // the last signal found nobody waiting
}

TEST_CASE("a killed waiter leaves the semaphore's queue") {
  Scheduler s(Rng(1, "test"));
  auto& a = s.invoke<Consumer>("a", 1);
  auto& b = s.invoke<Consumer>("b", 1);
  s.invoke<Producer>(std::vector<double>{0.5});
  s.run(0.1);
  s.kill(a);
  s.run();
  CHECK(a.status() == NetStatus::Killed);
  REQUIRE(b.taken.size() == 1);
  CHECK(b.taken[0] == Approx(0.5));
}
