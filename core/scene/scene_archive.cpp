#include "murk/core/scene/scene_archive.h"

#include <cstring>
#include <stdexcept>
#include <type_traits>

#include "murk/core/optics/pure_water.h"

namespace murk::scene {

namespace {

template <class T>
concept Described = requires(T& t, int& a) { T::fields(a, t); };

template <class T>
concept Enum = std::is_enum_v<T>;

template <class T>
concept Arithmetic = std::is_arithmetic_v<T>;

// Appends every field in order: numbers as their bytes (x86-64, little-endian),
// strings and lists with a count first, an optional with a flag, a variant
// with its index.
class Writer {
 public:
  std::string out;

  template <class... T>
  void operator()(const T&... x) {
    (item(x), ...);
  }

 private:
  void bytes(const void* p, std::size_t n) { out.append(static_cast<const char*>(p), n); }
  void count(std::size_t n) {
    const auto c = static_cast<std::uint32_t>(n);
    bytes(&c, sizeof c);
  }
  template <Arithmetic T>
  void item(const T& x) {
    bytes(&x, sizeof x);
  }
  template <Enum T>
  void item(const T& x) {
    item(static_cast<std::int32_t>(x));
  }
  void item(const std::string& s) {
    count(s.size());
    bytes(s.data(), s.size());
  }
  template <int N>
  void item(const Eigen::Matrix<double, N, 1>& v) {
    for (int i = 0; i < N; ++i) item(v[i]);
  }
  template <class T, std::size_t N>
  void item(const std::array<T, N>& a) {
    for (const auto& x : a) item(x);
  }
  template <class T>
  void item(const std::vector<T>& v) {
    count(v.size());
    for (const auto& x : v) item(x);
  }
  template <class T>
  void item(const std::optional<T>& o) {
    item(o.has_value());
    if (o) item(*o);
  }
  template <class... T>
  void item(const std::variant<T...>& v) {
    item(static_cast<std::uint8_t>(v.index()));
    std::visit([&](const auto& x) { item(x); }, v);
  }
  void item(const BandVector& b) { item(b.to_vector()); }
  void item(const Wavelengths& w) { item(w.centres()); }
  void item(const spectral::SpectralTable& t) { (*this)(t.nm, t.value); }
  void item(const spectral::EmissionSpectrum& e) {
    item(e.kind());
    if (e.kind() == spectral::EmissionKind::blackbody) item(e.temperature());
    if (e.kind() == spectral::EmissionKind::table) (*this)(e.rows(), e.name());
  }
  template <Described T>
  void item(const T& x) {
    T::fields(*this, x);
  }
};

// Reads what Writer wrote, checking every count against what is left.
class Reader {
 public:
  explicit Reader(std::string_view in) : in_(in) {}
  bool done() const { return pos_ == in_.size(); }

  template <class... T>
  void operator()(T&... x) {
    (item(x), ...);
  }

