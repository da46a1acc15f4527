// Initialising fixed-size Eigen values that sit in aggregates.
//
// A fixed-size Eigen matrix has a user-provided default constructor that leaves its coefficients unset, so `{}`
// does not zero it: `std::array<Eigen::Vector3d, 4> a{};` and a member given `{}` in an aggregate initialiser
// (`Sample{value, {}, {}}`, which replaces the member's `= Vector3::Zero()`) both hold whatever the memory held.
// Give such members an explicit value: `= Vector3::Zero()`, or for an array `= csb::ZeroArray<Vector3, N>()`.
#pragma once

#include <array>
#include <cstddef>

namespace csb {

// An array of N fixed-size Eigen values, every coefficient 0.
template <typename T, std::size_t N>
std::array<T, N> ZeroArray() {
  std::array<T, N> out;
  out.fill(T::Zero());
  return out;
}

// An array of N fixed-size Eigen values, each the identity (rotations).
template <typename T, std::size_t N>
std::array<T, N> IdentityArray() {
  std::array<T, N> out;
  out.fill(T::Identity());
  return out;
}

}  // namespace csb
