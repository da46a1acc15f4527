// A first-in first-out queue of at most N elements in fixed storage: pushing copies into a slot, popping moves the
// head, nothing is allocated. For the 2 kHz loops' short queues of messages waiting to be paired.
#pragma once

#include <array>
#include <cstddef>

namespace csb {

template <typename T, int N>
class FixedQueue {
 public:
  static_assert(N > 0, "a queue holds at least one element");
  static constexpr int kCapacity = N;

  int size() const { return count_; }
  bool empty() const { return count_ == 0; }
  bool full() const { return count_ == N; }

  // The i-th element from the oldest (0: the front).
  T& at(int i) { return items_[Index(i)]; }
  const T& at(int i) const { return items_[Index(i)]; }
  T& front() { return at(0); }
  const T& front() const { return at(0); }

  // Appends a copy of item; false (and nothing changed) when full.
  bool push_back(const T& item) {
    if (full()) return false;
    items_[Index(count_)] = item;
    ++count_;
    return true;
  }
  // Drops the oldest element; nothing when empty.
  void pop_front() {
    if (empty()) return;
    head_ = Index(1);
    --count_;
  }

 private:
  size_t Index(int i) const { return static_cast<size_t>((head_ + i) % N); }

  std::array<T, N> items_{};
  int head_ = 0;
  int count_ = 0;
};

}  // namespace csb
