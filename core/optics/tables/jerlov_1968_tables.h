// Jerlov (1968): the first edition's K_d table of the Jerlov water types, the
// one Solonenko & Mobley (2015) fitted their IOPs to, for murk.
//
// Restored from murk's own earlier transcription (git c8aec58,
// core/optics/tables/jerlov_iop_tables.h, Part 3), split by source.  The
// second edition, Jerlov (1976) Table XXVII, is kJerlov1976Kd_* in
// jerlov_tables.h: Part 3 of that transcription carried it too, and its 150
// cells at 350-700 nm equal jerlov_tables.h's (checked when restored).
//
// Transcription route: github.com/tishibashi-cpu/jerlov (Apache License 2.0,
// Copyright 2026 T. Ishibashi), whose DATA.md records the provenance.
#pragma once

#include "solonenko_mobley_2015_tables.h"

namespace murk::optics::tables {

// The grid: 310 nm and 350-700 nm every 25 nm (the 16
// wavelengths Jerlov printed).  Jerlov gave no 310 nm value for 7C and 9C
// (kJerlovIopMissing).  Downwelling irradiance attenuation K_d, an APPARENT
// property (depends on sun and sky); Jerlov's classification is defined on
// the top ~10 m.
inline constexpr double kJerlovKdWavelengthsNm[] = {
    310.0, 350.0, 375.0, 400.0, 425.0, 450.0, 475.0, 500.0,
    525.0, 550.0, 575.0, 600.0, 625.0, 650.0, 675.0, 700.0,
};
static_assert(sizeof(kJerlovKdWavelengthsNm) / sizeof(double) == 16);

// --- Jerlov (1968), 1st edition: the table Solonenko & Mobley fitted ---
// Source: N. G. Jerlov, Optical Oceanography (Elsevier, 1968), Table XX,
//   printed as irradiance transmittance T per metre [%]; K_d = -ln(T/100),
//   rounded to 4 decimals by the transcriber.
// Where read: tishibashi-cpu/jerlov, jerlov/data/jerlov1968_kd.csv (commit
//   1cd2d402917cabbbe64fed200138d83de180c83e); the transcriber states all 160
//   cells were checked against a scan.  Licence of the transcription:
//   Apache-2.0.
// Checks: K_d = -ln(T/100) holds for all 158 cells to 6e-5.  S&M's K_d0
//   column (solonenko_mobley_2015_tables.h) agrees with this table within 0.6 % at every cell from
//   375 nm up, and within 0.5 % at 310/350 nm for I-III and 7C; it departs
//   at 310 nm for the coastal types (S&M extrapolated) and at 350 nm for
//   1C, 3C, 5C, 9C (S&M 2.4-6.7 % higher).  Use these arrays, not K_d0,
//   where S&M's rows are corrupt (3C 675/700, 5C 600-700 nm).
// Differences between editions: up to ~35 % at single wavelengths, notably
//   at 600 nm for I-II (Jerlov 1976 raised them) and for type III.
inline constexpr double kJerlov1968TableXXTransmittancePct_I[] = {
    86.0, 94.0, 96.3, 97.2, 97.8, 98.1, 98.2, 97.2,
    96.1, 94.2, 92.0, 85.0, 74.0, 70.0, 66.0, 59.0,
};
inline constexpr double kJerlov1968TableXXKd_I[] = {
    0.1508, 0.0619, 0.0377, 0.0284, 0.0222, 0.0192, 0.0182, 0.0284,
    0.0398, 0.0598, 0.0834, 0.1625, 0.3011, 0.3567, 0.4155, 0.5276,
};
static_assert(sizeof(kJerlov1968TableXXKd_I) == sizeof(kJerlovKdWavelengthsNm));
static_assert(sizeof(kJerlov1968TableXXTransmittancePct_I) == sizeof(kJerlovKdWavelengthsNm));
inline constexpr double kJerlov1968TableXXTransmittancePct_IA[] = {
    83.0, 92.5, 95.1, 96.3, 97.1, 97.4, 97.5, 96.6,
    95.5, 93.6, 91.0, 84.0, 73.5, 69.5, 65.5, 58.5,
};
inline constexpr double kJerlov1968TableXXKd_IA[] = {
    0.1863, 0.0780, 0.0502, 0.0377, 0.0294, 0.0263, 0.0253, 0.0346,
    0.0460, 0.0661, 0.0943, 0.1744, 0.3079, 0.3638, 0.4231, 0.5361,
};
static_assert(sizeof(kJerlov1968TableXXKd_IA) == sizeof(kJerlovKdWavelengthsNm));
static_assert(sizeof(kJerlov1968TableXXTransmittancePct_IA) == sizeof(kJerlovKdWavelengthsNm));
inline constexpr double kJerlov1968TableXXTransmittancePct_IB[] = {
    80.0, 90.5, 94.0, 95.5, 96.4, 96.7, 96.8, 96.0,
    95.0, 93.0, 90.5, 83.0, 73.0, 69.0, 65.0, 58.0,
};
inline constexpr double kJerlov1968TableXXKd_IB[] = {
    0.2231, 0.0998, 0.0619, 0.0460, 0.0367, 0.0336, 0.0325, 0.0408,
    0.0513, 0.0726, 0.0998, 0.1863, 0.3147, 0.3711, 0.4308, 0.5447,
};
static_assert(sizeof(kJerlov1968TableXXKd_IB) == sizeof(kJerlovKdWavelengthsNm));
static_assert(sizeof(kJerlov1968TableXXTransmittancePct_IB) == sizeof(kJerlovKdWavelengthsNm));
inline constexpr double kJerlov1968TableXXTransmittancePct_II[] = {
    69.0, 84.0, 89.0, 92.0, 93.5, 94.0, 94.0, 93.5,
    92.5, 90.5, 87.5, 80.0, 71.0, 67.5, 63.5, 56.0,
};
inline constexpr double kJerlov1968TableXXKd_II[] = {
    0.3711, 0.1744, 0.1165, 0.0834, 0.0672, 0.0619, 0.0619, 0.0672,
    0.0780, 0.0998, 0.1335, 0.2231, 0.3425, 0.3930, 0.4541, 0.5798,
};
static_assert(sizeof(kJerlov1968TableXXKd_II) == sizeof(kJerlovKdWavelengthsNm));
static_assert(sizeof(kJerlov1968TableXXTransmittancePct_II) == sizeof(kJerlovKdWavelengthsNm));
inline constexpr double kJerlov1968TableXXTransmittancePct_III[] = {
    50.0, 71.0, 79.0, 84.0, 87.0, 88.5, 89.0, 89.0,
    88.5, 86.5, 82.5, 75.0, 68.0, 65.0, 61.0, 54.0,
};
inline constexpr double kJerlov1968TableXXKd_III[] = {
    0.6931, 0.3425, 0.2357, 0.1744, 0.1393, 0.1222, 0.1165, 0.1165,
    0.1222, 0.1450, 0.1924, 0.2877, 0.3857, 0.4308, 0.4943, 0.6162,
};
static_assert(sizeof(kJerlov1968TableXXKd_III) == sizeof(kJerlovKdWavelengthsNm));
static_assert(sizeof(kJerlov1968TableXXTransmittancePct_III) == sizeof(kJerlovKdWavelengthsNm));
inline constexpr double kJerlov1968TableXXTransmittancePct_1C[] = {
    16.0, 32.0, 54.0, 69.0, 79.0, 84.0, 87.5, 88.8,
    88.5, 86.5, 82.5, 75.0, 68.0, 65.0, 61.0, 54.0,
};
inline constexpr double kJerlov1968TableXXKd_1C[] = {
    1.8326, 1.1394, 0.6162, 0.3711, 0.2357, 0.1744, 0.1335, 0.1188,
    0.1222, 0.1450, 0.1924, 0.2877, 0.3857, 0.4308, 0.4943, 0.6162,
};
static_assert(sizeof(kJerlov1968TableXXKd_1C) == sizeof(kJerlovKdWavelengthsNm));
static_assert(sizeof(kJerlov1968TableXXTransmittancePct_1C) == sizeof(kJerlovKdWavelengthsNm));
inline constexpr double kJerlov1968TableXXTransmittancePct_3C[] = {
    9.0, 19.0, 34.0, 53.0, 66.0, 75.0, 80.0, 82.0,
    82.0, 81.0, 78.0, 71.0, 65.0, 62.0, 57.0, 51.0,
};
inline constexpr double kJerlov1968TableXXKd_3C[] = {
    2.4079, 1.6607, 1.0788, 0.6349, 0.4155, 0.2877, 0.2231, 0.1985,
    0.1985, 0.2107, 0.2485, 0.3425, 0.4308, 0.4780, 0.5621, 0.6733,
};
static_assert(sizeof(kJerlov1968TableXXKd_3C) == sizeof(kJerlovKdWavelengthsNm));
static_assert(sizeof(kJerlov1968TableXXTransmittancePct_3C) == sizeof(kJerlovKdWavelengthsNm));
inline constexpr double kJerlov1968TableXXTransmittancePct_5C[] = {
    3.0, 10.0, 21.0, 36.0, 50.0, 60.0, 67.0, 71.0,
    73.0, 72.0, 70.0, 67.0, 62.0, 58.0, 52.0, 45.0,
};
inline constexpr double kJerlov1968TableXXKd_5C[] = {
    3.5066, 2.3026, 1.5606, 1.0217, 0.6931, 0.5108, 0.4005, 0.3425,
    0.3147, 0.3285, 0.3567, 0.4005, 0.4780, 0.5447, 0.6539, 0.7985,
};
static_assert(sizeof(kJerlov1968TableXXKd_5C) == sizeof(kJerlovKdWavelengthsNm));
static_assert(sizeof(kJerlov1968TableXXTransmittancePct_5C) == sizeof(kJerlovKdWavelengthsNm));
inline constexpr double kJerlov1968TableXXTransmittancePct_7C[] = {
    kJerlovIopMissing, 5.0, 12.0, 22.0, 32.0, 42.0, 50.0, 56.0,
    61.0, 63.0, 63.0, 62.0, 58.0, 53.0, 46.0, 40.0,
};
inline constexpr double kJerlov1968TableXXKd_7C[] = {
    kJerlovIopMissing, 2.9957, 2.1203, 1.5141, 1.1394, 0.8675, 0.6931, 0.5798,
    0.4943, 0.4620, 0.4620, 0.4780, 0.5447, 0.6349, 0.7765, 0.9163,
};
static_assert(sizeof(kJerlov1968TableXXKd_7C) == sizeof(kJerlovKdWavelengthsNm));
static_assert(sizeof(kJerlov1968TableXXTransmittancePct_7C) == sizeof(kJerlovKdWavelengthsNm));
inline constexpr double kJerlov1968TableXXTransmittancePct_9C[] = {
    kJerlovIopMissing, 1.5, 4.7, 9.0, 15.0, 21.0, 29.0, 37.0,
    46.0, 53.0, 56.0, 55.0, 52.0, 47.0, 40.0, 33.0,
};
inline constexpr double kJerlov1968TableXXKd_9C[] = {
    kJerlovIopMissing, 4.1997, 3.0576, 2.4079, 1.8971, 1.5606, 1.2379, 0.9943,
    0.7765, 0.6349, 0.5798, 0.5978, 0.6539, 0.7550, 0.9163, 1.1087,
};
static_assert(sizeof(kJerlov1968TableXXKd_9C) == sizeof(kJerlovKdWavelengthsNm));
static_assert(sizeof(kJerlov1968TableXXTransmittancePct_9C) == sizeof(kJerlovKdWavelengthsNm));
inline constexpr const double* kJerlov1968TableXXTransmittancePct[10] = {
    kJerlov1968TableXXTransmittancePct_I, kJerlov1968TableXXTransmittancePct_IA, kJerlov1968TableXXTransmittancePct_IB, kJerlov1968TableXXTransmittancePct_II, kJerlov1968TableXXTransmittancePct_III,
    kJerlov1968TableXXTransmittancePct_1C, kJerlov1968TableXXTransmittancePct_3C, kJerlov1968TableXXTransmittancePct_5C, kJerlov1968TableXXTransmittancePct_7C, kJerlov1968TableXXTransmittancePct_9C,
};
inline constexpr const double* kJerlov1968TableXXKd[10] = {
    kJerlov1968TableXXKd_I, kJerlov1968TableXXKd_IA, kJerlov1968TableXXKd_IB, kJerlov1968TableXXKd_II, kJerlov1968TableXXKd_III,
    kJerlov1968TableXXKd_1C, kJerlov1968TableXXKd_3C, kJerlov1968TableXXKd_5C, kJerlov1968TableXXKd_7C, kJerlov1968TableXXKd_9C,
};

}  // namespace murk::optics::tables
