#include "data/length_normalize.h"

#include <algorithm>
#include <cmath>

#include "core/error.h"

namespace ig {

namespace {

void check_input(const Array<float>& seq, int64_t L, const char* what) {
  if (seq.ndim() != 2 || seq.dim(0) < 1) fail(what, "expected a [n, D] sequence with n >= 1");
  if (L < 1) fail(what, "target length must be >= 1, got " + std::to_string(L));
}

// Position in [0, n−1] that padded position x (>= 0) copies: a triangle
// wave of period 2(n−1), numpy's "reflect" (edge not repeated).
double fold(double x, int64_t n) {
  if (n <= 1) return 0.0;
  const double period = 2.0 * static_cast<double>(n - 1);
  double k = std::fmod(x, period);
  if (k < 0) k += period;
  return k <= static_cast<double>(n - 1) ? k : period - k;
}

}  // namespace

LengthStrategy parse_length_strategy(const std::string& name, const std::string& field) {
  if (name == "interpolate") return LengthStrategy::Interpolate;
  if (name == "truncate") return LengthStrategy::Truncate;
  if (name == "reflect-pad") return LengthStrategy::ReflectPad;
  fail(field, "unknown length strategy '" + name + "' (known: interpolate, truncate, reflect-pad)");
}

std::string length_strategy_name(LengthStrategy s) {
  switch (s) {
    case LengthStrategy::Interpolate: return "interpolate";
    case LengthStrategy::Truncate: return "truncate";
    case LengthStrategy::ReflectPad: return "reflect-pad";
  }
  return "?";
}

int64_t target_length(LengthStrategy s, const std::vector<int64_t>& lengths) {
  if (lengths.empty()) fail("length normalisation", "no sequences");
  return s == LengthStrategy::ReflectPad ? *std::max_element(lengths.begin(), lengths.end())
                                         : *std::min_element(lengths.begin(), lengths.end());
}

Array<float> resample_linear(const Array<float>& seq, int64_t L) {
  check_input(seq, L, "resample_linear");
  const int64_t n = seq.dim(0), D = seq.dim(1);
  Array<float> out({L, D});
  for (int64_t j = 0; j < L; ++j) {
    const double x = to_own_index(static_cast<double>(j), L, n, LengthStrategy::Interpolate);
    const int64_t i0 = std::min<int64_t>(static_cast<int64_t>(std::floor(x)), n - 1);
    const int64_t i1 = std::min<int64_t>(i0 + 1, n - 1);
    const double w = x - static_cast<double>(i0);
    const float* a = seq.row(i0);
    const float* b = seq.row(i1);
    float* o = out.row(j);
    for (int64_t d = 0; d < D; ++d) o[d] = static_cast<float>((1.0 - w) * a[d] + w * b[d]);
  }
  return out;
}

Array<float> truncate_rows(const Array<float>& seq, int64_t L) {
  check_input(seq, L, "truncate_rows");
  if (L > seq.dim(0)) fail("truncate_rows", "cannot truncate " + std::to_string(seq.dim(0)) + " rows to " + std::to_string(L));
  Array<float> out({L, seq.dim(1)});
  std::copy(seq.data.begin(), seq.data.begin() + L * seq.dim(1), out.data.begin());
  return out;
}

Array<float> reflect_pad(const Array<float>& seq, int64_t L) {
  check_input(seq, L, "reflect_pad");
  const int64_t n = seq.dim(0), D = seq.dim(1);
  if (L < n) fail("reflect_pad", "cannot pad " + std::to_string(n) + " rows to fewer (" + std::to_string(L) + ")");
  Array<float> out({L, D});
  for (int64_t j = 0; j < L; ++j) {
    const int64_t src = static_cast<int64_t>(fold(static_cast<double>(j), n));
    std::copy(seq.row(src), seq.row(src) + D, out.row(j));
  }
  return out;
}

Array<float> normalize_length(const Array<float>& seq, int64_t L, LengthStrategy s) {
  switch (s) {
    case LengthStrategy::Interpolate: return resample_linear(seq, L);
    case LengthStrategy::Truncate: return truncate_rows(seq, L);
    case LengthStrategy::ReflectPad: return reflect_pad(seq, L);
  }
  fail("normalize_length", "unknown strategy");
}

std::vector<Array<float>> normalize_lengths(const std::vector<Array<float>>& seqs, LengthStrategy s, int64_t L) {
  if (L == 0) {
    std::vector<int64_t> lengths;
    for (const auto& q : seqs) lengths.push_back(q.ndim() == 2 ? q.dim(0) : 0);
    L = target_length(s, lengths);
  }
  std::vector<Array<float>> out;
  out.reserve(seqs.size());
  for (const auto& q : seqs) out.push_back(normalize_length(q, L, s));
  return out;
}

double to_own_index(double j, int64_t L, int64_t n, LengthStrategy s) {
  switch (s) {
    case LengthStrategy::Interpolate:
      return L <= 1 ? 0.0 : j * static_cast<double>(n - 1) / static_cast<double>(L - 1);
    case LengthStrategy::Truncate: return j;
    case LengthStrategy::ReflectPad: return fold(j, n);
  }
  return j;
}

double to_normalized_index(double t, int64_t n, int64_t L, LengthStrategy s) {
  switch (s) {
    case LengthStrategy::Interpolate:
      return n <= 1 ? 0.0 : t * static_cast<double>(L - 1) / static_cast<double>(n - 1);
    case LengthStrategy::Truncate: return std::min(t, static_cast<double>(L - 1));
    case LengthStrategy::ReflectPad: return t;
  }
  return t;
}

int64_t to_own_row(double j, int64_t L, int64_t n, LengthStrategy s) {
  const double x = to_own_index(j, L, n, s);
  return std::clamp<int64_t>(static_cast<int64_t>(std::llround(x)), 0, n - 1);
}

}  // namespace ig
