// The event calendar of the engine: an indexed 4-ary min-heap holding one key
// (the time of its earliest event) per particle. Updating a particle's key is
// O(log N); ties are broken by the particle index so the order is
// deterministic (the keys are distinct, so the top does not depend on the
// heap's shape).
//
// Four children per node instead of two: half the levels, and the four
// children of a node share one 64-byte cache line, which matters once the
// calendar no longer fits the caches.
#ifndef ANNULUS_EDMD_EVENT_HEAP_H
#define ANNULUS_EDMD_EVENT_HEAP_H

#include <cstdint>
#include <cstring>
#include <limits>
#include <vector>

namespace annulus::edmd {

class EventHeap {
 public:
  // n particles, every key infinite.
  void reset(int n)
  {
    size_ = n;
    // Slack to place the children of every node on a cache line of their own.
    storage_.assign(static_cast<std::size_t>(n) + kArity, Node{0, 0});
    const auto address = reinterpret_cast<std::uintptr_t>(storage_.data() + 1);
    offset_ = static_cast<int>((kLine - address % kLine) % kLine / sizeof(Node));
    slot_.resize(n);
    Node *nodes = this->nodes();
    for (int i = 0; i < n; ++i) {
      nodes[i] = {order_key(std::numeric_limits<double>::infinity()),
                  static_cast<std::uint32_t>(i)};
      slot_[i] = i;
    }
  }

  int top() const { return static_cast<int>(nodes()[0].id); }
  double top_time() const { return time_of(nodes()[0].key); }
  double key(int id) const { return time_of(nodes()[slot_[id]].key); }
  // The c-th child of the top (c < 4): the next top is most often one of
  // them; -1 if absent.
  int child_of_top(int c) const { return c + 1 < size_ ? static_cast<int>(nodes()[c + 1].id) : -1; }

  void set(int id, double time)
  {
    const int k = slot_[id];
    Node *nodes = this->nodes();
    const std::uint64_t old = nodes[k].key;
    nodes[k].key = order_key(time);
    if (nodes[k].key < old)
      sift_up(k);
    else
      sift_down(k);
  }

 private:
  // A time as an unsigned integer of the same order (the sign-magnitude bits
  // of a double, reordered; -0 counts as +0, NaN does not occur), so that
  // (time, id) compares as one 128-bit integer: a few integer instructions for
  // two floating-point comparisons and the tie logic.
  struct Node {
    std::uint64_t key;
    std::uint32_t id;
  };
  static std::uint64_t order_key(double time)
  {
    const double normalised = time + 0.0;    // -0 -> +0
    std::uint64_t bits;
    std::memcpy(&bits, &normalised, sizeof bits);
    const std::uint64_t sign = 1ull << 63;
    return bits ^ (-(bits >> 63) | sign);
  }
  static double time_of(std::uint64_t key)
  {
    const std::uint64_t sign = 1ull << 63;
    const std::uint64_t bits = key ^ (-(~key >> 63) | sign);
    double time;
    std::memcpy(&time, &bits, sizeof time);
    return time;
  }
  static constexpr int kArity = 4;
  static constexpr std::size_t kLine = 64;
  static_assert(sizeof(Node) * kArity == kLine, "a node's children fill one cache line");

  // Node k lives at storage_[offset_ + k]; its children 4k + 1 ... 4k + 4.
  Node *nodes() { return storage_.data() + offset_; }
  const Node *nodes() const { return storage_.data() + offset_; }

  // (key, id) lexicographically, without branches (the outcome is unpredictable).
  static bool before(const Node &a, const Node &b)
  {
    using Wide = unsigned __int128;
    return ((Wide(a.key) << 64) | a.id) < ((Wide(b.key) << 64) | b.id);
  }

  void place(Node *nodes, int k, const Node &node)
  {
    nodes[k] = node;
    slot_[node.id] = k;
  }

  void sift_up(int k)
  {
    Node *nodes = this->nodes();
    const Node node = nodes[k];
    while (k > 0) {
      const int parent = (k - 1) / kArity;
      if (!before(node, nodes[parent])) break;
      place(nodes, k, nodes[parent]);
      k = parent;
    }
    place(nodes, k, node);
  }

  void sift_down(int k)
  {
    Node *nodes = this->nodes();
    const Node node = nodes[k];
    for (;;) {
      const int first = kArity * k + 1;
      if (first >= size_) break;
      int child = first;
      if (first + kArity <= size_) {
        // A full family: a branch-free tournament.
        const int a = first + before(nodes[first + 1], nodes[first]);
        const int b = first + 2 + before(nodes[first + 3], nodes[first + 2]);
        child = before(nodes[b], nodes[a]) ? b : a;
      } else {
        for (int c = first + 1; c < size_; ++c)
          if (before(nodes[c], nodes[child])) child = c;
      }
      if (!before(nodes[child], node)) break;
      place(nodes, k, nodes[child]);
      k = child;
    }
    place(nodes, k, node);
  }

  std::vector<Node> storage_;
  int offset_ = 0, size_ = 0;
  std::vector<int> slot_;    // slot_[id]: position of particle id in the heap
};

}    // namespace annulus::edmd

#endif
