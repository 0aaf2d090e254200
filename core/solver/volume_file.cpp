#include "murk/core/solver/volume_file.h"

#include <bit>
#include <cstring>
#include <filesystem>
#include <fstream>

#include "murk/core/base/durable_file.h"
#include "murk/core/base/hash.h"
#include "murk/core/scene/scene_archive.h"

namespace murk::solver {

namespace {
constexpr char kMagic[8] = {'M', 'U', 'R', 'K', 'V', 'O', 'L', '1'};

// Little-endian writer/reader of the payload (x86-64 and aarch64 are both LE;
// the static_assert keeps it honest).
static_assert(std::endian::native == std::endian::little, "volume files are little-endian");

class Writer {
 public:
  template <class T>
  void pod(const T& v) {
    const auto* p = reinterpret_cast<const char*>(&v);
    buf.insert(buf.end(), p, p + sizeof(T));
  }
  void str(const std::string& s) {
    pod<std::uint64_t>(s.size());
    buf.insert(buf.end(), s.begin(), s.end());
  }
  template <class T>
  void vec(const std::vector<T>& v) {
    pod<std::uint64_t>(v.size());
    if (v.empty()) return;
    const auto* p = reinterpret_cast<const char*>(v.data());
    buf.insert(buf.end(), p, p + v.size() * sizeof(T));
  }
  std::vector<char> buf;
};

class Reader {
 public:
  Reader(const char* data, std::size_t size) : p_(data), end_(data + size) {}
  template <class T>
  T pod() {
    need(sizeof(T));
    T v;
    std::memcpy(&v, p_, sizeof(T));
    p_ += sizeof(T);
    return v;
  }
  std::string str() {
    const auto n = pod<std::uint64_t>();
    need(n);
    std::string s(p_, p_ + n);
    p_ += n;
    return s;
  }
  template <class T>
  std::vector<T> vec() {
    const auto n = pod<std::uint64_t>();
    if (n > std::size_t(end_ - p_) / sizeof(T)) throw std::runtime_error("volume file: array runs past the end");
    std::vector<T> v(n);
    if (n > 0) std::memcpy(v.data(), p_, n * sizeof(T));
    p_ += n * sizeof(T);
    return v;
  }
  bool done() const { return p_ == end_; }

