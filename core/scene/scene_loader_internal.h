// The scene reader's internals, shared by the files that read each part of a
// scene (scene_loader.cpp, water_loader.cpp, object_loader.cpp,
// light_loader.cpp, solver_loader.cpp): one Loader per load, holding the bands
// and the error list.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <optional>
#include <string>
#include <vector>

#include "murk/core/optics/pure_water.h"
#include "murk/core/scene/map_reader.h"
#include "murk/core/scene/scene_loader.h"

namespace murk::scene::detail {

using optics::PhaseDesc;
using optics::PhaseKind;
using optics::WaterDesc;
using optics::WaterKind;

constexpr double kPi = std::numbers::pi;

inline Vec3 to_vec(const std::array<double, 3>& a) { return {a[0], a[1], a[2]}; }

inline std::string fmt_vec(const Vec3& v) {
  return "[" + format_number(v.x()) + ", " + format_number(v.y()) + ", " + format_number(v.z()) +
         "]";
}

// Bounds on the physical magnitudes a scene may state (docs/scene-format.md,
// Bounds): far beyond any water, light or survey murk is for, and close
// enough that no accepted scene overflows a solve (a 1e308 m domain or a
// 1e308 W lamp passed before and solved to NaN).
constexpr Range kSize = Range::open_closed(0.0, 1e4);             // m: domain sides, radii, ripple wavelengths
constexpr Range kCoordinate = Range::closed(-1e6, 1e6);           // m: the domain's origin and corners
constexpr Range kCoefficient = Range::closed(0.0, 1e4);           // 1/m: absorption, scattering
constexpr Range kLampPower = Range::closed(0.0, 1e6);             // W, or W/sr
constexpr Range kSpectralIrradiance = Range::closed(0.0, 1e3);    // W m^-2 nm^-1 (the sun peaks near 2)
constexpr Range kSpectralRadiance = Range::closed(0.0, 1e3);      // W m^-2 sr^-1 nm^-1
constexpr Range kConcentration = Range::closed(0.0, 1e5);         // mg/m^3 chlorophyll, g/m^3 minerals
constexpr Range kCdomAbsorption = Range::closed(0.0, 1e3);        // 1/m at 440 nm
constexpr Range kUnit = Range::closed(0.0, 1.0);                  // albedos
// nm: band centres, where pure water's absorption is tabulated.
constexpr Range kBandRange = Range::closed(optics::kPureWaterMinNm, optics::kPureWaterMaxNm);
constexpr std::size_t kMaxCables = 255;  // ground truth labels cables 1..255 in an 8-bit image

// Everything one load needs: the bands and the error list.
class Loader {
 public:
  explicit Loader(Diagnostics& d) : d_(d) {}

  SceneDesc load(const Node& root);

 private:
  void spectrum(MapReader& top, SceneDesc& s);
  void set_wavelengths(const std::vector<double>& centres, const std::string& path, SceneDesc& s);
  void domain(MapReader& top, SceneDesc& s);
  std::optional<WaterDesc> water(const Node& n, const std::string& path);
  std::optional<PhaseDesc> phase(const Node& n, const std::string& path);
  void layers(MapReader& w, SceneDesc& s);
  void plume(MapReader& w, SceneDesc& s);
  void seabed(MapReader& top, SceneDesc& s);
  void objects(MapReader& top, SceneDesc& s);
  void lights(MapReader& top, SceneDesc& s);
  std::optional<LampDesc> lamp(MapReader& m, bool spot, const SceneDesc& s);
  bool lamp_cone(MapReader& m, LampDesc& lamp);
  bool lamp_power(MapReader& m, LampDesc& lamp, bool valid);
  std::optional<SunDesc> sun(MapReader& m);
  std::optional<SkyDesc> sky(MapReader& m);
  void vehicle(MapReader& top, SceneDesc& s);
  void solver(MapReader& top, SceneDesc& s);

  // A spectral value: number, per-band list, [[nm, value], ...] table, or (with
  // `named`) one of those names, which the caller resolves (nullopt, no error).
  std::optional<BandVector> band_values(const Node& n, const std::string& path,
                                        const Range& bounds,
                                        const std::vector<std::string>* named = nullptr);
  std::optional<spectral::SpectralTable> table(const Node& n, const std::string& path,
                                               bool must_cover_bands);
  std::optional<BandVector> albedo(MapReader& m, const std::string& key, bool required);
  std::optional<spectral::EmissionSpectrum> emission(const Node& n, const std::string& path);
  std::optional<Vec3> point(MapReader& m, const std::string& key, bool required);
  void inside_domain(const Vec3& p, const std::string& path, int line, const SceneDesc& s);

  Diagnostics& d_;
  Wavelengths wl_ = Wavelengths::default_bands();
  bool domain_ok_ = false;
};

}  // namespace murk::scene::detail
