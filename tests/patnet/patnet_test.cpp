// The PaT-Net engine (§4.3): nodes with actions, conditional and probabilistic arcs,
// sleeping, parameters and specialization, the trace.
#include <catch2/catch.hpp>

#include <filesystem>

#include "core/atomic_file.h"
#include "core/error.h"
#include "patnet/scheduler.h"
#include "test_support.h"

using namespace animconv;
using namespace animconv::patnet;

namespace {

// Counts up to a limit given on instantiation; the arcs are methods of the class.
class CounterNet : public Net {
 public:
  CounterNet(std::string name, int limit, double period) : Net(std::move(name)), limit_(limit), period_(period) {
    node("count", &CounterNet::count);
    node("done", &CounterNet::finishUp);
    arc("count", "done", &CounterNet::reachedLimit, "reached the limit");
    always("count", "count", "below the limit");
  }
  int counted = 0;
  std::vector<double> times;
  bool finished = false;

 protected:
  virtual void count() {
    ++counted;
    times.push_back(now());
    sleepFor(period_);
  }
  void finishUp() { finished = true; }
  bool reachedLimit() { return counted >= limit_; }

 private:
  int limit_;
  double period_;
};

// A specialization: the same net, counting by twos, with one more node before the end.
class DoubleCounterNet : public CounterNet {
 public:
  DoubleCounterNet(int limit) : CounterNet("double-counter", limit, 0.5) {
    node("announce", [this] { announced = true; });
    clearArcs("count");
    arc("count", "announce", [this] { return counted >= 4; }, "counted four");
    always("count", "count", "again");
    always("announce", "done", "announced");
  }
  bool announced = false;

 protected:
  void count() override {
    counted += 2;
    sleepFor(0.5);
  }
};

}  // namespace

TEST_CASE("a conditional arc fires when its method holds, actions sleep on the clock") {
  Scheduler s(Rng(1, "test"));
  auto& net = s.invoke<CounterNet>("counter", 3, 0.25);
  s.run();
  CHECK(net.finished);
  CHECK(net.status() == NetStatus::Finished);
  CHECK(net.counted == 3);
  REQUIRE(net.times.size() == 3);
  CHECK(net.times[0] == Approx(0.0));
  CHECK(net.times[1] == Approx(0.25));
  CHECK(net.times[2] == Approx(0.5));
  CHECK(s.now() == Approx(0.75));
}

TEST_CASE("nets take parameters and are specialized by subclassing") {
  Scheduler s(Rng(1, "test"));
  auto& a = s.invoke<CounterNet>("five", 5, 0.1);
  auto& b = s.invoke<DoubleCounterNet>(10);
  s.run();
  CHECK(a.counted == 5);
  CHECK(b.counted == 4);
  CHECK(b.announced);
  CHECK(b.finished);
  // Both ran in parallel on the one clock: the longer one sets the end time.
  CHECK(s.now() == Approx(1.0));
}

namespace {
class CoinNet : public Net {
 public:
  explicit CoinNet(int flips) : Net("coin"), flips_(flips) {
    node("flip", [this] { ++n; });
    node("heads", [this] { ++heads; });
    node("tails", [this] {});
    node("end");
    arc("flip", "end", [this] { return n > flips_; }, "enough flips");
    probable("flip", "heads", 0.3, "heads");
    probable("flip", "tails", 0.7, "tails");
    always("heads", "flip");
    always("tails", "flip");
  }
  int n = 0, heads = 0;

 private:
  int flips_;
};
}  // namespace

TEST_CASE("probabilistic arcs draw from the seeded generator") {
  auto runOnce = [](uint64_t seed) {
    Scheduler s(Rng(seed, "test/coin"));
    auto& net = s.invoke<CoinNet>(2000);
    s.run();
    return std::pair{net.heads, formatTrace(s.trace())};
  };
  auto [heads, trace] = runOnce(7);
  CHECK(heads > 2000 * 0.3 - 100);
  CHECK(heads < 2000 * 0.3 + 100);
  auto [heads2, trace2] = runOnce(7);
  CHECK(heads2 == heads);
  CHECK(trace2 == trace);
  CHECK(runOnce(8).second != trace);
  CHECK(trace.find("heads (p=0.300, drew") != std::string::npos);
}

