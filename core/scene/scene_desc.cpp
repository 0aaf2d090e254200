#include "murk/core/scene/scene_desc.h"

#include <algorithm>

#include "murk/core/scene/random.h"

#include <Eigen/Geometry>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <sstream>

namespace murk::scene {

namespace {
constexpr double kPi = std::numbers::pi;
double radians(double deg) { return deg * kPi / 180.0; }
}  // namespace

bool DomainDesc::contains(const Vec3& p, double tol) const {
  for (int i = 0; i < 3; ++i)
    if (p[i] < min[i] - tol || p[i] > max[i] + tol) return false;
  return true;
}

double PlumeDesc::concentration_at(const Vec3& p) const {
  const Vec3 d = (p - center).cwiseQuotient(radii);
  const double r = shape == PlumeShape::ellipsoid ? d.norm() : d.cwiseAbs().maxCoeff();
  if (profile == PlumeProfile::uniform) return r <= 1.0 ? concentration_g_m3 : 0.0;
  return concentration_g_m3 * std::exp(-0.5 * r * r);
}

std::optional<double> PlumeDesc::column(const Vec3& a, const Vec3& b) const {
  const double len = (b - a).norm();
  if (!(len > 0.0) || concentration_g_m3 == 0.0) return 0.0;
  // In units of the radii: d(t) = d0 + t e, t in [0, len].
  const Vec3 d0 = (a - center).cwiseQuotient(radii);
  const Vec3 e = ((b - a) / len).cwiseQuotient(radii);
  if (shape == PlumeShape::box) {
    if (profile == PlumeProfile::gaussian) return std::nullopt;
    double lo = 0.0, hi = len;  // the slabs |d_i| <= 1
    for (int i = 0; i < 3; ++i) {
      if (e[i] == 0.0) {
        if (std::abs(d0[i]) > 1.0) return 0.0;
        continue;
      }
      const double t0 = (-1.0 - d0[i]) / e[i], t1 = (1.0 - d0[i]) / e[i];
      lo = std::max(lo, std::min(t0, t1));
      hi = std::min(hi, std::max(t0, t1));
    }
    return concentration_g_m3 * std::max(0.0, hi - lo);
  }
  // r^2 = alpha t^2 + 2 beta t + gamma = alpha (t + beta / alpha)^2 + r_min^2.
  const double alpha = e.squaredNorm(), beta = d0.dot(e), gamma = d0.squaredNorm();
  const double r_min2 = std::max(0.0, gamma - beta * beta / alpha);
  if (profile == PlumeProfile::uniform) {
    if (r_min2 >= 1.0) return 0.0;
    const double half = std::sqrt((1.0 - r_min2) / alpha), mid = -beta / alpha;
    return concentration_g_m3 * std::max(0.0, std::min(len, mid + half) - std::max(0.0, mid - half));
  }
  // integral of exp(-alpha (t - mid)^2 / 2): sqrt(pi / (2 alpha)) (erf(x1) - erf(x0)),
  // x = sqrt(alpha / 2) (t - mid); through erfc where both ends lie on one side,
  // so that far from the centre the difference keeps its digits.
  const double k = std::sqrt(0.5 * alpha);
  const double x0 = k * beta / alpha, x1 = k * (len + beta / alpha);
  double span;
  if (x0 > 0.0) span = std::erfc(x0) - std::erfc(x1);
  else if (x1 < 0.0) span = std::erfc(-x1) - std::erfc(-x0);
  else span = std::erf(x1) - std::erf(x0);
  return concentration_g_m3 * std::exp(-0.5 * r_min2) * std::sqrt(std::numbers::pi / (2.0 * alpha)) * span;
}

double HeightfieldDesc::height_at(double x, double y) const {
  double dhdx, dhdy;
  return height_and_slope(x, y, dhdx, dhdy);
}

double HeightfieldDesc::height_and_slope(double x, double y, double& dhdx, double& dhdy) const {
  dhdx = dhdy = 0.0;
  if (amplitude_m <= 0.0) return 0.0;
  // Heights never depend on the standard library's distributions.
  SplitMix64 rng(seed);
  auto next_unit = [&rng] { return rng.uniform(); };
  double h = 0.0, a = 1.0, norm = 0.0;
  for (int k = 0; k < octaves; ++k) {
    // The first octave runs along direction_deg; later ones turn by up to +-40 degrees.
    const double turn = k == 0 ? 0.0 : (next_unit() - 0.5) * radians(80.0);
    const double phase = next_unit() * 2.0 * kPi;
    const double dir = radians(direction_deg) + turn;
    const double kx = std::cos(dir), ky = std::sin(dir);
    const double wavenumber = 2.0 * kPi * std::ldexp(1.0, k) / wavelength_m;
    const double arg = wavenumber * (kx * x + ky * y) + phase;
    h += a * std::sin(arg);
    const double slope = a * wavenumber * std::cos(arg);
    dhdx += slope * kx;
    dhdy += slope * ky;
    norm += a;
    a *= 0.5;
  }
  const double scale = amplitude_m / norm;
  dhdx *= scale;
  dhdy *= scale;
  return scale * h;
}

double LampDesc::falloff(double cos_theta) const {
  if (!spot) return 1.0;
  const double cos_inner = std::cos(radians(inner_deg));
  const double cos_outer = std::cos(radians(outer_deg));
  if (cos_theta >= cos_inner) return 1.0;
  if (cos_theta <= cos_outer) return 0.0;
  const double t = (cos_theta - cos_outer) / (cos_inner - cos_outer);
  return t * t * (3.0 - 2.0 * t);
}

double lamp_solid_angle(const LampDesc& lamp) {
  if (!lamp.spot) return 4.0 * kPi;
  // 2 pi integral falloff(theta) sin(theta) dtheta by the midpoint rule.
  const int n = 4000;
  const double outer = radians(lamp.outer_deg);
  double s = 0.0;
  for (int k = 0; k < n; ++k) {
    const double t = (k + 0.5) * outer / n;
    s += lamp.falloff(std::cos(t)) * std::sin(t);
  }
  return 2.0 * kPi * s * outer / n;
}

Eigen::Matrix3d world_from_vehicle(const VehicleDesc& v) {
  using Eigen::AngleAxisd;
  return (AngleAxisd(radians(v.yaw_deg), Vec3::UnitZ()) *
          AngleAxisd(radians(v.pitch_deg), Vec3::UnitY()) *
          AngleAxisd(radians(v.roll_deg), Vec3::UnitX()))
      .toRotationMatrix();
}

Vec3 world_position(const LampDesc& lamp, const VehicleDesc& vehicle) {
  if (lamp.mount == Mount::world) return lamp.position;
  return vehicle.position + world_from_vehicle(vehicle) * lamp.position;
}

std::string to_string(Quality q) {
  switch (q) {
    case Quality::fast: return "fast";
    case Quality::standard: return "default";
    case Quality::high: return "high";
  }
  return "?";
}

namespace {
std::string vec(const Vec3& v) {
  std::ostringstream os;
  os << '[' << v.x() << ", " << v.y() << ", " << v.z() << ']';
  return os.str();
}

const char* name(LateralBoundary b) { return b == LateralBoundary::open ? "open" : "periodic"; }
const char* name(TopBoundary b) { return b == TopBoundary::open ? "open" : "water_surface"; }
const char* name(BottomBoundary b) { return b == BottomBoundary::seabed ? "seabed" : "open"; }

std::string water_line(const optics::WaterDesc& w) {
  switch (w.kind) {
    case optics::WaterKind::preset: return "preset " + w.preset;
    case optics::WaterKind::bio_optical: {
      std::ostringstream os;
      os << "bio-optical: chlorophyll " << w.bio.chlorophyll_mg_m3 << " mg/m3, CDOM a440 "
         << w.bio.cdom_a440 << " 1/m (slope " << w.bio.cdom_slope << "), minerals "
         << w.bio.minerals_g_m3 << " g/m3";
      return os.str();
    }
    case optics::WaterKind::explicit_iop:
      return "explicit: a " + spectral::to_string(w.absorption, 4) + " 1/m, b " +
             spectral::to_string(w.scattering, 4) + " 1/m, phase " +
             optics::to_string(w.phase.kind);
  }
  return "?";
}
}  // namespace

std::string summary(const SceneDesc& s) {
  std::ostringstream os;
  os << "scene " << s.name << '\n';
  if (!s.description.empty()) os << "  " << s.description << '\n';
  const auto& wl = s.wavelengths;
  os << "  bands: " << wl.size() << " (" << wl[0] << " .. " << wl[wl.size() - 1] << " nm)\n";
  const Vec3 size = s.domain.size();
  os << "  domain: " << vec(s.domain.min) << " .. " << vec(s.domain.max) << " m (" << size.x()
     << " x " << size.y() << " x " << size.z() << "), lateral " << name(s.domain.lateral)
     << ", top " << name(s.domain.top) << ", bottom " << name(s.domain.bottom) << '\n';
  os << "  water: " << water_line(s.water) << '\n';
  for (const auto& l : s.layers)
    os << "    layer z " << l.z_min << " .. " << l.z_max << ": " << water_line(l.water) << '\n';
  if (s.plume)
    os << "    plume: " << s.plume->concentration_g_m3 << " g/m3 minerals around "
       << vec(s.plume->center) << ", radii " << vec(s.plume->radii) << '\n';
  if (s.seabed) {
    os << "  seabed: albedo " << (s.seabed->material.empty() ? "" : s.seabed->material + " ")
       << spectral::to_string(s.seabed->albedo, 3);
    if (s.seabed->heightfield)
      os << ", ripples " << s.seabed->heightfield->amplitude_m << " m / "
         << s.seabed->heightfield->wavelength_m << " m (seed " << s.seabed->heightfield->seed
         << ")";
    os << '\n';
  }
  for (const auto& o : s.objects) {
    os << "  object " << (o.name.empty() ? "" : o.name + " ");
    if (const auto* c = std::get_if<CableDesc>(&o.shape)) {
      os << "cable" << (c->id.empty() ? "" : " " + c->id) << ": " << c->points.size() << " points ("
         << (c->curve == CurveKind::polyline ? "polyline" : "catmull_rom") << "), radius "
         << c->radius_m << " m";
      if (c->burial_m > 0) os << ", buried " << c->burial_m << " m";
      if (!c->burial_profile.empty()) {
        double deepest = 0.0;
        for (const auto& b : c->burial_profile) deepest = std::max(deepest, b.depth_m);
        os << ", burial profile of " << c->burial_profile.size() << " points to " << deepest << " m deep";
      }
    } else if (const auto* b = std::get_if<BoxDesc>(&o.shape)) {
      os << "box " << vec(b->min) << " .. " << vec(b->max);
    } else if (const auto* r = std::get_if<RockDesc>(&o.shape)) {
      os << "rock at " << vec(r->center) << ", radius " << r->radius_m << " m";
    }
    os << '\n';
  }
  for (const auto& l : s.lights) {
    os << "  light " << (l.name.empty() ? "" : l.name + " ");
    if (const auto* p = std::get_if<LampDesc>(&l.light)) {
      os << (p->spot ? "spot" : "point") << " on the "
         << (p->mount == Mount::world ? "world" : "vehicle") << " at "
         << vec(world_position(*p, s.vehicle)) << ", " << p->spectrum.describe()
         << ", intensity in bands " << p->intensity_w_sr.sum() << " W/sr";
      if (p->spot) os << ", cone " << p->inner_deg << "/" << p->outer_deg << " deg";
    } else if (const auto* sun = std::get_if<SunDesc>(&l.light)) {
      os << "sun: zenith " << sun->zenith_deg << " deg, azimuth " << sun->azimuth_deg
         << " deg, irradiance in bands " << sun->irradiance_w_m2.sum() << " W/m2";
    } else if (const auto* sky = std::get_if<SkyDesc>(&l.light)) {
      os << "sky (" << (sky->model == SkyModel::uniform ? "uniform" : "cardioid")
         << "): zenith radiance in bands " << sky->zenith_radiance_w_m2_sr.sum() << " W/m2/sr";
    }
    os << '\n';
  }
  os << "  vehicle: at " << vec(s.vehicle.position) << ", yaw " << s.vehicle.yaw_deg
     << " pitch " << s.vehicle.pitch_deg << " roll " << s.vehicle.roll_deg << " deg\n";
  os << "  solver: quality " << to_string(s.solver.quality);
  if (s.solver.grid)
    os << ", grid " << (*s.solver.grid)[0] << "x" << (*s.solver.grid)[1] << "x"
       << (*s.solver.grid)[2];
  if (s.solver.sn_order) os << ", S" << *s.solver.sn_order;
  if (s.solver.polar) os << ", product " << *s.solver.polar << "x" << *s.solver.azimuthal;
  if (s.solver.sh_order) os << ", SH order " << *s.solver.sh_order;
  if (s.solver.tolerance) os << ", tolerance " << *s.solver.tolerance;
  if (s.solver.max_orders) os << ", max orders " << *s.solver.max_orders;
  if (s.solver.delta_m) os << ", delta-M " << (*s.solver.delta_m ? "on" : "off");
  if (s.solver.voxel_optical_depth) os << ", voxel optical depth " << *s.solver.voxel_optical_depth;
  if (s.solver.veil_cells) os << ", veil cells " << *s.solver.veil_cells;
  os << '\n';
  return os.str();
}

}  // namespace murk::scene
