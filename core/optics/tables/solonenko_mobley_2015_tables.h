// Solonenko & Mobley (2015): inherent optical properties (a, b) of the ten
// Jerlov water types and three K_d columns, for murk.
//
// Restored from murk's own earlier transcription (git c8aec58,
// core/optics/tables/jerlov_iop_tables.h, Part 1), split by source.  The
// other parts are williamson_hollins_2022_tables.h (measured a, b) and
// jerlov_1968_tables.h (Jerlov's first-edition K_d).
//
// Conventions
//   * Units: a, b, K_d in 1/m; wavelengths in nm.
//   * a and b are TOTAL coefficients: pure water is included (the paper's a
//     is pure water plus its model's constituents; its b, Eq. (8) below, has
//     the water term Bw (400/l)^Ew).  Type I at 600 nm has a = 0.228 against
//     Pope & Fry's pure water 0.2224, and b at 400 nm 0.0062 against the
//     water term 0.00583.  Do not add pure water to them.
//   * Every per-type array is aligned index-for-index with
//     kSM2015WavelengthsNm; per-type pointer tables follow kJerlovIopTypeNames.
//   * kJerlovIopMissing (a quiet NaN) marks a cell with no usable published
//     value (the printed value is known to be wrong and cannot be recovered).
//     Test with std::isnan.
//   * Values are copied as printed.  Nothing here was fitted or smoothed by
//     murk.  The only non-printed numbers are the seven reconstructed b values
//     (3C 675/700 nm, 5C 600-700 nm), which follow from the paper's own
//     Eq. (8); they are flagged where they occur.
//
// Transcription route: all numbers were read from the public repository
// github.com/tishibashi-cpu/jerlov (Apache License 2.0, Copyright 2026
// T. Ishibashi), whose DATA.md records the provenance and the known defects
// of every table.  The Williamson & Hollins substitutes at the end reached
// that repository through the Dstl figshare dataset
// doi:10.6084/m9.figshare.20290782 (Version 3), (c) Crown copyright 2022,
// Dstl, Open Government Licence v3.0 ("Contains public sector information
// licensed under the Open Government Licence v3.0.").
// Spot-checked again when restored (issue 17) against
// uwlight/data/solonenko2015_iop.csv of that repository: every column of
// type I at all 17 wavelengths, and a, b, K_d^H of IB, II, III, 1C, 3C, 5C,
// 7C, 9C at 400-700 nm where read (about 150 cells), all equal; the missing
// and reconstructed cells carry the same status there.
#pragma once

#include <limits>

#include "pure_water_tables.h"

