#include "csb/lcm_util/checked_subscription.h"

#include <cstring>

namespace csb::lcm_check {
namespace {

// Encoded size of a message whose variable-length arrays are empty: the position of the counts follows from it.
template <typename Message>
int EmptySize(Message msg) {
  return msg.getEncodedSize();
}

}  // namespace

int32_t ReadInt32(const uint8_t* p) {
  return static_cast<int32_t>((uint32_t(p[0]) << 24) | (uint32_t(p[1]) << 16) | (uint32_t(p[2]) << 8) | p[3]);
}

int SkipString(const uint8_t* data, int size, int offset) {
  if (offset + 4 > size) return -1;
  const int32_t length = ReadInt32(data + offset);  // includes the terminating NUL
  if (length < 1 || length > size - offset - 4) return -1;
  // LCM writes a string's bytes and one NUL: a NUL before the end would decode into a string that does not
  // encode back to the same message.
  const void* first_nul = std::memchr(data + offset + 4, 0, static_cast<size_t>(length));
  if (first_nul != data + offset + 4 + length - 1) return -1;
  return offset + 4 + length;
}

template <>
bool CountsFit<operator_command_t>(const uint8_t* data, int size) {
  operator_command_t empty{};
  empty.num_path_points = 0;
  // ... int32 num_path_points, double path_x[n], double path_y[n], boolean path_closed (one byte, last).
  const int base = EmptySize(empty);
  if (size < base) return false;
  const int32_t n = ReadInt32(data + base - 5);
  return n >= 0 && n <= (size - base) / 16 && size == base + 16 * n;
}

template <>
bool CountsFit<ground_truth_t>(const uint8_t* data, int size) {
  ground_truth_t empty{};
  empty.nq = empty.nv = 0;
  const int base = EmptySize(empty);  // ... int32 nq, double qpos[nq], int32 nv, double qvel[nv]
  if (size < base) return false;
  const int32_t nq = ReadInt32(data + base - 8);
  if (nq < 0 || nq > (size - base) / 8) return false;
  const int32_t nv = ReadInt32(data + base - 4 + 8 * nq);
  // Bounded before the product, which would overflow int for a huge count.
  return nv >= 0 && nv <= (size - base) / 8 - nq && size == base + 8 * (nq + nv);
}

template <>
bool CountsFit<process_status_t>(const uint8_t* data, int size) {
  // fingerprint (8), utime (8), string process, int8 state, string detail, int32 num_counters, then the arrays.
  int offset = SkipString(data, size, 16);
  if (offset < 0 || offset + 1 > size) return false;
  offset = SkipString(data, size, offset + 1);
  if (offset < 0 || offset + 4 > size) return false;
  const int32_t n = ReadInt32(data + offset);
  if (n < 0 || n > (size - offset - 4) / 13) return false;  // each counter: a string of >= 5 bytes and an int64
  offset += 4;
  for (int32_t i = 0; i < n; ++i) {  // every name well formed, then exactly the n values
    offset = SkipString(data, size, offset);
    if (offset < 0) return false;
  }
  return size - offset == 8 * n;
}

// The counts were checked against the bytes before the decode (CountsFit), so none is negative.
void FitArraysToCounts(operator_command_t* m) {
  m->path_x.resize(static_cast<size_t>(m->num_path_points));
  m->path_y.resize(static_cast<size_t>(m->num_path_points));
}

void FitArraysToCounts(ground_truth_t* m) {
  m->qpos.resize(static_cast<size_t>(m->nq));
  m->qvel.resize(static_cast<size_t>(m->nv));
}

void FitArraysToCounts(process_status_t* m) {
  m->counter_name.resize(static_cast<size_t>(m->num_counters));
  m->counter_value.resize(static_cast<size_t>(m->num_counters));
}

}  // namespace csb::lcm_check