TEST_CASE("a net sleeps until a condition holds, polled at the tick") {
  Scheduler s(Rng(1, "test"), 0.01);
  bool flag = false;
  double wokeAt = -1;
  class Waiter : public Net {
   public:
    Waiter(bool& flag, double& woke) : Net("waiter") {
      node("wait", [this, &flag] { waitUntil([&flag] { return flag; }, "the flag"); });
      node("woken", [this, &woke] { woke = now(); });
      always("wait", "woken", "the flag is up");
    }
  };
  class Raiser : public Net {
   public:
    explicit Raiser(bool& flag) : Net("raiser") {
      node("sleep", [this] { sleepUntil(0.5); });
      node("raise", [&flag] { flag = true; });
      always("sleep", "raise");
    }
  };
  s.invoke<Waiter>(flag, wokeAt);
  s.invoke<Raiser>(flag);
  s.run();
  // Raised at 0.5 by a later net in the same instant: the waiter sees it in the same instant.
  CHECK(wokeAt == Approx(0.5));
  CHECK(s.idle());
}

TEST_CASE("a node whose arcs all fail holds the net until one holds") {
  Scheduler s(Rng(1, "test"), 0.05);
  class Poller : public Net {
   public:
    Poller() : Net("poller") {
      node("hold");
      node("go", [this] { at = now(); });
      arc("hold", "go", [this] { return now() >= 0.3 - 1e-9; }, "time has come");
    }
    double at = -1;
  };
  auto& p = s.invoke<Poller>();
  s.run(1.0);
  CHECK(p.at == Approx(0.3).margin(1e-6));
  CHECK(p.status() == NetStatus::Finished);
}

TEST_CASE("every transition is traced with time, net, from, to and why, and can be written") {
  Scheduler s(Rng(1, "test"));
  s.invoke<CounterNet>("counter", 2, 0.25);
  s.run();
  const auto& t = s.trace();
  REQUIRE(t.size() == 4);  // start, count->count, count->done, done->exit
  CHECK(t[0].from.empty());
  CHECK(t[0].to == "count");
  CHECK(t[0].why == "invoked");
  CHECK(t[1].time == Approx(0.25));
  CHECK(t[1].why == "below the limit");
  CHECK(t[2].to == "done");
  CHECK(t[2].why == "reached the limit");
  CHECK(t[3].to == "(exit)");
  CHECK(t[3].net == "counter");
  auto dir = test::scratchDir("patnet-trace");
  writeTrace(dir / "trace.tsv", t);
  const std::string text = readFile(dir / "trace.tsv");
  CHECK(text.rfind("time\tnet\tfrom\tto\twhy\n", 0) == 0);
  CHECK(text.find("0.5000\tcounter#0\tcount\tdone\treached the limit") != std::string::npos);
}

TEST_CASE("a net looping without time passing is reported") {
  Scheduler s(Rng(1, "test"));
  class Spinner : public Net {
   public:
    Spinner() : Net("spinner") {
      node("a");
      node("b");
      always("a", "b");
      always("b", "a");
    }
  };
  s.invoke<Spinner>();
  CHECK_THROWS_AS(s.run(), Error);
}

TEST_CASE("bad net definitions are refused") {
  class BadArc : public Net {
   public:
    BadArc() : Net("bad") {
      node("a");
      always("a", "nowhere");
    }
  };
  CHECK_THROWS_AS(BadArc(), Error);
  Scheduler s(Rng(1, "test"));
  class Empty : public Net {
   public:
    Empty() : Net("empty") {}
  };
  CHECK_THROWS_AS(s.invoke<Empty>(), Error);
}