namespace murk::optics::tables {

// Sentinel for "no usable published value" (see Conventions above).
inline constexpr double kJerlovIopMissing = std::numeric_limits<double>::quiet_NaN();

// Type order used by every ten-entry pointer table in this file.
inline constexpr const char* kJerlovIopTypeNames[10] = {
    "I", "IA", "IB", "II", "III", "1C", "3C", "5C", "7C", "9C",
};

// ===========================================================================
// Solonenko & Mobley (2015): a, b and three K_d columns, 10 types.
// ===========================================================================
//
// Source: M. G. Solonenko and C. D. Mobley, "Inherent optical properties of
//   Jerlov water types," Applied Optics 54(17), 5392-5401 (2015),
//   doi:10.1364/AO.54.005392.  Per-type values: Tables 4-8, two types per
//   table, columns K_d0, K_d, K_d^H, a, b.  (DATA.md places 3C and 5C in
//   Table 7; that I/IA, IB/II, III/1C, 7C/9C sit in Tables 4, 5, 6, 8 is
//   inferred from that ordering, not seen.)  Model parameters: Table 3.
// Where read: tishibashi-cpu/jerlov, uwlight/data/solonenko2015_iop.csv
//   (commit 17bbc640142ab55cde940fea4e8b206fc370cb18), checked against the
//   literal table in tools/build_jerlov1976_and_solonenko2015.py (two stored
//   versions, same numbers).  The repository states that 815 of the 850
//   cells of Tables 4-8 equal the paper and that the other 35 are the
//   duplicated rows corrected below.  Licence of the transcription:
//   Apache-2.0 (see file header).
// What the three K_d columns are (paper Sec. 4 / App. A, via DATA.md s. 19):
//   K_d0  Jerlov's reference K_d that the paper fitted: the 1st-edition
//         table, Jerlov (1968) Table XX.  From 375 nm up every K_d0 cell is
//         within 0.6 % of -ln(T) of that table (jerlov_1968_tables.h); at 350 nm 1C, 3C,
//         5C, 9C are 2.4-6.7 % higher, and the coastal 300/310 nm values are
//         S&M's own extrapolation (parenthesised in the paper).  NOT 1976.
//   K_d   the paper's analytic K_d (Eq. (3) in the repository's build script;
//         DATA.md s. 19 calls it Eq. (4)) from the retrieved a and b, with
//         mu_w = 0.98 (oceanic; sun 15 deg from zenith) or 0.85 (coastal;
//         45 deg) and the Table 3 eta.
//   K_d^H HydroLight's K_d for the retrieved a and b: Petzold average-
//         particle phase function, clear sky, infinitely deep water, no
//         inelastic scattering, run to 10 scattering lengths (6 for III).
//         This is the column for a radiative-transfer closure test.
// How a and b were obtained: by fitting a bio-optical model (pure water plus
//   terms set by the Table 3 parameters; b from the two-component Haltrin
//   model, Eq. (8)) so that its K_d matches Jerlov's K_d0.  They are model
//   retrievals from K_d, not measurements.
// Wavelength grid [nm]:
inline constexpr double kSM2015WavelengthsNm[] = {
    300.0, 310.0, 350.0, 375.0, 400.0, 425.0, 450.0, 475.0, 500.0,
    525.0, 550.0, 575.0, 600.0, 625.0, 650.0, 675.0, 700.0,
};
static_assert(sizeof(kSM2015WavelengthsNm) / sizeof(double) == 17);

// --- Phase function used for K_d^H ---
// Solonenko & Mobley ran HydroLight with Petzold's "average particle" phase
// function (the average of three San Diego Harbor VSFs; tabulated in murk as
// kPetzoldAverageParticlePhaseFunction in petzold_tables.h).  It is NOT a
// Fournier-Forand phase function.  Its backscatter fraction is ~0.0183
// (Mobley et al. 2002, as quoted in tishibashi-cpu/jerlov) and its mean
// cosine 0.924 (S&M 2015, p. 5394, as quoted in that repository's
// tools/sm_closure.py).  Whether S&M applied it to the total b or only to
// b - b_w (with a separate pure-water phase function) is not stated in the
// material read; the repository treats it as an open factor.
inline constexpr double kSM2015ParticleBackscatterRatio = 0.0183;  // b_bp/b_p
inline constexpr double kSM2015ParticleMeanCosine = 0.924;

// --- Scattering model, S&M Eq. (8) (after Haltrin 1999, Appl. Opt. 38, 6826):
//   b(l) = Bw (400/l)^Ew + Cs * Ks (400/l)^Es + Cl * Kl (400/l)^El
// with Cs, Cl the small/large-particle concentrations [g/m^3] of Table 3
// (printed there as "Bs", "Bl"; Haltrin uses Bs, Bl for backscattering
// probabilities instead).  ERRATUM carried on purpose: S&M print and compute
// with Ks = 1.513, whereas Haltrin's Eq. (6) has 1.151302.  Only 1.513
// reproduces the published b column (within 1.05 % for IB, II, III, 3C-9C;
// a uniform -2.2 % for 1C); 1.151302 misses it by 14-25 %.  Use 1.513 to reproduce
// the tables, 1.151302 for Haltrin's model proper; never mix them.
inline constexpr double kSM2015Eq8WaterCoeff = 0.00583;       // Bw [1/m]
inline constexpr double kSM2015Eq8WaterExponent = 4.322;      // Ew
inline constexpr double kSM2015Eq8SmallCoeff = 1.513;         // Ks [m^2/g], as printed
inline constexpr double kSM2015Eq8SmallExponent = 1.7;        // Es
inline constexpr double kSM2015Eq8LargeCoeff = 0.3411;        // Kl [m^2/g]
inline constexpr double kSM2015Eq8LargeExponent = 0.3;        // El
inline constexpr double kHaltrin1999SmallCoeff = 1.151302;    // for comparison only

// --- S&M Table 3, one row per type (order of kJerlovIopTypeNames) ---
//   chl    chlorophyll concentration [mg/m^3]
//   c_l    large-particle concentration [g/m^3] (printed "Bl")
//   c_s    small-particle concentration [g/m^3] (printed "Bs")
//   eta    the eta of Eq. (3) (behaves like the water share b_w/b of the
//          scattering; its exact definition was not read)
//   m, alpha  the remaining two Table 3 parameters of the paper's
//          absorption model (CDOM-related; definitions not read)
// KNOWN DEFECT: for I and IA the printed c_s/c_l do not reproduce the
// paper's own b column (DATA.md s. 4): fitting the b column gives
// I: c_s ~ 2.1e-4, c_l ~ 1.6e-4; IA: c_s ~ 0.002, c_l ~ 0.001.  The printed
// values are kept below; the b arrays (not Table 3) are authoritative.
struct SolonenkoMobley2015Table3Row {
    const char* type;
    double chl;
    double c_l;
    double c_s;
    double eta;
    double m;
    double alpha;
};
inline constexpr SolonenkoMobley2015Table3Row kSM2015Table3[10] = {
    {"I", 0.010, 2e-4, 8e-5, 0.93, 2.34, 0.018},
    {"IA", 0.027, 0.005, 0.002, 0.44, 1.69, 0.020},
    {"IB", 0.037, 0.083, 0.03, 0.06, 1.49, 0.022},
    {"II", 0.044, 0.011, 0.401, 0.007, 1.31, 0.023},
    {"III", 0.177, 0.006, 1.1, 0.003, 0.95, 0.024},
    {"1C", 1.00, 0.004, 0.402, 0.005, 1.22, 0.027},
    {"3C", 1.28, 0.005, 1.21, 0.003, 2.02, 0.026},
    {"5C", 3.95, 0.022, 1.50, 0.001, 1.89, 0.022},
    {"7C", 8.4, 0.067, 2.64, 0.0005, 2.25, 0.017},
    {"9C", 9.1, 0.016, 3.54, 0.0005, 4.32, 0.015},
};

// --- Per-type spectra on kSM2015WavelengthsNm ---
// kSM2015A_<t>            a     [1/m]
// kSM2015B_<t>            b     [1/m]
// kSM2015KdJerlovRef_<t>  K_d0  [1/m]  (Jerlov 1968 reference, as printed)
// kSM2015KdModel_<t>      K_d   [1/m]  (paper's Eq. (3))
// kSM2015KdHydroLight_<t> K_d^H [1/m]  (HydroLight)
// Only the notes below depart from "as printed".
// General caveat on K_d0: it falls BELOW the paper's own a -- impossible for
// a real K_d, which must exceed a -- at I 475, 525, 550, 600, 675, 700 nm;
// IA 525, 600, 675, 700; IB 600, 675, 700; II 600, 700.  These are Jerlov's
// 1968 numbers (Austin & Petzold 1986 showed Jerlov's clearest types fall
// below pure sea water); they are kept as printed.  K_d and K_d^H are >= a
// everywhere.

// --- Jerlov I (Solonenko & Mobley 2015) ---
// b: used as printed.  Table 3 (Cs = 8e-5, Cl = 2e-4) does NOT reproduce
//    this b column through Eq. (8) (misses by 1.5-9 %); the column is taken
//    to be right and Table 3 wrong (DATA.md section 4).  Values are tiny.
// Kd (model) at 475 nm: Eq. (3) applied to a = 0.019, b = 0.00306 gives
//    0.0224, 6.8 % above the printed 0.021 (the only isolated outlier of
//    that check; KdH = 0.023 agrees with Eq. (3)).  Kept as printed.
// Kd0 at 600 nm (0.163) is Jerlov's 1968 value; Jerlov (1976) raised it
//    to 0.235 (jerlov_tables.h).
inline constexpr double kSM2015A_I[] = {
    0.163, 0.134, 0.048, 0.03, 0.022, 0.017, 0.018, 0.019, 0.026,
    0.046, 0.062, 0.082, 0.228, 0.295, 0.334, 0.434, 0.582,
};
inline constexpr double kSM2015B_I[] = {
    0.0208, 0.0181, 0.0108, 0.00811, 0.0062, 0.00482, 0.00381, 0.00306, 0.00249,
    0.00205, 0.0017, 0.00143, 0.00122, 0.00104, 0.000899, 0.000782, 0.000685,
};
inline constexpr double kSM2015KdJerlovRef_I[] = {
    0.173, 0.151, 0.0619, 0.0377, 0.0284, 0.0222, 0.0192, 0.0182, 0.0284,
    0.0398, 0.0598, 0.0834, 0.163, 0.301, 0.357, 0.416, 0.528,
};
inline constexpr double kSM2015KdModel_I[] = {
    0.186, 0.154, 0.059, 0.038, 0.028, 0.022, 0.022, 0.021, 0.029,
    0.049, 0.065, 0.085, 0.233, 0.302, 0.341, 0.444, 0.595,
};
inline constexpr double kSM2015KdHydroLight_I[] = {
    0.2, 0.167, 0.063, 0.04, 0.029, 0.023, 0.023, 0.023, 0.03,
    0.051, 0.068, 0.089, 0.242, 0.312, 0.359, 0.471, 0.653,
};
static_assert(sizeof(kSM2015A_I) == sizeof(kSM2015WavelengthsNm));
static_assert(sizeof(kSM2015B_I) == sizeof(kSM2015WavelengthsNm));
static_assert(sizeof(kSM2015KdJerlovRef_I) == sizeof(kSM2015WavelengthsNm));
static_assert(sizeof(kSM2015KdModel_I) == sizeof(kSM2015WavelengthsNm));
static_assert(sizeof(kSM2015KdHydroLight_I) == sizeof(kSM2015WavelengthsNm));

// --- Jerlov IA (Solonenko & Mobley 2015) ---
// b: used as printed.  Table 3 gives Cl = 0.005, but the b column implies
//    Cl ~ 0.001 (Cs = 0.002 agrees); Eq. (8) with the printed Table 3 misses
//    by up to 58 % at 700 nm.  The b column is taken to be right (DATA.md
//    section 4).
// Kd0 at 600 nm (0.174): Jerlov 1968 value (1976: 0.24).
inline constexpr double kSM2015A_IA[] = {
    0.221, 0.181, 0.0673, 0.0413, 0.0295, 0.0225, 0.0221, 0.0216, 0.0282,
    0.0468, 0.0622, 0.0821, 0.228, 0.295, 0.334, 0.435, 0.582,
};
inline constexpr double kSM2015B_IA[] = {
    0.0255, 0.0226, 0.0145, 0.0114, 0.0092, 0.00755, 0.00631, 0.00536, 0.00461,
    0.00402, 0.00354, 0.00315, 0.00283, 0.00256, 0.00234, 0.00214, 0.00198,
};
inline constexpr double kSM2015KdJerlovRef_IA[] = {
    0.223, 0.186, 0.078, 0.05, 0.0377, 0.0294, 0.0263, 0.0253, 0.0346,
    0.046, 0.0661, 0.0943, 0.174, 0.308, 0.364, 0.423, 0.536,
};
inline constexpr double kSM2015KdModel_IA[] = {
    0.241, 0.199, 0.0776, 0.049, 0.0356, 0.0274, 0.0264, 0.0253, 0.0316,
    0.0503, 0.0658, 0.0858, 0.234, 0.303, 0.342, 0.445, 0.595,
};
inline constexpr double kSM2015KdHydroLight_IA[] = {
    0.266, 0.218, 0.085, 0.053, 0.038, 0.029, 0.027, 0.026, 0.033,
    0.052, 0.068, 0.089, 0.242, 0.312, 0.359, 0.471, 0.653,
};
static_assert(sizeof(kSM2015A_IA) == sizeof(kSM2015WavelengthsNm));
static_assert(sizeof(kSM2015B_IA) == sizeof(kSM2015WavelengthsNm));
static_assert(sizeof(kSM2015KdJerlovRef_IA) == sizeof(kSM2015WavelengthsNm));
static_assert(sizeof(kSM2015KdModel_IA) == sizeof(kSM2015WavelengthsNm));
static_assert(sizeof(kSM2015KdHydroLight_IA) == sizeof(kSM2015WavelengthsNm));

// --- Jerlov IB (Solonenko & Mobley 2015) ---
// Kd0 at 600 nm (0.186): Jerlov 1968 value (1976: 0.245).
// a at 600 nm is printed with four figures (0.2278); kept.
inline constexpr double kSM2015A_IB[] = {
    0.273, 0.221, 0.081, 0.0481, 0.0331, 0.0246, 0.0235, 0.0225, 0.0287,
    0.0469, 0.0623, 0.0822, 0.2278, 0.296, 0.334, 0.435, 0.582,
};
inline constexpr double kSM2015B_IB[] = {
    0.125, 0.118, 0.0968, 0.0872, 0.0795, 0.0732, 0.068, 0.0635, 0.0597,
    0.0565, 0.0536, 0.0511, 0.0488, 0.0468, 0.045, 0.0434, 0.042,
};
inline constexpr double kSM2015KdJerlovRef_IB[] = {
    0.288, 0.223, 0.0998, 0.0619, 0.046, 0.0367, 0.0336, 0.0325, 0.0408,
    0.0513, 0.0726, 0.0998, 0.186, 0.315, 0.371, 0.431, 0.545,
};
inline constexpr double kSM2015KdModel_IB[] = {
    0.301, 0.246, 0.0986, 0.0629, 0.046, 0.036, 0.0342, 0.0325, 0.0386,
    0.0572, 0.0726, 0.0926, 0.241, 0.31, 0.349, 0.452, 0.602,
};
inline constexpr double kSM2015KdHydroLight_IB[] = {
    0.333, 0.271, 0.106, 0.065, 0.046, 0.035, 0.032, 0.03, 0.036,
    0.056, 0.072, 0.093, 0.248, 0.319, 0.364, 0.475, 0.653,
};
static_assert(sizeof(kSM2015A_IB) == sizeof(kSM2015WavelengthsNm));
static_assert(sizeof(kSM2015B_IB) == sizeof(kSM2015WavelengthsNm));
static_assert(sizeof(kSM2015KdJerlovRef_IB) == sizeof(kSM2015WavelengthsNm));
static_assert(sizeof(kSM2015KdModel_IB) == sizeof(kSM2015WavelengthsNm));
static_assert(sizeof(kSM2015KdHydroLight_IB) == sizeof(kSM2015WavelengthsNm));

// --- Jerlov II (Solonenko & Mobley 2015) ---
// Kd0 at 600 nm (0.223): Jerlov 1968 value (1976: 0.26).
inline constexpr double kSM2015A_II[] = {
    0.343, 0.273, 0.095, 0.054, 0.0355, 0.0257, 0.0241, 0.0228, 0.0288,
    0.0469, 0.0622, 0.0821, 0.228, 0.296, 0.334, 0.436, 0.582,
};
inline constexpr double kSM2015B_II[] = {
    1.014, 0.957, 0.776, 0.689, 0.616, 0.555, 0.504, 0.459, 0.421,
    0.387, 0.358, 0.332, 0.309, 0.288, 0.27, 0.253, 0.238,
};
inline constexpr double kSM2015KdJerlovRef_II[] = {
    0.439, 0.371, 0.174, 0.116, 0.0834, 0.0672, 0.0619, 0.0619, 0.0672,
    0.078, 0.0998, 0.134, 0.223, 0.342, 0.393, 0.454, 0.58,
};
inline constexpr double kSM2015KdModel_II[] = {
    0.464, 0.384, 0.171, 0.114, 0.0846, 0.0671, 0.062, 0.0579, 0.0641,
    0.0845, 0.0999, 0.12, 0.27, 0.337, 0.375, 0.476, 0.624,
};
inline constexpr double kSM2015KdHydroLight_II[] = {
    0.475, 0.393, 0.163, 0.1, 0.071, 0.053, 0.048, 0.044, 0.05,
    0.07, 0.085, 0.107, 0.261, 0.339, 0.389, 0.494, 0.651,
};
static_assert(sizeof(kSM2015A_II) == sizeof(kSM2015WavelengthsNm));
static_assert(sizeof(kSM2015B_II) == sizeof(kSM2015WavelengthsNm));
static_assert(sizeof(kSM2015KdJerlovRef_II) == sizeof(kSM2015WavelengthsNm));
static_assert(sizeof(kSM2015KdModel_II) == sizeof(kSM2015WavelengthsNm));
static_assert(sizeof(kSM2015KdHydroLight_II) == sizeof(kSM2015WavelengthsNm));

// --- Jerlov III (Solonenko & Mobley 2015) ---
inline constexpr double kSM2015A_III[] = {
    0.568, 0.452, 0.164, 0.094, 0.0615, 0.0449, 0.0388, 0.0335, 0.0358,
    0.0507, 0.0646, 0.0838, 0.229, 0.297, 0.336, 0.439, 0.583,
};
inline constexpr double kSM2015B_III[] = {
    2.76, 2.61, 2.12, 1.88, 1.69, 1.52, 1.38, 1.26, 1.152,
    1.06, 0.98, 0.908, 0.845, 0.788, 0.737, 0.692, 0.65,
};
inline constexpr double kSM2015KdJerlovRef_III[] = {
    0.837, 0.693, 0.342, 0.236, 0.174, 0.139, 0.122, 0.117, 0.116,
    0.122, 0.145, 0.192, 0.288, 0.386, 0.431, 0.494, 0.616,
};
inline constexpr double kSM2015KdModel_III[] = {
    0.86, 0.719, 0.343, 0.234, 0.175, 0.14, 0.124, 0.11, 0.109,
    0.129, 0.144, 0.164, 0.324, 0.39, 0.426, 0.528, 0.672,
};
inline constexpr double kSM2015KdHydroLight_III[] = {
    0.924, 0.774, 0.355, 0.235, 0.172, 0.134, 0.116, 0.101, 0.099,
    0.118, 0.133, 0.154, 0.328, 0.401, 0.444, 0.559, 0.742,
};
static_assert(sizeof(kSM2015A_III) == sizeof(kSM2015WavelengthsNm));
static_assert(sizeof(kSM2015B_III) == sizeof(kSM2015WavelengthsNm));
static_assert(sizeof(kSM2015KdJerlovRef_III) == sizeof(kSM2015WavelengthsNm));
static_assert(sizeof(kSM2015KdModel_III) == sizeof(kSM2015WavelengthsNm));
static_assert(sizeof(kSM2015KdHydroLight_III) == sizeof(kSM2015WavelengthsNm));

// --- Jerlov 1C (Solonenko & Mobley 2015) ---
// Kd0 from 525 to 700 nm equals Jerlov III exactly; this is in Jerlov's
//    own 1968 table (DATA.md section 5), not a copying error by S&M.
// Kd0 at 300 and 310 nm is S&M's own extrapolation (parenthesised in the
//    paper); at 350 nm it is 5.7 % above Jerlov (1968) Table XX.
// Eq. (8) with Table 3 runs a uniform 2.2 % below this b column.
inline constexpr double kSM2015A_1C[] = {
    2.686, 2.083, 0.721, 0.386, 0.227, 0.147, 0.105, 0.077, 0.064,
    0.068, 0.076, 0.092, 0.236, 0.304, 0.344, 0.455, 0.586,
};
inline constexpr double kSM2015B_1C[] = {
    1.037, 0.979, 0.793, 0.704, 0.63, 0.567, 0.514, 0.469, 0.429,
    0.395, 0.365, 0.338, 0.314, 0.293, 0.274, 0.257, 0.242,
};
inline constexpr double kSM2015KdJerlovRef_1C[] = {
    3.244, 2.577, 1.204, 0.616, 0.371, 0.236, 0.174, 0.134, 0.119,
    0.122, 0.145, 0.192, 0.288, 0.386, 0.431, 0.494, 0.616,
};
inline constexpr double kSM2015KdModel_1C[] = {
    3.294, 2.576, 0.947, 0.539, 0.34, 0.236, 0.179, 0.139, 0.12,
    0.121, 0.129, 0.146, 0.317, 0.395, 0.439, 0.568, 0.721,
};
inline constexpr double kSM2015KdHydroLight_1C[] = {
    2.984, 2.373, 0.895, 0.512, 0.32, 0.219, 0.162, 0.123, 0.103,
    0.105, 0.112, 0.128, 0.288, 0.36, 0.401, 0.517, 0.688,
};
static_assert(sizeof(kSM2015A_1C) == sizeof(kSM2015WavelengthsNm));
static_assert(sizeof(kSM2015B_1C) == sizeof(kSM2015WavelengthsNm));
static_assert(sizeof(kSM2015KdJerlovRef_1C) == sizeof(kSM2015WavelengthsNm));
static_assert(sizeof(kSM2015KdModel_1C) == sizeof(kSM2015WavelengthsNm));
static_assert(sizeof(kSM2015KdHydroLight_1C) == sizeof(kSM2015WavelengthsNm));

// --- Jerlov 3C (Solonenko & Mobley 2015) ---
// CORRECTED: the printed 675 and 700 nm rows duplicate the 300 and 310 nm
//    rows in every column (DATA.md section 1).  b there is REPLACED by
//    Eq. (8) of the paper with its Table 3 (Cs = 1.21, Cl = 0.005) and its
//    own coefficient 1.513: 0.7542 and 0.709.  a, Kd0, Kd and KdH there are
//    kJerlovIopMissing (not recoverable).  See kSM2015WHFill* below for the
//    values Williamson & Hollins substituted, and jerlov_1968_tables.h for Jerlov's own
//    Kd at those wavelengths.
// Kd0 at 300/310 nm extrapolated by S&M; at 350 nm 6.7 % above Jerlov 1968.
inline constexpr double kSM2015A_3C[] = {
    4.733, 3.668, 1.287, 0.685, 0.388, 0.236, 0.154, 0.105, 0.081,
    0.078, 0.082, 0.095, 0.239, 0.307, 0.346, kJerlovIopMissing, kJerlovIopMissing,
};
inline constexpr double kSM2015B_3C[] = {
    3.0, 2.83, 2.3, 2.04, 1.83, 1.65, 1.5, 1.36, 1.25,
    1.15, 1.06, 0.985, 0.916, 0.855, 0.8, 0.7542, 0.709,
};
inline constexpr double kSM2015KdJerlovRef_3C[] = {
    5.705, 4.507, 1.772, 1.079, 0.635, 0.416, 0.288, 0.223, 0.198,
    0.198, 0.211, 0.248, 0.342, 0.431, 0.478, kJerlovIopMissing, kJerlovIopMissing,
};
inline constexpr double kSM2015KdModel_3C[] = {
    5.934, 4.659, 1.781, 1.032, 0.648, 0.439, 0.319, 0.24, 0.197,
    0.187, 0.187, 0.201, 0.38, 0.456, 0.498, kJerlovIopMissing, kJerlovIopMissing,
};
inline constexpr double kSM2015KdHydroLight_3C[] = {
    5.449, 4.353, 1.707, 0.997, 0.625, 0.421, 0.302, 0.225, 0.183,
    0.172, 0.172, 0.184, 0.358, 0.43, 0.469, kJerlovIopMissing, kJerlovIopMissing,
};
static_assert(sizeof(kSM2015A_3C) == sizeof(kSM2015WavelengthsNm));
static_assert(sizeof(kSM2015B_3C) == sizeof(kSM2015WavelengthsNm));
static_assert(sizeof(kSM2015KdJerlovRef_3C) == sizeof(kSM2015WavelengthsNm));
static_assert(sizeof(kSM2015KdModel_3C) == sizeof(kSM2015WavelengthsNm));
static_assert(sizeof(kSM2015KdHydroLight_3C) == sizeof(kSM2015WavelengthsNm));

// --- Jerlov 5C (Solonenko & Mobley 2015) ---
// CORRECTED: the printed 600-700 nm rows duplicate the 300-400 nm rows in
//    every column (DATA.md section 1).  b at 600, 625, 650, 675, 700 nm is
//    REPLACED by Eq. (8) with Table 3 (Cs = 1.50, Cl = 0.022) and the
//    coefficient 1.513 (1.1468 ... 0.8834); a, Kd0, Kd and KdH there are
//    kJerlovIopMissing.
// Kd0 at 300/310 nm extrapolated by S&M; at 350 nm 5.5 % above Jerlov 1968.
inline constexpr double kSM2015A_5C[] = {
    5.36, 4.34, 1.78, 1.05, 0.66, 0.437, 0.297, 0.204, 0.151,
    0.127, 0.117, 0.119, kJerlovIopMissing, kJerlovIopMissing, kJerlovIopMissing, kJerlovIopMissing, kJerlovIopMissing,
};
inline constexpr double kSM2015B_5C[] = {
    3.73, 3.53, 2.87, 2.55, 2.28, 2.06, 1.87, 1.71, 1.56,
    1.44, 1.33, 1.23, 1.1468, 1.0702, 1.0014, 0.9395, 0.8834,
};
inline constexpr double kSM2015KdJerlovRef_5C[] = {
    6.42, 5.33, 2.43, 1.56, 1.02, 0.693, 0.511, 0.4, 0.342,
    0.315, 0.329, 0.357, kJerlovIopMissing, kJerlovIopMissing, kJerlovIopMissing, kJerlovIopMissing, kJerlovIopMissing,
};
inline constexpr double kSM2015KdModel_5C[] = {
    6.75, 5.53, 2.42, 1.52, 1.02, 0.729, 0.535, 0.401, 0.319,
    0.277, 0.255, 0.252, kJerlovIopMissing, kJerlovIopMissing, kJerlovIopMissing, kJerlovIopMissing, kJerlovIopMissing,
};
inline constexpr double kSM2015KdHydroLight_5C[] = {
    6.232, 5.176, 2.32, 1.466, 0.989, 0.703, 0.514, 0.382, 0.301,
    0.26, 0.238, 0.234, kJerlovIopMissing, kJerlovIopMissing, kJerlovIopMissing, kJerlovIopMissing, kJerlovIopMissing,
};
static_assert(sizeof(kSM2015A_5C) == sizeof(kSM2015WavelengthsNm));
static_assert(sizeof(kSM2015B_5C) == sizeof(kSM2015WavelengthsNm));
static_assert(sizeof(kSM2015KdJerlovRef_5C) == sizeof(kSM2015WavelengthsNm));
static_assert(sizeof(kSM2015KdModel_5C) == sizeof(kSM2015WavelengthsNm));
static_assert(sizeof(kSM2015KdHydroLight_5C) == sizeof(kSM2015WavelengthsNm));

// --- Jerlov 7C (Solonenko & Mobley 2015) ---
// Kd0 at 300/310 nm extrapolated by S&M (Jerlov 1968 has no 310 nm value
//    for 7C).
inline constexpr double kSM2015A_7C[] = {
    5.11, 4.4, 2.17, 1.45, 1.03, 0.753, 0.542, 0.388, 0.29,
    0.233, 0.195, 0.175, 0.301, 0.367, 0.403, 0.559, 0.621,
};
inline constexpr double kSM2015B_7C[] = {
    6.56, 6.2, 5.04, 4.49, 4.02, 3.63, 3.3, 3.01, 2.76,
    2.54, 2.35, 2.18, 2.03, 1.89, 1.77, 1.66, 1.56,
};
inline constexpr double kSM2015KdJerlovRef_7C[] = {
    6.92, 5.91, 3.0, 2.12, 1.51, 1.14, 0.868, 0.693, 0.58,
    0.494, 0.462, 0.462, 0.478, 0.545, 0.635, 0.777, 0.916,
};
inline constexpr double kSM2015KdModel_7C[] = {
    6.67, 5.8, 3.05, 2.13, 1.59, 1.21, 0.924, 0.71, 0.56,
    0.47, 0.409, 0.371, 0.527, 0.6, 0.635, 0.815, 0.874,
};
inline constexpr double kSM2015KdHydroLight_7C[] = {
    6.303, 5.471, 2.874, 1.994, 1.453, 1.08, 0.812, 0.614, 0.481,
    0.399, 0.347, 0.32, 0.481, 0.551, 0.588, 0.744, 0.85,
};
static_assert(sizeof(kSM2015A_7C) == sizeof(kSM2015WavelengthsNm));
static_assert(sizeof(kSM2015B_7C) == sizeof(kSM2015WavelengthsNm));
static_assert(sizeof(kSM2015KdJerlovRef_7C) == sizeof(kSM2015WavelengthsNm));
static_assert(sizeof(kSM2015KdModel_7C) == sizeof(kSM2015WavelengthsNm));
static_assert(sizeof(kSM2015KdHydroLight_7C) == sizeof(kSM2015WavelengthsNm));

// --- Jerlov 9C (Solonenko & Mobley 2015) ---
// Kd0 at 300/310 nm extrapolated by S&M (Jerlov 1968 has no 310 nm value
//    for 9C); at 350 nm 2.4 % above Jerlov 1968.
inline constexpr double kSM2015A_9C[] = {
    5.466, 4.9, 2.856, 2.103, 1.613, 1.242, 0.943, 0.709, 0.543,
    0.43, 0.348, 0.291, 0.39, 0.436, 0.456, 0.604, 0.651,
};
inline constexpr double kSM2015B_9C[] = {
    8.76, 8.28, 6.73, 5.99, 5.36, 4.84, 4.39, 4.01, 3.67,
    3.38, 3.12, 2.89, 2.69, 2.51, 2.35, 2.2, 2.07,
};
inline constexpr double kSM2015KdJerlovRef_9C[] = {
    8.11, 7.01, 4.3, 3.06, 2.41, 1.9, 1.56, 1.24, 1.0,
    0.777, 0.635, 0.58, 0.598, 0.654, 0.755, 0.916, 1.11,
};
inline constexpr double kSM2015KdModel_9C[] = {
    7.44, 6.72, 4.11, 3.13, 2.48, 1.97, 1.56, 1.24, 1.0,
    0.826, 0.696, 0.603, 0.72, 0.763, 0.775, 0.945, 0.99,
};
inline constexpr double kSM2015KdHydroLight_9C[] = {
    7.066, 6.416, 3.958, 3.021, 2.391, 1.907, 1.51, 1.192, 0.958,
    0.792, 0.667, 0.576, 0.691, 0.735, 0.747, 0.911, 0.953,
};
static_assert(sizeof(kSM2015A_9C) == sizeof(kSM2015WavelengthsNm));
static_assert(sizeof(kSM2015B_9C) == sizeof(kSM2015WavelengthsNm));
static_assert(sizeof(kSM2015KdJerlovRef_9C) == sizeof(kSM2015WavelengthsNm));
static_assert(sizeof(kSM2015KdModel_9C) == sizeof(kSM2015WavelengthsNm));
static_assert(sizeof(kSM2015KdHydroLight_9C) == sizeof(kSM2015WavelengthsNm));

// Per-type lookup, in the order of kJerlovIopTypeNames.
inline constexpr const double* kSM2015A[10] = {
    kSM2015A_I, kSM2015A_IA, kSM2015A_IB, kSM2015A_II, kSM2015A_III,
    kSM2015A_1C, kSM2015A_3C, kSM2015A_5C, kSM2015A_7C, kSM2015A_9C,
};
inline constexpr const double* kSM2015B[10] = {
    kSM2015B_I, kSM2015B_IA, kSM2015B_IB, kSM2015B_II, kSM2015B_III,
    kSM2015B_1C, kSM2015B_3C, kSM2015B_5C, kSM2015B_7C, kSM2015B_9C,
};
inline constexpr const double* kSM2015KdJerlovRef[10] = {
    kSM2015KdJerlovRef_I, kSM2015KdJerlovRef_IA, kSM2015KdJerlovRef_IB, kSM2015KdJerlovRef_II, kSM2015KdJerlovRef_III,
    kSM2015KdJerlovRef_1C, kSM2015KdJerlovRef_3C, kSM2015KdJerlovRef_5C, kSM2015KdJerlovRef_7C, kSM2015KdJerlovRef_9C,
};
inline constexpr const double* kSM2015KdModel[10] = {
    kSM2015KdModel_I, kSM2015KdModel_IA, kSM2015KdModel_IB, kSM2015KdModel_II, kSM2015KdModel_III,
    kSM2015KdModel_1C, kSM2015KdModel_3C, kSM2015KdModel_5C, kSM2015KdModel_7C, kSM2015KdModel_9C,
};
inline constexpr const double* kSM2015KdHydroLight[10] = {
    kSM2015KdHydroLight_I, kSM2015KdHydroLight_IA, kSM2015KdHydroLight_IB, kSM2015KdHydroLight_II, kSM2015KdHydroLight_III,
    kSM2015KdHydroLight_1C, kSM2015KdHydroLight_3C, kSM2015KdHydroLight_5C, kSM2015KdHydroLight_7C, kSM2015KdHydroLight_9C,
};

// --- Williamson & Hollins' substitutes for S&M's duplicated rows ---
// Williamson & Hollins' figshare spreadsheet 20221121-Dstl_MIOP_analysis_v3.xlsx
// (sheet "Sol_Mob data", highlighted as "updated from those published")
// replaces the corrupted S&M cells: a by interpolation, b by linear
// extrapolation.  Their 5C b agrees with the Eq. (8) values above to 3
// decimals; their 3C b is 1.2 % and 2.7 % lower.  These are NOT S&M values
// and NOT measurements; they are given only so that a caller who needs an
// a at these cells can say exactly what was used.  Source of the numbers:
// tishibashi-cpu/jerlov uwlight/data/solonenko2015_iop.csv, column
// williamson2022_value_per_m (data (c) Crown copyright 2022 Dstl, OGL v3.0).
inline constexpr NmValue kSM2015WHFillA_3C[] = {{675.0, 0.477}, {700.0, 0.592}};
inline constexpr NmValue kSM2015WHFillB_3C[] = {{675.0, 0.745}, {700.0, 0.690}};
inline constexpr NmValue kSM2015WHFillA_5C[] = {
    {600.0, 0.259}, {625.0, 0.327}, {650.0, 0.367}, {675.0, 0.499}, {700.0, 0.598},
};
inline constexpr NmValue kSM2015WHFillB_5C[] = {
    {600.0, 1.147}, {625.0, 1.070}, {650.0, 1.002}, {675.0, 0.940}, {700.0, 0.883},
};

}  // namespace murk::optics::tables