 private:
  void need(std::size_t n) const {
    if (std::size_t(end_ - p_) < n) throw std::runtime_error("volume file: truncated payload");
  }
  const char* p_;
  const char* end_;
};

void write_band_report(Writer& w, const BandReport& b) {
  w.pod(b.nm);
  w.pod<std::uint8_t>(b.skipped);
  w.str(b.method);
  w.pod<std::int32_t>(b.sweeps);
  w.vec(b.residuals);
  w.pod<std::uint8_t>(b.converged);
  for (double v : {b.seconds, b.sweep_seconds, b.emitted, b.absorbed_water, b.absorbed_surfaces, b.escaped, b.lost,
                   b.negative_source_fraction, b.max_albedo})
    w.pod(v);
}

BandReport read_band_report(Reader& r) {
  BandReport b;
  b.nm = r.pod<double>();
  b.skipped = r.pod<std::uint8_t>();
  b.method = r.str();
  b.sweeps = r.pod<std::int32_t>();
  b.residuals = r.vec<double>();
  b.converged = r.pod<std::uint8_t>();
  for (double* v : {&b.seconds, &b.sweep_seconds, &b.emitted, &b.absorbed_water, &b.absorbed_surfaces, &b.escaped, &b.lost,
                    &b.negative_source_fraction, &b.max_albedo})
    *v = r.pod<double>();
  return b;
}
}  // namespace

void write_volume(const SolvedVolume& v, const std::string& path) {
  Writer w;
  w.str(scene::encode_scene(v.scene));
  const Grid& g = v.grid;
  for (int n : {g.nx, g.ny, g.nz}) w.pod<std::int32_t>(n);
  for (int a = 0; a < 3; ++a) w.pod(g.origin[a]);
  for (int a = 0; a < 3; ++a) w.pod(g.voxel[a]);
  w.str(v.quadrature);
  w.pod<std::int32_t>(v.sh_order);
  w.pod<std::uint8_t>(v.vehicle_split);
  w.pod<std::uint8_t>(v.world_split);
  w.pod<std::uint8_t>(v.sun_split);
  w.pod<std::int32_t>(v.veil_cells);
  w.pod<std::int32_t>(static_cast<std::int32_t>(v.bands.size()));
  for (const auto& b : v.bands) {
    const BandMedium& m = b.medium;
    w.pod(m.nm);
    w.pod<std::int32_t>(m.sh_order);
    w.pod<std::int32_t>(m.stride);
    for (const auto* a : {&m.sigma_a, &m.sigma_s, &m.sigma_t, &m.trunc_f, &m.sigma_s_unscaled}) w.vec(*a);
    w.pod<std::int64_t>(m.chi.rows());
    w.pod<std::int64_t>(m.chi.cols());
    w.vec(std::vector<double>(m.chi.data(), m.chi.data() + m.chi.size()));
    w.pod<std::uint8_t>(b.skipped);
    w.vec(b.source);
    w.vec(b.vehicle_source);
    w.vec(b.seabed_direct);
    w.vec(b.seabed_diffuse);
    w.vec(b.seabed_diffuse_vehicle);
    w.vec(b.seabed_first);
    w.vec(b.seabed_first_vehicle);
    w.vec(b.seabed_albedo);
  }
  // The report.
  const SolveReport& r = v.report;
  const SolverSettings& s = r.settings;
  for (int n : s.grid) w.pod<std::int32_t>(n);
  for (int n : {static_cast<int>(s.quadrature), s.sn_order, s.polar, s.azimuthal, s.sh_order, s.max_orders,
                static_cast<int>(s.delta_m), static_cast<int>(s.acceleration), s.rays_per_patch,
                static_cast<int>(s.split_vehicle_lamps), static_cast<int>(s.split_world_lamps),
                static_cast<int>(s.split_sun), s.veil_cells})
    w.pod<std::int32_t>(n);
  w.pod(s.tolerance);
  w.str(r.quadrature);
  w.pod<std::uint64_t>(r.voxels);
  w.pod<std::uint64_t>(r.ordinates);
  w.pod<std::uint64_t>(r.decisions.size());
  for (const auto& d : r.decisions) {
    w.str(d.what);
    w.str(d.reason);
    w.str(d.effect);
  }
  w.pod<std::uint64_t>(r.bands.size());
  for (const auto& b : r.bands) write_band_report(w, b);
  w.pod(r.seconds);
  w.pod(r.media_seconds);
  w.pod(r.direct_seconds);
  w.pod<std::uint64_t>(r.memory_bytes);

  const std::uint64_t checksum = base::fnv1a64(w.buf.data(), w.buf.size());
  const std::uint32_t version = kVolumeFormatVersion;
  const std::uint64_t size = w.buf.size();
  auto bytes = [](const auto& x) { return std::string_view(reinterpret_cast<const char*>(&x), sizeof x); };
  const std::string_view parts[] = {std::string_view(kMagic, sizeof kMagic), bytes(version), bytes(size),
                                    std::string_view(w.buf.data(), w.buf.size()), bytes(checksum)};
  base::write_file_durably(path, parts);
}

SolvedVolume read_volume(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(path + ": cannot open the volume file");
  char magic[8];
  std::uint32_t version = 0;
  std::uint64_t size = 0;
  in.read(magic, 8);
  in.read(reinterpret_cast<char*>(&version), sizeof version);
  in.read(reinterpret_cast<char*>(&size), sizeof size);
  if (!in || std::memcmp(magic, kMagic, 8) != 0) throw std::runtime_error(path + ": not a murk volume file");
  if (version != kVolumeFormatVersion)
    throw std::runtime_error(path + ": volume format version " + std::to_string(version) + ", this murk reads " +
                             std::to_string(kVolumeFormatVersion) + " (solve the scene again with this murk)");
  const auto file_size = std::filesystem::file_size(path);
  if (size > file_size) throw std::runtime_error(path + ": truncated volume file");
  std::vector<char> buf(size);
  std::uint64_t checksum = 0;
  in.read(buf.data(), static_cast<std::streamsize>(size));
  in.read(reinterpret_cast<char*>(&checksum), sizeof checksum);
  if (!in) throw std::runtime_error(path + ": truncated volume file");
  if (base::fnv1a64(buf.data(), buf.size()) != checksum) throw std::runtime_error(path + ": checksum mismatch (corrupt file)");

  Reader r(buf.data(), buf.size());
  SolvedVolume v;
  try {
    v.scene = scene::decode_scene(r.str());
  } catch (const std::runtime_error& e) {
    throw std::runtime_error(path + ": " + e.what());
  }
  Grid& g = v.grid;
  g.nx = r.pod<std::int32_t>();
  g.ny = r.pod<std::int32_t>();
  g.nz = r.pod<std::int32_t>();
  for (int a = 0; a < 3; ++a) g.origin[a] = r.pod<double>();
  for (int a = 0; a < 3; ++a) g.voxel[a] = r.pod<double>();
  v.quadrature = r.str();
  v.sh_order = r.pod<std::int32_t>();
  v.vehicle_split = r.pod<std::uint8_t>() != 0;
  v.world_split = r.pod<std::uint8_t>() != 0;
  v.sun_split = r.pod<std::uint8_t>() != 0;
  v.veil_cells = r.pod<std::int32_t>();
  if (v.veil_cells < 0 || v.veil_cells > 64) throw std::runtime_error(path + ": veil cells out of range");
  const int nb = r.pod<std::int32_t>();
  for (int k = 0; k < nb; ++k) {
    SolvedBand b;
    BandMedium& m = b.medium;
    m.nm = r.pod<double>();
    m.sh_order = r.pod<std::int32_t>();
    m.stride = r.pod<std::int32_t>();
    for (auto* a : {&m.sigma_a, &m.sigma_s, &m.sigma_t, &m.trunc_f, &m.sigma_s_unscaled}) *a = r.vec<double>();
    const auto rows = r.pod<std::int64_t>(), cols = r.pod<std::int64_t>();
    const auto chi = r.vec<double>();
    if (rows < 0 || cols < 0 || std::size_t(rows * cols) != chi.size())
      throw std::runtime_error(path + ": inconsistent phase moments");
    m.chi = Eigen::Map<const Eigen::MatrixXd>(chi.data(), rows, cols);
    b.skipped = r.pod<std::uint8_t>();
    b.source = r.vec<float>();
    b.vehicle_source = r.vec<float>();
    b.seabed_direct = r.vec<double>();
    b.seabed_diffuse = r.vec<double>();
    b.seabed_diffuse_vehicle = r.vec<double>();
    b.seabed_first = r.vec<double>();
    b.seabed_first_vehicle = r.vec<double>();
    b.seabed_albedo = r.vec<double>();
    v.bands.push_back(std::move(b));
  }
  SolveReport& rep = v.report;
  SolverSettings& s = rep.settings;
  for (int& n : s.grid) n = r.pod<std::int32_t>();
  s.quadrature = static_cast<scene::QuadratureKind>(r.pod<std::int32_t>());
  s.sn_order = r.pod<std::int32_t>();
  s.polar = r.pod<std::int32_t>();
  s.azimuthal = r.pod<std::int32_t>();
  s.sh_order = r.pod<std::int32_t>();
  s.max_orders = r.pod<std::int32_t>();
  s.delta_m = r.pod<std::int32_t>() != 0;
  s.acceleration = static_cast<Acceleration>(r.pod<std::int32_t>());
  s.rays_per_patch = r.pod<std::int32_t>();
  s.split_vehicle_lamps = r.pod<std::int32_t>() != 0;
  s.split_world_lamps = r.pod<std::int32_t>() != 0;
  s.split_sun = r.pod<std::int32_t>() != 0;
  s.veil_cells = r.pod<std::int32_t>();
  s.tolerance = r.pod<double>();
  rep.quadrature = r.str();
  rep.voxels = r.pod<std::uint64_t>();
  rep.ordinates = r.pod<std::uint64_t>();
  const auto nd = r.pod<std::uint64_t>();
  for (std::uint64_t i = 0; i < nd; ++i) {
    Decision d;
    d.what = r.str();
    d.reason = r.str();
    d.effect = r.str();
    rep.decisions.push_back(d);
  }
  const auto nbr = r.pod<std::uint64_t>();
  for (std::uint64_t i = 0; i < nbr; ++i) rep.bands.push_back(read_band_report(r));
  rep.seconds = r.pod<double>();
  rep.media_seconds = r.pod<double>();
  rep.direct_seconds = r.pod<double>();
  rep.memory_bytes = r.pod<std::uint64_t>();
  if (!r.done()) throw std::runtime_error(path + ": trailing data in the payload");
  // Consistency of what the renderer will index.
  const std::size_t ncoef = std::size_t(v.sh_order + 1) * (v.sh_order + 1);
  for (const auto& b : v.bands) {
    if (b.skipped) continue;
    // A split volume may have no light that stays put (an empty source).
    if (b.source.size() != ncoef * g.count() && !(v.vehicle_split && b.source.empty()))
      throw std::runtime_error(path + ": source array does not match the grid");
    if (b.vehicle_source.size() != (v.vehicle_split ? ncoef * g.count() : 0))
      throw std::runtime_error(path + ": vehicle source array does not match the grid");
    if (b.seabed_diffuse_vehicle.size() != (v.vehicle_split ? b.seabed_diffuse.size() : 0))
      throw std::runtime_error(path + ": vehicle seabed irradiance does not match the grid");
    if (!b.seabed_first.empty() && (b.seabed_first.size() != b.seabed_diffuse.size() ||
                                    b.seabed_first_vehicle.size() != b.seabed_diffuse_vehicle.size()))
      throw std::runtime_error(path + ": the lamps' seabed irradiance does not match the grid");
  }
  return v;
}

}  // namespace murk::solver
