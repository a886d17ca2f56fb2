#pragma once
// A PaT-Net (§4.3, after Badler et al.): a finite-state automaton defined by a class whose
// nodes hold actions and whose arcs carry conditions or probabilities, both as methods.
// A running net is an instance of its class, constructed with its parameters; new nets are
// made by composing nets (an action invokes another and waits for it) or by specializing a
// class (a subclass adds nodes or arcs, or replaces an action).
//
// An action runs when its node is entered. It may start something that takes time: sleep
// until a time or a condition, wait for another net, or wait on a semaphore. The node is left
// only when that wait is over; then its arcs are tried in the order they were declared (the
// first conditional arc whose condition holds fires; otherwise one probabilistic arc is drawn
// by weight). A node without arcs is final: the net exits. A node whose arcs all fail keeps
// the net there, and the scheduler tries them again as the clock advances.
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/rng.h"

namespace animconv::patnet {

class Scheduler;

using Action = std::function<void()>;
using Condition = std::function<bool()>;

enum class NetStatus { NotStarted, Running, Waiting, Finished, Killed };

class Net {
 public:
  explicit Net(std::string name);
  virtual ~Net();
  Net(const Net&) = delete;
  Net& operator=(const Net&) = delete;

  const std::string& name() const { return name_; }
  int id() const { return id_; }
  NetStatus status() const { return status_; }
  bool done() const { return status_ == NetStatus::Finished || status_ == NetStatus::Killed; }
  const std::string& currentNode() const { return current_; }
  bool hasNode(const std::string& node) const;
  Scheduler& scheduler() const;
  double now() const;

 protected:
  // --- Building the net (in the constructor of the class) ---
  // A node with an action; the first node declared is the initial one unless setInitial says.
  void node(const std::string& name, Action action = {});
  template <class D>
  void node(const std::string& name, void (D::*method)()) {
    node(name, [this, method] { (static_cast<D*>(this)->*method)(); });
  }
  void setInitial(const std::string& name);
  // A conditional arc; `why` is what the trace says when it fires.
  void arc(const std::string& from, const std::string& to, Condition condition, std::string why);
  template <class D>
  void arc(const std::string& from, const std::string& to, bool (D::*method)(), std::string why) {
    arc(from, to, [this, method] { return (static_cast<D*>(this)->*method)(); }, std::move(why));
  }
  void always(const std::string& from, const std::string& to, std::string why = "always");
  // A probabilistic arc: among a node's probabilistic arcs one is drawn with these weights.
  void probable(const std::string& from, const std::string& to, double weight, std::string why = "");
  // Specialization: a subclass swaps a node's action or drops its arcs to declare new ones.
  void replaceAction(const std::string& node, Action action);
  void clearArcs(const std::string& from);

  // --- What an action may do ---
  void sleepUntil(double time);
  void sleepFor(double seconds);
  void waitUntil(Condition condition, std::string what);
  void waitFor(const Net& other);
  void waitOn(const std::string& semaphore);
  void signal(const std::string& semaphore);
  Net& invoke(std::unique_ptr<Net> net);
  template <class N, class... Args>
  N& invoke(Args&&... args) {
    return static_cast<N&>(invoke(std::make_unique<N>(std::forward<Args>(args)...)));
  }
  void kill(Net& other);
  // Leave the net once the current action's wait is over, whatever arcs the node has.
  void exitNet(std::string why);
  Rng& rng() const;

  // --- Hooks ---
  // Called when the net is killed; `inAction` is true when its node's action was still waiting.
  virtual void onKilled(const std::string& node, bool inAction) {}
  virtual void onFinished() {}

 private:
  friend class Scheduler;
  struct Arc {
    std::string to;
    Condition condition;       // empty for a probabilistic arc
    double weight = 0;
    std::string why;
  };
  struct Node {
    std::string name;
    Action action;
    std::vector<Arc> arcs;
  };
  enum class WaitKind { None, Clock, Predicate, OtherNet, Semaphore };
  struct Wait {
    WaitKind kind = WaitKind::None;
    double time = 0;
    Condition condition;
    std::string what;          // for the trace: the condition, net or semaphore waited on
    int net = -1;
  };

  Node& nodeNamed(const std::string& name);
  const Node* findNode(const std::string& name) const;

  std::string name_;
  int id_ = -1;
  Scheduler* scheduler_ = nullptr;
  NetStatus status_ = NetStatus::NotStarted;
  std::vector<Node> nodes_;
  std::string initial_;
  std::string current_;
  Wait wait_;
  std::optional<std::string> exitRequest_;
  std::string startedBy_;
};

}  // namespace animconv::patnet
