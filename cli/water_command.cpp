#include <cstdio>
#include <filesystem>
#include <iostream>

#include "murk/cli/commands.h"
#include "murk/core/optics/jerlov.h"
#include "murk/core/optics/water_iop.h"
#include "murk/core/scene/scene_loader.h"

namespace murk::cli {

namespace {

const char* kPetzoldPhaseSource = "Petzold's average-particle phase function (Mobley 1994, Table 3.10)";

// Where each column comes from, for a preset (or nullptr: a scene's own water).
void print_sources(const optics::WaterPreset* p) {
  if (!p) return;
  if (p->iops) {
    std::printf("a, b: %s (total, pure water included); linear between its wavelengths\n", p->iops->citation.c_str());
    std::printf("b_b/b: b's water term (%.5g (400/l)^%.4g 1/m, the source's own) scatters like pure water\n"
                "       (Morel 1974, b_b/b = 0.5), the rest with %s\n",
                p->iops->b_water_400, p->iops->b_water_exponent, kPetzoldPhaseSource);
  } else {
    std::printf("a, b: murk's bio-optical model (bio_optical.h), constituents from %s\n", p->source.c_str());
    std::printf("b_b/b: pure water (Morel 1974) and particles with %s\n", kPetzoldPhaseSource);
  }
}

void print_table(const optics::WaterIop& w, const optics::WaterPreset* p) {
  std::printf("%s\n", w.description.c_str());
  print_sources(p);
  std::printf("%8s %10s %10s %10s %8s %10s  %s\n", "nm", "a 1/m", "b 1/m", "c 1/m", "albedo", "b_b/b",
              p && p->iops ? "where a and b differ from the table" : "");
  const auto albedo = w.albedo();
  const auto bbf = w.backscatter_fraction();
  for (int i = 0; i < w.wavelengths.size(); ++i) {
    const double a = w.sigma_a[i], b = w.sigma_s[i];
    std::printf("%8.1f %10.5f %10.5f %10.5f %8.4f %10.5f", w.wavelengths[i], a, b, a + b, albedo[i], bbf[i]);
    if (p && p->iops) {
      const std::string na = optics::absorption_at(*p->iops, w.wavelengths[i]).note;
      const std::string nb = optics::scattering_at(*p->iops, w.wavelengths[i]).note;
      if (!na.empty()) std::printf("  a: %s;", na.c_str());
      if (!nb.empty()) std::printf("  b: %s", nb.c_str());
    }
    std::printf("\n");
  }
  if (p && !p->type.empty())
    std::printf("K_d of this water under the sun, against Solonenko & Mobley's HydroLight and Jerlov's: docs/water.md\n");
}

void print_list() {
  for (const auto& p : optics::water_presets()) std::cout << p.name << "  " << p.source << '\n';
  std::cout << "\nsources:\n"
               "  Solonenko, M. G. & Mobley, C. D. (2015). Inherent optical properties of Jerlov water types.\n"
               "    Appl. Opt. 54(17), 5392-5401, doi:10.1364/AO.54.005392\n"
               "  Williamson, C. A. & Hollins, R. C. (2022). Measured inherent optical properties of Jerlov\n"
               "    water types. Appl. Opt. 61, 9951-9961, doi:10.1364/AO.470464\n"
               "  Petzold, T. J. (1972). Volume scattering functions for selected ocean waters.\n"
               "    SIO Ref. 72-78, Scripps Institution of Oceanography\n"
               "  Jerlov, N. G. (1976). Marine Optics, 2nd ed., Table XXVII (the types' K_d)\n"
               "  transcriptions of the first two: github.com/tishibashi-cpu/jerlov (Apache-2.0; Dstl data\n"
               "    Crown copyright 2022, Open Government Licence v3.0)\n"
               "  bio-optical constituents (bio_optical: in a scene): core/optics/bio_optical.h\n";
}

}  // namespace

int water_command(const Args& args) {
  if (args.size() != 1) {
    std::cerr << "usage: murk water NAME|SCENE   (murk water --list for the presets and their sources)\n";
    return 2;
  }
  const std::string& what = args[0];
  if (what == "--list") {
    print_list();
    return 0;
  }
  if (const optics::WaterPreset* p = optics::find_water_preset(what)) {
    optics::WaterDesc d;
    d.kind = optics::WaterKind::preset;
    d.preset = what;
    print_table(optics::make_water_iop(d, spectral::Wavelengths::default_bands()), p);
    return 0;
  }
  if (!std::filesystem::exists(what)) {
    std::cerr << "murk water: '" << what
              << "' is neither a water preset nor a scene file (murk water --list)\n";
    return 2;
  }
  try {
    const scene::SceneDesc s = scene::load_scene_file(what);
    print_table(optics::make_water_iop(s.water, s.wavelengths),
                s.water.kind == optics::WaterKind::preset ? optics::find_water_preset(s.water.preset) : nullptr);
  } catch (const scene::SceneError& e) {
    std::cerr << e.report();
    return 1;
  }
  return 0;
}

}  // namespace murk::cli
