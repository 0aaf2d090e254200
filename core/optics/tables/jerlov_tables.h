// Jerlov water types and Petzold's three natural waters, for murk.
//
// Jerlov's own K_d (1976 edition) is an apparent optical property (it depends
// on the light field), NOT a or b.  The published IOPs of the Jerlov types are
// in solonenko_mobley_2015_tables.h and williamson_hollins_2022_tables.h; the
// first edition's K_d in jerlov_1968_tables.h.
#pragma once

#include "pure_water_tables.h"

namespace murk::optics::tables {

// ---------------------------------------------------------------------------
// Jerlov (1976) downward irradiance attenuation coefficient K_d(lambda) [1/m]
// for oceanic types I, IA, IB, II, III and coastal types 1C, 3C, 5C, 7C, 9C,
// 350-700 nm at 25 nm (15 rows each; the 310 nm column is not included).
//
// Source: N. G. Jerlov, Marine Optics, 2nd ed. (Elsevier Oceanography Series
//   14, Amsterdam, 1976), Table XXVII, p. 135 (given there in units of
//   100/m; here converted to 1/m).
// Where read: two independent transcriptions in public code: (1) the
//   jerlov_json table (350-700 nm, "from Jerlov 1976, Table XXVII, page 135",
//   already converted to 1/m) and (2) a C implementation ("Jerlov, N, Marine
//   Optics, 2nd Edition, Table XXVII, pp. 135, 1976", 400-700 nm).  They agree
//   on all 130 shared values except type I at 400 nm: 0.028 in (1), 0.027 in
//   (2).  0.028 is stored; treat that single value as uncertain by 0.001.
inline constexpr NmValue kJerlov1976Kd_I[] = {
    {350.0, 0.062},
    {375.0, 0.038},
    {400.0, 0.028},
    {425.0, 0.022},
    {450.0, 0.019},
    {475.0, 0.018},
    {500.0, 0.027},
    {525.0, 0.043},
    {550.0, 0.063},
    {575.0, 0.089},
    {600.0, 0.235},
    {625.0, 0.305},
    {650.0, 0.36},
    {675.0, 0.42},
    {700.0, 0.56},
};
inline constexpr NmValue kJerlov1976Kd_IA[] = {
    {350.0, 0.078},
    {375.0, 0.052},
    {400.0, 0.038},
    {425.0, 0.031},
    {450.0, 0.026},
    {475.0, 0.025},
    {500.0, 0.032},
    {525.0, 0.048},
    {550.0, 0.067},
    {575.0, 0.094},
    {600.0, 0.24},
    {625.0, 0.31},
    {650.0, 0.37},
    {675.0, 0.43},
    {700.0, 0.57},
};
inline constexpr NmValue kJerlov1976Kd_IB[] = {
    {350.0, 0.1},
    {375.0, 0.066},
    {400.0, 0.051},
    {425.0, 0.042},
    {450.0, 0.036},
    {475.0, 0.033},
    {500.0, 0.042},
    {525.0, 0.054},
    {550.0, 0.072},
    {575.0, 0.099},
    {600.0, 0.245},
    {625.0, 0.315},
    {650.0, 0.375},
    {675.0, 0.435},
    {700.0, 0.58},
};
inline constexpr NmValue kJerlov1976Kd_II[] = {
    {350.0, 0.175},
    {375.0, 0.122},
    {400.0, 0.096},
    {425.0, 0.081},
    {450.0, 0.068},
    {475.0, 0.062},
    {500.0, 0.07},
    {525.0, 0.076},
    {550.0, 0.089},
    {575.0, 0.115},
    {600.0, 0.26},
    {625.0, 0.335},
    {650.0, 0.4},
    {675.0, 0.465},
    {700.0, 0.61},
};
inline constexpr NmValue kJerlov1976Kd_III[] = {
    {350.0, 0.32},
    {375.0, 0.22},
    {400.0, 0.185},
    {425.0, 0.16},
    {450.0, 0.135},
    {475.0, 0.116},
    {500.0, 0.115},
    {525.0, 0.116},
    {550.0, 0.12},
    {575.0, 0.148},
    {600.0, 0.295},
    {625.0, 0.375},
    {650.0, 0.445},
    {675.0, 0.52},
    {700.0, 0.66},
};
inline constexpr NmValue kJerlov1976Kd_1C[] = {
    {350.0, 1.2},
    {375.0, 0.8},
    {400.0, 0.51},
    {425.0, 0.36},
    {450.0, 0.25},
    {475.0, 0.17},
    {500.0, 0.14},
    {525.0, 0.13},
    {550.0, 0.12},
    {575.0, 0.15},
    {600.0, 0.3},
    {625.0, 0.37},
    {650.0, 0.45},
    {675.0, 0.51},
    {700.0, 0.65},
};
inline constexpr NmValue kJerlov1976Kd_3C[] = {
    {350.0, 1.7},
    {375.0, 1.1},
    {400.0, 0.78},
    {425.0, 0.54},
    {450.0, 0.39},
    {475.0, 0.29},
    {500.0, 0.22},
    {525.0, 0.2},
    {550.0, 0.19},
    {575.0, 0.21},
    {600.0, 0.33},
    {625.0, 0.4},
    {650.0, 0.46},
    {675.0, 0.56},
    {700.0, 0.71},
};
inline constexpr NmValue kJerlov1976Kd_5C[] = {
    {350.0, 2.3},
    {375.0, 1.6},
    {400.0, 1.1},
    {425.0, 0.78},
    {450.0, 0.56},
    {475.0, 0.43},
    {500.0, 0.36},
    {525.0, 0.31},
    {550.0, 0.3},
    {575.0, 0.33},
    {600.0, 0.4},
    {625.0, 0.48},
    {650.0, 0.54},
    {675.0, 0.65},
    {700.0, 0.8},
};
inline constexpr NmValue kJerlov1976Kd_7C[] = {
    {350.0, 3.0},
    {375.0, 2.1},
    {400.0, 1.6},
    {425.0, 1.2},
    {450.0, 0.89},
    {475.0, 0.71},
    {500.0, 0.58},
    {525.0, 0.49},
    {550.0, 0.46},
    {575.0, 0.46},
    {600.0, 0.48},
    {625.0, 0.54},
    {650.0, 0.63},
    {675.0, 0.78},
    {700.0, 0.92},
};
inline constexpr NmValue kJerlov1976Kd_9C[] = {
    {350.0, 3.9},
    {375.0, 3.0},
    {400.0, 2.4},
    {425.0, 1.9},
    {450.0, 1.6},
    {475.0, 1.23},
    {500.0, 0.99},
    {525.0, 0.78},
    {550.0, 0.63},
    {575.0, 0.58},
    {600.0, 0.6},
    {625.0, 0.65},
    {650.0, 0.76},
    {675.0, 0.92},
    {700.0, 1.1},
};

// ---------------------------------------------------------------------------
// Petzold's three waters ("clear ocean", "coastal ocean", "turbid harbor"):
// absorption a, scattering b, attenuation c = a + b [1/m], and single-scatter
// albedo b/c, as tabulated with Petzold's VSFs in Mobley, "Light and Water"
// (1994), Table 3.10 (table number as given in the brief).
// Sites (Ocean Optics Web Book, "Petzold's measurements"): clear = Tongue of
//   the Ocean, Bahamas; coastal = San Pedro Channel, California; turbid
//   harbor = San Diego Harbor.  Petzold's VSF instruments had a spectral
//   response centred at 514 nm, 75 nm FWHM (Web Book); the a and c values are
//   often quoted "at 530 nm" (the wavelength the brief gives) -- the exact
//   wavelength of a, b, c was not verified here.
// Source: T. J. Petzold, "Volume scattering functions for selected ocean
//   waters," SIO Ref. 72-78, Scripps Institution of Oceanography (1972).
// Where read: identical values in several independent underwater-optical-
//   communication simulation codes (a = 0.114, 0.179, 0.366; b = 0.0374,
//   0.219, 1.824; c = 0.1514, 0.398, 2.190).  The albedo is not stored:
//   compute b/c (= 0.247, 0.550, 0.833).  Mobley's table itself was not
//   seen, only these transcriptions of it.
struct PetzoldWaterIops {
    const char* name;
    double a;  // [1/m]
    double b;  // [1/m]
    double c;  // [1/m]
};
inline constexpr PetzoldWaterIops kPetzoldClearOcean{"clear ocean", 0.114, 0.0374, 0.1514};
inline constexpr PetzoldWaterIops kPetzoldCoastalOcean{"coastal ocean", 0.179, 0.219, 0.398};
inline constexpr PetzoldWaterIops kPetzoldTurbidHarbor{"turbid harbor", 0.366, 1.824, 2.190};

// "Clear ocean" vs "coastal" in the project's seed paper (Palowitch & Jaffe)
// correspond to kPetzoldClearOcean and kPetzoldCoastalOcean above; their own
// paper's numbers were not found.

}  // namespace murk::optics::tables
