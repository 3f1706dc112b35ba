#pragma once
// A dense row-major n-d array: the in-memory form of every HDF5 dataset the
// project reads or writes. Deliberately plain (no torch) so non-network
// stages compile fast.
#include <cstdint>
#include <numeric>
#include <stdexcept>
#include <vector>

namespace ig {

template <typename T>
struct Array {
  std::vector<int64_t> shape;
  std::vector<T> data;

  Array() = default;
  explicit Array(std::vector<int64_t> s, T fill = T{}) : shape(std::move(s)), data(count(shape), fill) {}

  static int64_t count(const std::vector<int64_t>& s) {
    return std::accumulate(s.begin(), s.end(), int64_t{1}, std::multiplies<int64_t>());
  }
  int64_t size() const { return static_cast<int64_t>(data.size()); }
  int64_t dim(int i) const { return shape.at(i); }
  int ndim() const { return static_cast<int>(shape.size()); }
  bool empty() const { return data.empty(); }
  // Row r of a 2-d array (or the r-th slice along axis 0 of any array).
  T* row(int64_t r) { return data.data() + r * (shape.empty() ? 0 : size() / shape[0]); }
  const T* row(int64_t r) const { return data.data() + r * (shape.empty() ? 0 : size() / shape[0]); }
  T& at(int64_t r, int64_t c) { return data[r * shape[1] + c]; }
  const T& at(int64_t r, int64_t c) const { return data[r * shape[1] + c]; }
};

}  // namespace ig
