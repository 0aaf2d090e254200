#include "murk/core/scene/quality.h"

namespace murk::scene {

const QualityPreset& quality_preset(Quality quality) {
  static const QualityPreset fast{16, 0.5, 3e4, 4, 3, 2.0, 4, 3, 1e-3, 500, 20, 4, false, 0.15};
  static const QualityPreset standard{24, 0.25, 2.5e5, 8, 3, 2.0, 8, 3, 1e-4, 1000, 80, 1, true, 0.05};
  static const QualityPreset high{64, 0.1, 2e6, 8, 3, 0.9, 16, 7, 1e-5, 2000, 160, 1, true, 0.02};
  switch (quality) {
    case Quality::fast: return fast;
    case Quality::high: return high;
    case Quality::standard: break;
  }
  return standard;
}

}  // namespace murk::scene