 private:
  void bytes(void* p, std::size_t n) {
    if (n > in_.size() - pos_) throw std::runtime_error("scene archive: truncated");
    std::memcpy(p, in_.data() + pos_, n);
    pos_ += n;
  }
  std::size_t count(std::size_t element_bytes) {
    std::uint32_t c = 0;
    bytes(&c, sizeof c);
    if (std::size_t(c) * element_bytes > in_.size() - pos_) throw std::runtime_error("scene archive: bad count");
    return c;
  }
  template <Arithmetic T>
  void item(T& x) {
    bytes(&x, sizeof x);
  }
  // A byte other than 0 or 1 is not a bool (copying it into one would be undefined).
  void item(bool& x) {
    std::uint8_t b = 0;
    bytes(&b, 1);
    if (b > 1) throw std::runtime_error("scene archive: bad bool");
    x = b == 1;
  }
  template <Enum T>
  void item(T& x) {
    std::int32_t v = 0;
    item(v);
    x = static_cast<T>(v);
  }
  void item(std::string& s) {
    s.resize(count(1));
    bytes(s.data(), s.size());
  }
  template <int N>
  void item(Eigen::Matrix<double, N, 1>& v) {
    for (int i = 0; i < N; ++i) item(v[i]);
  }
  template <class T, std::size_t N>
  void item(std::array<T, N>& a) {
    for (auto& x : a) item(x);
  }
  template <class T>
  void item(std::vector<T>& v) {
    v.resize(count(1));
    for (auto& x : v) item(x);
  }
  template <class T>
  void item(std::optional<T>& o) {
    bool has = false;
    item(has);
    o.reset();
    if (has) item(o.emplace());
  }
  template <class... T>
  void item(std::variant<T...>& v) {
    std::uint8_t index = 0;
    item(index);
    if (index >= sizeof...(T)) throw std::runtime_error("scene archive: bad variant");
    emplace<0, T...>(v, index);
    std::visit([&](auto& x) { item(x); }, v);
  }
  template <std::size_t I, class First, class... Rest, class V>
  void emplace(V& v, std::size_t index) {
    if (index == I) v.template emplace<I>();
    else if constexpr (sizeof...(Rest) > 0) emplace<I + 1, Rest...>(v, index);
  }
  void item(BandVector& b) {
    std::vector<double> v;
    item(v);
    if (v.size() > std::size_t(spectral::kMaxBands)) throw std::runtime_error("scene archive: too many bands");
    b = BandVector::from(v);
  }
  void item(Wavelengths& w) {
    std::vector<double> c;
    item(c);
    // The loader's bounds: pure water's absorption is tabulated only there.
    for (double nm : c)
      if (!(nm >= optics::kPureWaterMinNm && nm <= optics::kPureWaterMaxNm))
        throw std::runtime_error("scene archive: band outside the water's tables");
    w = Wavelengths(c);
  }
  void item(spectral::SpectralTable& t) { (*this)(t.nm, t.value); }
  void item(spectral::EmissionSpectrum& e) {
    spectral::EmissionKind kind{};
    item(kind);
    switch (kind) {
      case spectral::EmissionKind::blackbody: {
        double kelvin = 0.0;
        item(kelvin);
        e = spectral::EmissionSpectrum::blackbody(kelvin);
        return;
      }
      case spectral::EmissionKind::white_led: e = spectral::EmissionSpectrum::white_led(); return;
      case spectral::EmissionKind::sun_surface: e = spectral::EmissionSpectrum::sun_surface(); return;
      case spectral::EmissionKind::table: {
        spectral::SpectralTable t;
        std::string name;
        (*this)(t, name);
        e = spectral::EmissionSpectrum::table(std::move(t), std::move(name));
        return;
      }
    }
    throw std::runtime_error("scene archive: bad emission spectrum");
  }
  template <Described T>
  void item(T& x) {
    T::fields(*this, x);
  }

  std::string_view in_;
  std::size_t pos_ = 0;
};

constexpr char kMagic[8] = {'M', 'U', 'R', 'K', 'S', 'C', 'N', '1'};

}  // namespace

std::string encode_scene(const SceneDesc& scene) {
  Writer w;
  w.out.append(kMagic, sizeof kMagic);
  w(kSceneArchiveVersion, scene);
  return std::move(w.out);
}

SceneDesc decode_scene(std::string_view bytes) {
  if (bytes.size() < sizeof kMagic || std::memcmp(bytes.data(), kMagic, sizeof kMagic) != 0)
    throw std::runtime_error("scene archive: not an encoded scene");
  Reader r(bytes.substr(sizeof kMagic));
  std::uint32_t version = 0;
  r(version);
  if (version != kSceneArchiveVersion)
    throw std::runtime_error("scene archive: version " + std::to_string(version) + ", this murk reads " +
                             std::to_string(kSceneArchiveVersion));
  SceneDesc s;
  try {
    r(s);
  } catch (const std::logic_error& e) {  // a value a struct's constructor refuses
    throw std::runtime_error(std::string("scene archive: ") + e.what());
  }
  if (!r.done()) throw std::runtime_error("scene archive: trailing bytes");
  return s;
}

}  // namespace murk::scene
