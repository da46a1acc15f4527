// Little-endian access to fields at explicit byte offsets of a wire buffer. The robot's packets are packed
// (no padding) and little-endian whatever the host, so every field goes through these and never through a cast.
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstring>

namespace csb::hw_bridge::wire {

inline void PutU8(uint8_t* buf, size_t offset, uint8_t value) { buf[offset] = value; }
inline uint8_t GetU8(const uint8_t* buf, size_t offset) { return buf[offset]; }

inline void PutU16(uint8_t* buf, size_t offset, uint16_t value) {
  buf[offset] = static_cast<uint8_t>(value);
  buf[offset + 1] = static_cast<uint8_t>(value >> 8);
}
inline uint16_t GetU16(const uint8_t* buf, size_t offset) {
  return static_cast<uint16_t>(buf[offset] | (buf[offset + 1] << 8));
}

inline void PutU32(uint8_t* buf, size_t offset, uint32_t value) {
  for (int i = 0; i < 4; ++i) buf[offset + i] = static_cast<uint8_t>(value >> (8 * i));
}
inline uint32_t GetU32(const uint8_t* buf, size_t offset) {
  uint32_t value = 0;
  for (int i = 0; i < 4; ++i) value |= static_cast<uint32_t>(buf[offset + i]) << (8 * i);
  return value;
}

inline void PutI16(uint8_t* buf, size_t offset, int16_t value) { PutU16(buf, offset, static_cast<uint16_t>(value)); }
inline int16_t GetI16(const uint8_t* buf, size_t offset) { return static_cast<int16_t>(GetU16(buf, offset)); }
inline void PutI32(uint8_t* buf, size_t offset, int32_t value) { PutU32(buf, offset, static_cast<uint32_t>(value)); }
inline int32_t GetI32(const uint8_t* buf, size_t offset) { return static_cast<int32_t>(GetU32(buf, offset)); }

// IEEE-754 binary32, bit pattern copied (memcpy is the defined way to reinterpret it).
inline void PutF32(uint8_t* buf, size_t offset, float value) {
  uint32_t bits = 0;
  std::memcpy(&bits, &value, sizeof bits);
  PutU32(buf, offset, bits);
}
inline float GetF32(const uint8_t* buf, size_t offset) {
  const uint32_t bits = GetU32(buf, offset);
  float value = 0;
  std::memcpy(&value, &bits, sizeof value);
  return value;
}

// Reads or writes one field, so that a packet's layout is written once (a Visit function over its offsets) and
// serves both directions.
class Reader {
 public:
  explicit Reader(const uint8_t* buf) : buf_(buf) {}
  void U8(size_t offset, uint8_t& v) const { v = GetU8(buf_, offset); }
  void U16(size_t offset, uint16_t& v) const { v = GetU16(buf_, offset); }
  void U32(size_t offset, uint32_t& v) const { v = GetU32(buf_, offset); }
  void I16(size_t offset, int16_t& v) const { v = GetI16(buf_, offset); }
  void I32(size_t offset, int32_t& v) const { v = GetI32(buf_, offset); }
  void F32(size_t offset, float& v) const { v = GetF32(buf_, offset); }

 private:
  const uint8_t* buf_;
};

class Writer {
 public:
  explicit Writer(uint8_t* buf) : buf_(buf) {}
  void U8(size_t offset, const uint8_t& v) const { PutU8(buf_, offset, v); }
  void U16(size_t offset, const uint16_t& v) const { PutU16(buf_, offset, v); }
  void U32(size_t offset, const uint32_t& v) const { PutU32(buf_, offset, v); }
  void I16(size_t offset, const int16_t& v) const { PutI16(buf_, offset, v); }
  void I32(size_t offset, const int32_t& v) const { PutI32(buf_, offset, v); }
  void F32(size_t offset, const float& v) const { PutF32(buf_, offset, v); }

 private:
  uint8_t* buf_;
};

}  // namespace csb::hw_bridge::wire
