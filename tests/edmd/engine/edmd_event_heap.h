// The event calendar of the engine: an indexed binary min-heap holding one key
// (the time of its earliest event) per particle. Updating a particle's key is
// O(log N); ties are broken by the particle index so the order is
// deterministic.
#ifndef ANNULUS_EDMD_EVENT_HEAP_H
#define ANNULUS_EDMD_EVENT_HEAP_H

#include <limits>
#include <vector>

namespace annulus::edmd {

class EventHeap {
 public:
  // n particles, every key infinite.
  void reset(int n)
  {
    nodes_.resize(n);
    slot_.resize(n);
    for (int i = 0; i < n; ++i) {
      nodes_[i] = {std::numeric_limits<double>::infinity(), i};
      slot_[i] = i;
    }
  }

  int top() const { return nodes_[0].id; }
  double top_time() const { return nodes_[0].time; }
  double key(int id) const { return nodes_[slot_[id]].time; }

  void set(int id, double time)
  {
    const int k = slot_[id];
    const double old = nodes_[k].time;
    nodes_[k].time = time;
    if (time < old)
      sift_up(k);
    else
      sift_down(k);
  }

 private:
  struct Node {
    double time;
    int id;
  };

  // Without short-circuit branches: the comparisons are unpredictable.
  static bool before(const Node &a, const Node &b)
  {
    return (a.time < b.time) | ((a.time == b.time) & (a.id < b.id));
  }

  void place(int k, const Node &node)
  {
    nodes_[k] = node;
    slot_[node.id] = k;
  }

  void sift_up(int k)
  {
    const Node node = nodes_[k];
    while (k > 0) {
      const int parent = (k - 1) >> 1;
      if (!before(node, nodes_[parent])) break;
      place(k, nodes_[parent]);
      k = parent;
    }
    place(k, node);
  }

  void sift_down(int k)
  {
    const Node node = nodes_[k];
    const int n = static_cast<int>(nodes_.size());
    for (;;) {
      int child = 2 * k + 1;
      if (child >= n) break;
      if (child + 1 < n) child += before(nodes_[child + 1], nodes_[child]);    // branch-free
      if (!before(nodes_[child], node)) break;
      place(k, nodes_[child]);
      k = child;
    }
    place(k, node);
  }

  std::vector<Node> nodes_;
  std::vector<int> slot_;    // slot_[id]: position of particle id in nodes_
};

}    // namespace annulus::edmd

#endif
