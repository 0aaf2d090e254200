#include "murk/client/tracker/cable_hypothesis.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <optional>

namespace murk::tracker {

namespace {

// Bilinear sample of the level at a murk pixel coordinate; false outside the valid area.
bool sample(const WorkingImage& w, const cv::Point2d& p, double& value) {
  const double x = p.x - 0.5, y = p.y - 0.5;
  if (x < 0 || y < 0 || x > w.level.cols - 1.001 || y > w.level.rows - 1.001) return false;
  const int x0 = int(x), y0 = int(y);
  if (!w.valid.at<std::uint8_t>(y0, x0)) return false;
  const double fx = x - x0, fy = y - y0;
  const float* r0 = w.level.ptr<float>(y0);
  const float* r1 = w.level.ptr<float>(y0 + 1);
  const double a = r0[x0], b = r0[x0 + 1], c = r1[x0], d = r1[x0 + 1];
  value = (1 - fy) * ((1 - fx) * a + fx * b) + fy * ((1 - fx) * c + fx * d);
  return true;
}

}  // namespace

BandEvidence measure_band(const WorkingImage& w, const CableCurve& curve, double width, bool dark,
                          double band_contrast, double texture_scale) {
  BandEvidence e;
  // The in-frame extent of the line; a bent centreline's samples beyond the frame are skipped below.
  const auto span = curve.line.clip(0.0, 0.0, w.level.cols, w.level.rows);
  if (!span) return e;
  e.t0 = span->first;
  e.t1 = span->second;
  const double half = 0.5 * width;
  // Inside: the middle half of the band. Outside: two strips clear of the
  // edges' blur on each side.
  const double in_offsets[3] = {-0.25 * width, 0.0, 0.25 * width};
  const double out_near = half + std::max(2.0, 0.25 * width), out_far = half + std::max(3.0, 0.5 * width);
  // The seabed's own variation at the band's scale (ripples as wide as a
  // cable look like one, but come with a texture that size).
  const double texture = w.texture(texture_scale * width);
  const double threshold = band_contrast * texture;
  std::vector<double> contrasts;
  int counted = 0;
  for (double t = e.t0; t <= e.t1; t += 1.5) {
    const cv::Point2d c = curve.at(t), n = curve.normal(t);
    // The band must stand out all across: its least contrasting inside sample counts.
    double in_lo = 1e300, in_hi = -1e300, v = 0, left = 0, right = 0;
    bool ok = true;
    for (double o : in_offsets) {
      ok = ok && sample(w, c + o * n, v);
      in_lo = std::min(in_lo, v);
      in_hi = std::max(in_hi, v);
    }
    for (double o : {out_near, out_far}) {
      ok = ok && sample(w, c - o * n, v);
      left += v / 2;
      ok = ok && sample(w, c + o * n, v);
      right += v / 2;
    }
    if (!ok) continue;
    ++counted;
    // Weber contrast: the smaller step to either side, over the brighter side.
    const double background = std::max({left, right, 1e-9});
    const double c_value = (dark ? std::min(left, right) - in_hi : in_lo - std::max(left, right)) / background;
    if (c_value > threshold) contrasts.push_back(c_value);
  }
  if (counted == 0) return e;
  e.support = double(contrasts.size()) / counted;
  if (!contrasts.empty()) {
    const auto mid = contrasts.begin() + std::ptrdiff_t(contrasts.size() / 2);
    std::nth_element(contrasts.begin(), mid, contrasts.end());
    e.weber = *mid;
    e.contrast = *mid / texture;
  }
  return e;
}

namespace {

// The level across a line, averaged along it: profile[i] at offset
// s = (i - half) * step along the normal, over stations every 4 px of
// [t0, t1] where the whole profile lies in the valid area. Empty if fewer
// than 3 stations qualify.
std::vector<double> cross_profile(const WorkingImage& w, const CableLine& line, double t0, double t1, int half,
                                  double step) {
  const cv::Point2d n = line.normal();
  std::vector<double> sum(std::size_t(2 * half + 1), 0.0), one(sum.size());
  int stations = 0;
  for (double t = t0; t <= t1; t += 4.0) {
    const cv::Point2d c = line.at(t);
    bool ok = true;
    for (int i = -half; i <= half && ok; ++i) ok = sample(w, c + (i * step) * n, one[std::size_t(i + half)]);
    if (!ok) continue;
    for (std::size_t i = 0; i < sum.size(); ++i) sum[i] += one[i];
    ++stations;
  }
  if (stations < 3) return {};
  for (auto& v : sum) v /= stations;
  return sum;
}

// The offset (in profile steps from the centre) of the steepest rise
// (sign +1) or fall (sign -1) of the profile within [lo, hi], refined to a
// fraction of a step by a parabola; nullopt if the profile never moves that way.
std::optional<double> steepest(const std::vector<double>& profile, int half, int lo, int hi, int sign) {
  lo = std::max(lo, -half + 1);
  hi = std::min(hi, half - 1);
  double best = 0.0;
  int at = 0;
  auto slope = [&](int i) { return sign * 0.5 * (profile[std::size_t(i + 1 + half)] - profile[std::size_t(i - 1 + half)]); };
  for (int i = lo; i <= hi; ++i)
    if (slope(i) > best) best = slope(i), at = i;
  if (best <= 0.0) return std::nullopt;
  double frac = 0.0;
  if (at > -half + 1 && at < half - 1) {
    const double a = slope(at - 1), b = best, c = slope(at + 1);
    const double denom = a - 2 * b + c;
    if (denom < 0) frac = std::clamp(0.5 * (a - c) / denom, -0.5, 0.5);
  }
  return at + frac;
}

constexpr double kProfileStep = 0.5;  // pixels

// Moves both edges of a band to the steepest steps of its averaged cross
// profile near where they are now: the segments' edges are a pixel or so off.
void refine_edges(const WorkingImage& w, CableHypothesis& h, double t0, double t1) {
  const double reach = std::max(2.0, 0.2 * h.width);
  const int half = int(std::ceil((0.5 * h.width + reach + 1.0) / kProfileStep));
  const auto profile = cross_profile(w, h.line, t0, t1, half, kProfileStep);
  if (profile.empty()) return;
  // Along the normal, a dark band falls at its near edge and rises at its far edge.
  const int near_sign = h.dark ? -1 : 1;
  const int e = int(std::lround(0.5 * h.width / kProfileStep)), r = int(std::lround(reach / kProfileStep));
  const auto lo = steepest(profile, half, -e - r, -e + r, near_sign);
  const auto hi = steepest(profile, half, e - r, e + r, -near_sign);
  if (!lo || !hi || *hi <= *lo) return;
  h.line.rho += 0.5 * (*lo + *hi) * kProfileStep;
  h.width = (*hi - *lo) * kProfileStep;
}

// Least squares u = a + b t + c t^2 over the kept points.
bool fit_quadratic(const std::vector<double>& t, const std::vector<double>& u, const std::vector<bool>& keep,
                   double scale, cv::Vec3d& abc) {
  cv::Matx33d m = cv::Matx33d::zeros();
  cv::Vec3d r(0, 0, 0);
  int n = 0;
  for (std::size_t i = 0; i < t.size(); ++i) {
    if (!keep[i]) continue;
    const double x = t[i] / scale;  // scaled for conditioning
    const cv::Vec3d phi(1.0, x, x * x);
    m += phi * phi.t();
    r += phi * u[i];
    ++n;
  }
  cv::Mat solution(3, 1, CV_64F, abc.val);  // writes into abc
  if (n < 6 || !cv::solve(cv::Mat(m), cv::Mat(r), solution, cv::DECOMP_CHOLESKY)) return false;
  abc[1] /= scale;
  abc[2] /= scale * scale;
  return true;
}

// Follows the band station by station (every 6 px: the centre between its
// two edges, from a cross profile averaged over 4 px along it) and fits the
// centreline offset a + b t + c t^2 to those centres, dropping stations off
// the fit. Each pass looks for the edges near the last fit, so a bent cable
// is followed further out pass by pass, until no more stations join. The
// tangent at t = 0 becomes the line; the bend is limited to max_bend
// (CableCurve::bend).
void fit_centreline(const WorkingImage& w, CableHypothesis& h, double t0, double t1, double max_bend,
                    double min_step) {
  std::size_t followed = 0;
  for (int pass = 0; pass < 6; ++pass) {
    const CableCurve curve = h.curve();
    const double reach = std::max(2.0, 0.25 * h.width);
    const int half = int(std::ceil((0.5 * h.width + reach + 1.0) / kProfileStep));
    const int e = int(std::lround(0.5 * h.width / kProfileStep)), r = int(std::lround(reach / kProfileStep));
    const int near_sign = h.dark ? -1 : 1;
    std::vector<double> ts, us, widths;
    std::vector<double> profile(std::size_t(2 * half + 1)), one(profile.size());
    for (double t = t0 + 3.0; t <= t1 - 3.0; t += 6.0) {
      std::fill(profile.begin(), profile.end(), 0.0);
      bool ok = true;
      for (double sub : {-2.0, 0.0, 2.0}) {
        const cv::Point2d c = curve.at(t + sub), n = curve.normal(t + sub);
        for (int i = -half; i <= half && ok; ++i) ok = sample(w, c + (i * kProfileStep) * n, one[std::size_t(i + half)]);
        for (std::size_t i = 0; ok && i < profile.size(); ++i) profile[i] += one[i];
      }
      if (!ok) continue;
      const auto lo = steepest(profile, half, -e - r, -e + r, near_sign);
      const auto hi = steepest(profile, half, e - r, e + r, -near_sign);
      if (!lo || !hi) continue;
      const double wk = (*hi - *lo) * kProfileStep;
      if (wk < 0.6 * h.width || wk > 1.5 * h.width) continue;
      // The steepest steps are edges only if the band between them stands out
      // from both sides (Weber, as measure_band): elsewhere they are noise.
      auto at = [&](double offset) { return profile[std::size_t(std::clamp(int(std::lround(offset)), -half, half) + half)]; };
      const double mid = 0.5 * (*lo + *hi), quarter = 0.25 * (*hi - *lo);
      const double in = h.dark ? std::max({at(mid - quarter), at(mid), at(mid + quarter)})
                               : std::min({at(mid - quarter), at(mid), at(mid + quarter)});
      const double gap = std::max(2.0, 0.25 * wk) / kProfileStep;
      const double left = at(*lo - gap), right = at(*hi + gap);
      const double step = (h.dark ? std::min(left, right) - in : in - std::max(left, right)) / std::max({left, right, 1e-9});
      if (step < min_step) continue;

      ts.push_back(t);
      us.push_back(h.bend * t * t + 0.5 * (*lo + *hi) * kProfileStep);  // offset from the line
      widths.push_back(wk);
    }
    if (pass > 0 && ts.size() <= followed) return;  // no further than the last pass
    followed = ts.size();
    std::vector<bool> keep(ts.size(), true);
    const double scale = std::max(1.0, 0.5 * (t1 - t0));
    cv::Vec3d abc;
    if (!fit_quadratic(ts, us, keep, scale, abc)) return;
    std::vector<double> residual(ts.size());
    for (std::size_t i = 0; i < ts.size(); ++i) residual[i] = std::abs(us[i] - (abc[0] + abc[1] * ts[i] + abc[2] * ts[i] * ts[i]));
    std::vector<double> sorted = residual;
    std::nth_element(sorted.begin(), sorted.begin() + std::ptrdiff_t(sorted.size() / 2), sorted.end());
    const double cut = std::max(1.0, 3.0 * 1.4826 * sorted[sorted.size() / 2]);
    for (std::size_t i = 0; i < ts.size(); ++i) keep[i] = residual[i] <= cut;
    if (!fit_quadratic(ts, us, keep, scale, abc)) return;
    // Rebase on the tangent at t = 0.
    const cv::Point2d p0 = h.line.at(0.0) + abc[0] * h.line.normal();
    const cv::Point2d dir = h.line.direction() + abc[1] * h.line.normal();
    h.line = CableLine::through(p0, p0 + dir, h.line.origin);
    h.bend = std::clamp(abc[2], -max_bend, max_bend);
    std::vector<double> kept_widths;
    for (std::size_t i = 0; i < ts.size(); ++i)
      if (keep[i]) kept_widths.push_back(widths[i]);
    std::nth_element(kept_widths.begin(), kept_widths.begin() + std::ptrdiff_t(kept_widths.size() / 2), kept_widths.end());
    h.width = kept_widths[kept_widths.size() / 2];
  }
}

}  // namespace

std::vector<CableHypothesis> find_hypotheses(const std::vector<Segment>& segments, const WorkingImage& w,
                                             const cv::Point2d& origin, const CableParams& p) {
  const double image_width = w.level.cols;
  const double min_width = std::max(2.0, p.min_width * image_width), max_width = p.max_width * image_width;
  const double cos_parallel = std::cos(p.parallel_deg * std::numbers::pi / 180.0);
  const bool want_dark = p.polarity != Polarity::bright, want_bright = p.polarity != Polarity::dark;
  std::vector<CableHypothesis> found;
  // A bow of max_bend (of the width) over half the frame's width.
  const double max_bend = 4.0 * p.max_bend / image_width;
  auto add = [&](CableHypothesis h, double t0, double t1) {
    refine_edges(w, h, t0, t1);
    if (h.width < min_width || h.width > max_width) return;
    h.evidence = measure_band(w, h.curve(), h.width, h.dark, p.band_contrast, p.texture_scale);
    if (h.evidence.support < 0.5 * p.track_support) return;
    // Worth following along its whole length.
    fit_centreline(w, h, h.evidence.t0, h.evidence.t1, max_bend,
                   p.band_contrast * w.texture(p.texture_scale * h.width));
    if (h.width < min_width || h.width > max_width) return;
    h.evidence = measure_band(w, h.curve(), h.width, h.dark, p.band_contrast, p.texture_scale);
    if (h.evidence.support > 0) found.push_back(h);
  };
  auto along = [&](const CableLine& l, const Segment& s) {
    const double ta = l.along(s.a), tb = l.along(s.b);
    return std::pair{std::min(ta, tb), std::max(ta, tb)};
  };
  // Pairs of segments: two edges of opposite sense.
  for (std::size_t i = 0; i < segments.size(); ++i) {
    for (std::size_t j = i + 1; j < segments.size(); ++j) {
      const Segment& a = segments[i];
      const Segment& b = segments[j];
      cv::Point2d da = a.direction(), db = b.direction();
      const double cosine = da.dot(db);
      if (std::abs(cosine) < cos_parallel) continue;
      if (cosine < 0) db = -db;
      // The common direction, length-weighted, and its normal.
      cv::Point2d d = da * a.length() + db * b.length();
      d /= cv::norm(d);
      const cv::Point2d n(d.y, -d.x);  // CableLine: direction = normal turned +90 deg
      const double ra = ((a.a + a.b) * 0.5 - origin).dot(n), rb = ((b.a + b.b) * 0.5 - origin).dot(n);
      const double width = std::abs(ra - rb);
      if (width < min_width || width > max_width) continue;
      // Overlap along the direction.
      const double a0 = std::min(a.a.dot(d), a.b.dot(d)), a1 = std::max(a.a.dot(d), a.b.dot(d));
      const double b0 = std::min(b.a.dot(d), b.b.dot(d)), b1 = std::max(b.a.dot(d), b.b.dot(d));
      const double overlap = std::min(a1, b1) - std::max(a0, b0);
      if (overlap < p.pair_overlap * std::min(a.length(), b.length())) continue;
      // Sense of the edges, seen from inside the band: both darkening
      // inwards is a dark band, both brightening a bright one.
      const cv::Point2d inward_a = ra < rb ? n : -n;
      const double ga = a.gradient.dot(inward_a), gb = b.gradient.dot(-inward_a);
      if (ga * gb <= 0) continue;
      const bool dark = ga < 0;
      if ((dark && !want_dark) || (!dark && !want_bright)) continue;
      CableHypothesis h;
      h.line = CableLine{origin, 0.5 * (ra + rb), std::atan2(n.y, n.x)};
      h.width = width;
      h.dark = dark;
      const auto [ta0, ta1] = along(h.line, a);
      const auto [tb0, tb1] = along(h.line, b);
      add(h, std::max(ta0, tb0), std::min(ta1, tb1));
    }
  }
  // Single long edges whose partner the segments missed (a ragged or faint
  // far side): the partner is the steepest opposite step of the averaged
  // cross profile on the band's side.
  const std::size_t singles = std::min<std::size_t>(segments.size(), 20);
  const int half = int(std::ceil(max_width / kProfileStep));
  for (std::size_t i = 0; i < singles; ++i) {
    const Segment& s = segments[i];
    const CableLine edge = CableLine::through(s.a, s.b, origin);
    const auto [t0, t1] = along(edge, s);
    const auto profile = cross_profile(w, edge, t0, t1, half, kProfileStep);
    if (profile.empty()) continue;
    // Rising along the normal at the edge: darker on the negative side.
    const bool rising = s.gradient.dot(edge.normal()) > 0;
    for (const bool dark : {true, false}) {
      if ((dark && !want_dark) || (!dark && !want_bright)) continue;
      // A dark band lies on the edge's darker side, a bright one on its brighter side.
      const int side = (dark == rising) ? -1 : 1;
      const int lo = int(std::ceil(min_width / kProfileStep)), hi = half - 1;
      // Walking from the edge into the band, its far edge steps back: up for dark, down for bright.
      const int far_sign = side * (dark ? 1 : -1);
      const auto at = side > 0 ? steepest(profile, half, lo, hi, far_sign) : steepest(profile, half, -hi, -lo, far_sign);
      if (!at) continue;
      CableHypothesis h;
      h.line = edge;
      h.line.rho += 0.5 * *at * kProfileStep;
      h.width = std::abs(*at) * kProfileStep;
      h.dark = dark;
      add(h, t0, t1);
    }
  }
  std::sort(found.begin(), found.end(), [](const auto& x, const auto& y) { return x.score() > y.score(); });
  // Fragments of the same two edges give the same band many times over.
  std::vector<CableHypothesis> distinct;
  for (const auto& h : found) {
    bool duplicate = false;
    for (const auto& k : distinct) {
      const CableLine l = h.line.wrapped_near(k.line.theta);
      if (std::abs(l.rho - k.line.rho) < 0.5 * std::max(h.width, k.width) &&
          line_angle_between(l.theta, k.line.theta) < 3.0 * std::numbers::pi / 180.0) {
        duplicate = true;
        break;
      }
    }
    if (!duplicate) distinct.push_back(h);
  }
  return distinct;
}

}  // namespace murk::tracker
