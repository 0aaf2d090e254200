#include "murk/core/spectral/band_vector.h"

#include <algorithm>
#include <limits>
#include <sstream>

namespace murk::spectral {

Wavelengths::Wavelengths(std::span<const double> centres_nm) {
  if (centres_nm.empty()) throw std::invalid_argument("at least one band is needed");
  if (centres_nm.size() > static_cast<std::size_t>(kMaxBands))
    throw std::invalid_argument("at most " + std::to_string(kMaxBands) + " bands, got " +
                                std::to_string(centres_nm.size()));
  n_ = static_cast<int>(centres_nm.size());
  for (int i = 0; i < n_; ++i) {
    const double c = centres_nm[i];
    if (!std::isfinite(c) || c <= 0.0)
      throw std::invalid_argument("band " + std::to_string(i) + " must be a positive wavelength");
    if (i > 0 && c <= centres_nm[i - 1])
      throw std::invalid_argument("bands must be strictly increasing");
    centre_[i] = c;
  }
  if (n_ == 1) {
    // A single band stands for a 1 nm wide line.
    edge_[0] = centre_[0] - 0.5;
    edge_[1] = centre_[0] + 0.5;
    return;
  }
  for (int i = 1; i < n_; ++i) edge_[i] = 0.5 * (centre_[i - 1] + centre_[i]);
  edge_[0] = centre_[0] - (edge_[1] - centre_[0]);
  edge_[n_] = centre_[n_ - 1] + (centre_[n_ - 1] - edge_[n_ - 1]);
  if (!(edge_[0] > 0.0))
    throw std::invalid_argument("the first band's lower edge falls at " + std::to_string(edge_[0]) +
                                " nm: space the bands closer");
}

Wavelengths Wavelengths::range(double start_nm, double stop_nm, double step_nm) {
  if (!(step_nm > 0.0)) throw std::invalid_argument("step must be positive");
  if (!(stop_nm >= start_nm)) throw std::invalid_argument("stop must not be below start");
  std::vector<double> c;
  // Tolerate rounding so that 400..600 step 20 includes 600.
  for (int i = 0;; ++i) {
    const double nm = start_nm + i * step_nm;
    if (nm > stop_nm + 1e-9 * step_nm) break;
    c.push_back(nm);
    if (c.size() > static_cast<std::size_t>(kMaxBands)) break;
  }
  return Wavelengths(c);
}

bool operator==(const Wavelengths& a, const Wavelengths& b) {
  if (a.n_ != b.n_) return false;
  for (int i = 0; i < a.n_; ++i)
    if (a.centre_[i] != b.centre_[i]) return false;
  return true;
}

BandVector BandVector::from(std::span<const double> values) {
  if (values.size() > static_cast<std::size_t>(kMaxBands))
    throw std::invalid_argument("too many band values");
  BandVector r(static_cast<int>(values.size()), 0.0);
  for (int i = 0; i < r.n_; ++i) r.v_[i] = values[i];
  return r;
}

double BandVector::sum() const {
  double s = 0.0;
  for (int i = 0; i < n_; ++i) s += v_[i];
  return s;
}

double BandVector::min_value() const {
  double m = std::numeric_limits<double>::infinity();
  for (int i = 0; i < n_; ++i) m = std::min(m, v_[i]);
  return m;
}

double BandVector::max_value() const {
  double m = -std::numeric_limits<double>::infinity();
  for (int i = 0; i < n_; ++i) m = std::max(m, v_[i]);
  return m;
}

bool BandVector::all_finite() const {
  for (int i = 0; i < n_; ++i)
    if (!std::isfinite(v_[i])) return false;
  return true;
}

bool operator==(const BandVector& a, const BandVector& b) {
  if (a.n_ != b.n_) return false;
  for (int i = 0; i < a.n_; ++i)
    if (a.v_[i] != b.v_[i]) return false;
  return true;
}

double interpolate(const SpectralTable& t, double nm) {
  if (t.nm.empty()) return 0.0;
  if (nm <= t.nm.front()) return t.value.front();
  if (nm >= t.nm.back()) return t.value.back();
  const auto it = std::upper_bound(t.nm.begin(), t.nm.end(), nm);
  const std::size_t j = static_cast<std::size_t>(it - t.nm.begin());
  const double x0 = t.nm[j - 1], x1 = t.nm[j];
  const double u = (nm - x0) / (x1 - x0);
  return t.value[j - 1] + u * (t.value[j] - t.value[j - 1]);
}

BandVector sample_at_centres(const SpectralTable& table, const Wavelengths& wl) {
  BandVector r(wl.size(), 0.0);
  for (int i = 0; i < wl.size(); ++i) r[i] = interpolate(table, wl[i]);
  return r;
}

namespace {
// Integral of the piecewise-linear interpolant (constant beyond the ends) over [a, b].
double integrate_table(const SpectralTable& t, double a, double b) {
  // Breakpoints: a, every table node inside (a, b), b. The interpolant is linear
  // between consecutive breakpoints, so the trapezoid rule is exact.
  double total = 0.0;
  double x_prev = a, y_prev = interpolate(t, a);
  for (double x : t.nm) {
    if (x <= a) continue;
    if (x >= b) break;
    const double y = interpolate(t, x);
    total += 0.5 * (y + y_prev) * (x - x_prev);
    x_prev = x;
    y_prev = y;
  }
  total += 0.5 * (interpolate(t, b) + y_prev) * (b - x_prev);
  return total;
}
}  // namespace

BandVector band_average(const SpectralTable& table, const Wavelengths& wl) {
  BandVector r(wl.size(), 0.0);
  for (int i = 0; i < wl.size(); ++i) {
    const double a = wl.lower_edge(i), b = wl.upper_edge(i);
    r[i] = integrate_table(table, a, b) / (b - a);
  }
  return r;
}

std::string to_string(const BandVector& v, int precision) {
  std::ostringstream os;
  os.precision(precision);
  os << '[';
  for (int i = 0; i < v.size(); ++i) os << (i ? ", " : "") << v[i];
  os << ']';
  return os.str();
}

}  // namespace murk::spectral
