#pragma once
// Spectral values on a set of bands. The bands' wavelengths live in a
// Wavelengths object beside the values; a BandVector never implies them.

#include <array>
#include <cassert>
#include <cmath>
#include <cstddef>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

namespace murk::spectral {

// Enough for 360-830 nm in 5 nm steps (colour tests); scenes use 11 by default.
inline constexpr int kMaxBands = 96;

// Band centres in nm, strictly increasing, with band edges halfway between
// neighbouring centres (the outer edges mirror the nearest half-width).
class Wavelengths {
 public:
  Wavelengths() = default;
  // Throws std::invalid_argument when empty, too many, not finite, not increasing,
  // or spaced so widely that the first band's lower edge is not positive.
  explicit Wavelengths(std::span<const double> centres_nm);
  static Wavelengths range(double start_nm, double stop_nm, double step_nm);
  static Wavelengths default_bands() { return range(400.0, 600.0, 20.0); }

  int size() const { return n_; }
  double operator[](int i) const { return centre_[i]; }
  double centre(int i) const { return centre_[i]; }
  double lower_edge(int i) const { return edge_[i]; }
  double upper_edge(int i) const { return edge_[i + 1]; }
  double width(int i) const { return edge_[i + 1] - edge_[i]; }
  std::vector<double> centres() const { return {centre_.begin(), centre_.begin() + n_}; }

  friend bool operator==(const Wavelengths& a, const Wavelengths& b);

 private:
  int n_ = 0;
  std::array<double, kMaxBands> centre_{};
  std::array<double, kMaxBands + 1> edge_{};
};

// A value per band with elementwise arithmetic. Fixed capacity, run-time size.
class BandVector {
 public:
  BandVector() = default;
  BandVector(int n, double value) : n_(n) {
    assert(n >= 0 && n <= kMaxBands);
    for (int i = 0; i < n_; ++i) v_[i] = value;
  }
  static BandVector from(std::span<const double> values);

  int size() const { return n_; }
  double& operator[](int i) {
    assert(i >= 0 && i < n_);
    return v_[i];
  }
  double operator[](int i) const {
    assert(i >= 0 && i < n_);
    return v_[i];
  }
  const double* begin() const { return v_.data(); }
  const double* end() const { return v_.data() + n_; }
  double* begin() { return v_.data(); }
  double* end() { return v_.data() + n_; }
  std::vector<double> to_vector() const { return {begin(), end()}; }

  BandVector& operator+=(const BandVector& o) { return apply(o, [](double& a, double b) { a += b; }); }
  BandVector& operator-=(const BandVector& o) { return apply(o, [](double& a, double b) { a -= b; }); }
  BandVector& operator*=(const BandVector& o) { return apply(o, [](double& a, double b) { a *= b; }); }
  BandVector& operator/=(const BandVector& o) { return apply(o, [](double& a, double b) { a /= b; }); }
  BandVector& operator*=(double s) {
    for (int i = 0; i < n_; ++i) v_[i] *= s;
    return *this;
  }
  BandVector& operator/=(double s) {
    for (int i = 0; i < n_; ++i) v_[i] /= s;
    return *this;
  }
  BandVector& operator+=(double s) {
    for (int i = 0; i < n_; ++i) v_[i] += s;
    return *this;
  }

  double sum() const;
  double min_value() const;
  double max_value() const;
  bool all_finite() const;

  template <class F>
  BandVector map(F f) const {
    BandVector r = *this;
    for (int i = 0; i < n_; ++i) r.v_[i] = f(v_[i]);
    return r;
  }

  friend bool operator==(const BandVector& a, const BandVector& b);

 private:
  template <class Op>
  BandVector& apply(const BandVector& o, Op op) {
    if (o.n_ != n_) throw std::invalid_argument("BandVector: band counts differ");
    for (int i = 0; i < n_; ++i) op(v_[i], o.v_[i]);
    return *this;
  }

  int n_ = 0;
  std::array<double, kMaxBands> v_{};
};

inline BandVector operator+(BandVector a, const BandVector& b) { return a += b; }
inline BandVector operator-(BandVector a, const BandVector& b) { return a -= b; }
inline BandVector operator*(BandVector a, const BandVector& b) { return a *= b; }
inline BandVector operator/(BandVector a, const BandVector& b) { return a /= b; }
inline BandVector operator*(BandVector a, double s) { return a *= s; }
inline BandVector operator*(double s, BandVector a) { return a *= s; }
inline BandVector operator/(BandVector a, double s) { return a /= s; }
inline BandVector operator+(BandVector a, double s) { return a += s; }
inline BandVector exp(const BandVector& a) { return a.map([](double x) { return std::exp(x); }); }

// A tabulated function of wavelength: (nm, value) pairs with increasing nm.
struct SpectralTable {
  std::vector<double> nm;
  std::vector<double> value;
};

// A table from rows with .nm and .value members (the data tables' row types).
template <class Row, std::size_t N>
SpectralTable make_table(const Row (&rows)[N]) {
  SpectralTable t;
  t.nm.reserve(N);
  t.value.reserve(N);
  for (const Row& r : rows) {
    t.nm.push_back(r.nm);
    t.value.push_back(r.value);
  }
  return t;
}

// Linear interpolation in a table; outside it, the nearest end value.
double interpolate(const SpectralTable& table, double nm);
// The table at each band centre.
BandVector sample_at_centres(const SpectralTable& table, const Wavelengths& wl);
// The table's mean over each band [lower_edge, upper_edge], integrated exactly
// for the piecewise-linear interpolant.
BandVector band_average(const SpectralTable& table, const Wavelengths& wl);

// f(nm) at each band centre.
template <class F>
BandVector sample_at_centres(F f, const Wavelengths& wl) {
  BandVector r(wl.size(), 0.0);
  for (int i = 0; i < wl.size(); ++i) r[i] = f(wl[i]);
  return r;
}

// Mean of f over each band (Simpson's rule on `steps` panels per band).
template <class F>
BandVector band_average(F f, const Wavelengths& wl, int steps = 16) {
  BandVector r(wl.size(), 0.0);
  for (int i = 0; i < wl.size(); ++i) {
    const double a = wl.lower_edge(i), b = wl.upper_edge(i);
    const double h = (b - a) / (2 * steps);
    double s = f(a) + f(b);
    for (int k = 1; k < 2 * steps; ++k) s += (k % 2 ? 4.0 : 2.0) * f(a + k * h);
    r[i] = s * h / 3.0 / (b - a);
  }
  return r;
}

std::string to_string(const BandVector& v, int precision = 5);

}  // namespace murk::spectral
