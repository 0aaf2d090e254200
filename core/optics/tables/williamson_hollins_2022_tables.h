// Williamson & Hollins (2022): a and b from measurements for six Jerlov water
// types (IB, II, III, 1C, 3C, 5C), 400-700 nm at 5 nm, for murk.
//
// Restored from murk's own earlier transcription (git c8aec58,
// core/optics/tables/jerlov_iop_tables.h, Part 2), split by source.
//
// Conventions: a, b in 1/m, TOTAL coefficients (pure water included: the
// paper's a = a_w + a_Chl + a_CDOM with Buiteveld et al. 1994 pure water, its
// b the two-component Haltrin model with the water term 0.00583 (400/l)^4.322).
// Per-type arrays are aligned with kWH2022WavelengthsNm.  Values as stored in
// the authors' spreadsheet; nothing fitted or smoothed by murk.
//
// The two papers disagree: on 400-700 nm S&M's b is 0.38-5.2 times W&H's (IB
// lower, III up to 5x higher) and S&M's a 0.35-1.6 times W&H's.  Do not mix a
// from one with b from the other.
//
// Transcription route: read from github.com/tishibashi-cpu/jerlov (Apache
// License 2.0, Copyright 2026 T. Ishibashi), which took them from the Dstl
// figshare dataset doi:10.6084/m9.figshare.20290782 (Version 3), (c) Crown
// copyright 2022, Dstl, Open Government Licence v3.0 ("Contains public sector
// information licensed under the Open Government Licence v3.0.").
#pragma once

namespace murk::optics::tables {

// ===========================================================================
// Williamson & Hollins (2022): measured-data a and b, 6 types.
// ===========================================================================
//
// Source: C. A. Williamson and R. C. Hollins, "Measured inherent optical
//   properties of Jerlov water types," Applied Optics 61, 9951-9961
//   (2022), doi:10.1364/AO.470464.  Printed as Table 7 (a and b, 300-800 nm
//   every 10 nm, 3 significant figures); the values here come from the 1 nm
//   spreadsheet behind it, sheet "a,b JIB-5C" of
//   20221121-Dstl_MIOP_analysis_v3.xlsx in the Dstl dataset
//   doi:10.6084/m9.figshare.20290782 (Version 3).
// Where read: tishibashi-cpu/jerlov, uwlight/data/williamson2022_iop.csv
//   (commit 17bbc640142ab55cde940fea4e8b206fc370cb18), sampled here every
//   5 nm, 400-700 nm.  Points on the 10 nm grid are Table 7 values (the
//   repository reports all 612 cells of Table 7 equal to the spreadsheet to
//   3 s.f.; 48 of them at 400/500/600/700 nm were re-checked for this file
//   and match exactly); the 5 nm midpoints (405, 415, ...) exist only in the
//   spreadsheet.
// Licence: data (c) Crown copyright 2022, Dstl, Open Government Licence v3.0
//   (attribution: "Contains public sector information licensed under the
//   Open Government Licence v3.0"); transcription Apache-2.0.
// What the numbers are: smooth spectra fitted (bio-optical absorption model
//   a = a_w + a_Chl + a_CDOM with Buiteveld et al. 1994 pure water; the same
//   two-component Haltrin scattering model as Solonenko & Mobley, with Haltrin's
//   constants 0.00583 / 1.1513 / 0.3411) to campaign-averaged MEASURED a and
//   b, the campaigns being assigned to Jerlov types from their measured K_d
//   (archive data; DATA.md s. 10 points to the World-wide Ocean Optics
//   Database).  Measured points exist only from 412 to 715 nm: the 400, 405
//   and 410 nm entries below are model extrapolation.  Types I, IA, 7C, 9C
//   are absent (too few campaigns).
// Phase function / b_b: none.  The paper gives a and b only; the repository
//   shows (DATA.md s. 10) that b_b cannot be derived from either paper's
//   particle concentrations (the two routes differ by 4-31x at 550 nm), so a
//   b_b/b must be supplied by the caller.
// Wavelength grid [nm]:
inline constexpr double kWH2022WavelengthsNm[] = {
    400.0, 405.0, 410.0, 415.0, 420.0, 425.0, 430.0, 435.0, 440.0, 445.0,
    450.0, 455.0, 460.0, 465.0, 470.0, 475.0, 480.0, 485.0, 490.0, 495.0,
    500.0, 505.0, 510.0, 515.0, 520.0, 525.0, 530.0, 535.0, 540.0, 545.0,
    550.0, 555.0, 560.0, 565.0, 570.0, 575.0, 580.0, 585.0, 590.0, 595.0,
    600.0, 605.0, 610.0, 615.0, 620.0, 625.0, 630.0, 635.0, 640.0, 645.0,
    650.0, 655.0, 660.0, 665.0, 670.0, 675.0, 680.0, 685.0, 690.0, 695.0,
    700.0,
};
static_assert(sizeof(kWH2022WavelengthsNm) / sizeof(double) == 61);
inline constexpr const char* kWH2022TypeNames[6] = {"IB", "II", "III", "1C", "3C", "5C"};

// --- Jerlov IB (Williamson & Hollins 2022) ---
inline constexpr double kWH2022A_IB[] = {
    0.0448, 0.044, 0.0436, 0.0433, 0.043, 0.0428, 0.0426, 0.0426, 0.0423, 0.0416,
    0.0407, 0.0398, 0.039, 0.0383, 0.0376, 0.0372, 0.037, 0.037, 0.0373, 0.038,
    0.0398, 0.0426, 0.0459, 0.0494, 0.0515, 0.0516, 0.0519, 0.0546, 0.0572, 0.0607,
    0.0655, 0.0701, 0.073, 0.0763, 0.0811, 0.0888, 0.1, 0.117, 0.14, 0.168,
    0.227, 0.256, 0.273, 0.279, 0.285, 0.291, 0.299, 0.306, 0.314, 0.324,
    0.335, 0.35, 0.383, 0.409, 0.417, 0.425, 0.436, 0.453, 0.478, 0.517,
    0.573,
};
inline constexpr double kWH2022B_IB[] = {
    0.144, 0.143, 0.142, 0.141, 0.14, 0.139, 0.138, 0.137, 0.136, 0.135,
    0.135, 0.134, 0.133, 0.132, 0.132, 0.131, 0.13, 0.13, 0.129, 0.128,
    0.128, 0.127, 0.127, 0.126, 0.125, 0.125, 0.124, 0.124, 0.123, 0.123,
    0.122, 0.122, 0.121, 0.121, 0.12, 0.12, 0.12, 0.119, 0.119, 0.118,
    0.118, 0.117, 0.117, 0.117, 0.116, 0.116, 0.116, 0.115, 0.115, 0.114,
    0.114, 0.114, 0.113, 0.113, 0.113, 0.112, 0.112, 0.112, 0.111, 0.111,
    0.111,
};
static_assert(sizeof(kWH2022A_IB) == sizeof(kWH2022WavelengthsNm));
static_assert(sizeof(kWH2022B_IB) == sizeof(kWH2022WavelengthsNm));

// --- Jerlov II (Williamson & Hollins 2022) ---
inline constexpr double kWH2022A_II[] = {
    0.0745, 0.0728, 0.0717, 0.0707, 0.0697, 0.0686, 0.0678, 0.067, 0.066, 0.0643,
    0.0623, 0.0605, 0.0588, 0.0572, 0.0557, 0.0544, 0.0534, 0.0527, 0.0522, 0.052,
    0.0529, 0.0548, 0.0572, 0.06, 0.0615, 0.0609, 0.0607, 0.0629, 0.065, 0.0681,
    0.0724, 0.0766, 0.0792, 0.0822, 0.0867, 0.0941, 0.105, 0.122, 0.145, 0.172,
    0.231, 0.26, 0.277, 0.283, 0.288, 0.295, 0.303, 0.309, 0.318, 0.327,
    0.338, 0.353, 0.386, 0.413, 0.422, 0.429, 0.44, 0.457, 0.481, 0.519,
    0.575,
};
inline constexpr double kWH2022B_II[] = {
    0.209, 0.207, 0.206, 0.204, 0.203, 0.202, 0.2, 0.199, 0.198, 0.197,
    0.195, 0.194, 0.193, 0.192, 0.191, 0.19, 0.189, 0.188, 0.187, 0.186,
    0.185, 0.184, 0.183, 0.182, 0.181, 0.181, 0.18, 0.179, 0.178, 0.177,
    0.177, 0.176, 0.175, 0.174, 0.174, 0.173, 0.172, 0.172, 0.171, 0.17,
    0.17, 0.169, 0.168, 0.168, 0.167, 0.167, 0.166, 0.166, 0.165, 0.164,
    0.164, 0.163, 0.163, 0.162, 0.162, 0.161, 0.161, 0.16, 0.16, 0.159,
    0.159,
};
static_assert(sizeof(kWH2022A_II) == sizeof(kWH2022WavelengthsNm));
static_assert(sizeof(kWH2022B_II) == sizeof(kWH2022WavelengthsNm));

// --- Jerlov III (Williamson & Hollins 2022) ---
inline constexpr double kWH2022A_III[] = {
    0.13, 0.128, 0.128, 0.128, 0.127, 0.125, 0.125, 0.123, 0.121, 0.116,
    0.112, 0.107, 0.104, 0.101, 0.0978, 0.0941, 0.0911, 0.0886, 0.0867, 0.0847,
    0.0835, 0.0831, 0.0835, 0.0842, 0.0841, 0.0821, 0.0806, 0.0815, 0.0825, 0.0846,
    0.0878, 0.0908, 0.0922, 0.0944, 0.0983, 0.105, 0.116, 0.133, 0.156, 0.183,
    0.241, 0.27, 0.287, 0.294, 0.3, 0.307, 0.314, 0.321, 0.33, 0.339,
    0.351, 0.367, 0.402, 0.433, 0.445, 0.454, 0.462, 0.474, 0.492, 0.527,
    0.581,
};
inline constexpr double kWH2022B_III[] = {
    0.324, 0.323, 0.321, 0.319, 0.318, 0.316, 0.315, 0.313, 0.312, 0.311,
    0.309, 0.308, 0.307, 0.305, 0.304, 0.303, 0.302, 0.3, 0.299, 0.298,
    0.297, 0.296, 0.295, 0.294, 0.293, 0.292, 0.291, 0.29, 0.289, 0.288,
    0.287, 0.286, 0.285, 0.284, 0.283, 0.282, 0.281, 0.281, 0.28, 0.279,
    0.278, 0.277, 0.277, 0.276, 0.275, 0.274, 0.274, 0.273, 0.272, 0.271,
    0.271, 0.27, 0.269, 0.269, 0.268, 0.267, 0.267, 0.266, 0.265, 0.265,
    0.264,
};
static_assert(sizeof(kWH2022A_III) == sizeof(kWH2022WavelengthsNm));
static_assert(sizeof(kWH2022B_III) == sizeof(kWH2022WavelengthsNm));

// --- Jerlov 1C (Williamson & Hollins 2022) ---
inline constexpr double kWH2022A_1C[] = {
    0.186, 0.182, 0.181, 0.179, 0.176, 0.171, 0.17, 0.167, 0.163, 0.155,
    0.148, 0.141, 0.137, 0.131, 0.127, 0.121, 0.116, 0.113, 0.11, 0.106,
    0.104, 0.102, 0.101, 0.101, 0.1, 0.0972, 0.0948, 0.0949, 0.0952, 0.0966,
    0.0988, 0.101, 0.101, 0.103, 0.106, 0.113, 0.124, 0.14, 0.163, 0.19,
    0.248, 0.277, 0.294, 0.301, 0.307, 0.314, 0.322, 0.329, 0.338, 0.347,
    0.359, 0.376, 0.413, 0.446, 0.461, 0.47, 0.477, 0.486, 0.501, 0.533,
    0.585,
};
inline constexpr double kWH2022B_1C[] = {
    0.474, 0.472, 0.47, 0.468, 0.466, 0.464, 0.462, 0.461, 0.459, 0.457,
    0.455, 0.454, 0.452, 0.451, 0.449, 0.447, 0.446, 0.444, 0.443, 0.442,
    0.44, 0.439, 0.437, 0.436, 0.435, 0.433, 0.432, 0.431, 0.429, 0.428,
    0.427, 0.426, 0.425, 0.423, 0.422, 0.421, 0.42, 0.419, 0.418, 0.417,
    0.416, 0.415, 0.413, 0.412, 0.411, 0.41, 0.409, 0.408, 0.407, 0.406,
    0.405, 0.404, 0.404, 0.403, 0.402, 0.401, 0.4, 0.399, 0.398, 0.397,
    0.396,
};
static_assert(sizeof(kWH2022A_1C) == sizeof(kWH2022WavelengthsNm));
static_assert(sizeof(kWH2022B_1C) == sizeof(kWH2022WavelengthsNm));

// --- Jerlov 3C (Williamson & Hollins 2022) ---
inline constexpr double kWH2022A_3C[] = {
    0.236, 0.234, 0.235, 0.234, 0.233, 0.228, 0.228, 0.224, 0.22, 0.209,
    0.2, 0.191, 0.186, 0.18, 0.174, 0.166, 0.16, 0.155, 0.152, 0.147,
    0.144, 0.141, 0.139, 0.137, 0.136, 0.132, 0.128, 0.127, 0.127, 0.127,
    0.128, 0.128, 0.127, 0.127, 0.13, 0.136, 0.146, 0.162, 0.185, 0.211,
    0.268, 0.297, 0.314, 0.321, 0.328, 0.335, 0.343, 0.35, 0.358, 0.367,
    0.379, 0.397, 0.437, 0.474, 0.493, 0.503, 0.508, 0.511, 0.521, 0.548,
    0.598,
};
inline constexpr double kWH2022B_3C[] = {
    0.713, 0.71, 0.707, 0.705, 0.702, 0.699, 0.696, 0.694, 0.691, 0.689,
    0.686, 0.684, 0.681, 0.679, 0.677, 0.675, 0.672, 0.67, 0.668, 0.666,
    0.664, 0.662, 0.66, 0.658, 0.656, 0.654, 0.652, 0.65, 0.648, 0.646,
    0.644, 0.643, 0.641, 0.639, 0.637, 0.636, 0.634, 0.632, 0.631, 0.629,
    0.627, 0.626, 0.624, 0.623, 0.621, 0.62, 0.618, 0.617, 0.615, 0.614,
    0.612, 0.611, 0.609, 0.608, 0.607, 0.605, 0.604, 0.602, 0.601, 0.6,
    0.599,
};
static_assert(sizeof(kWH2022A_3C) == sizeof(kWH2022WavelengthsNm));
static_assert(sizeof(kWH2022B_3C) == sizeof(kWH2022WavelengthsNm));

// --- Jerlov 5C (Williamson & Hollins 2022) ---
inline constexpr double kWH2022A_5C[] = {
    0.469, 0.453, 0.441, 0.428, 0.414, 0.395, 0.388, 0.372, 0.359, 0.334,
    0.313, 0.295, 0.283, 0.27, 0.258, 0.243, 0.23, 0.22, 0.213, 0.205,
    0.199, 0.193, 0.188, 0.184, 0.18, 0.174, 0.169, 0.165, 0.163, 0.161,
    0.159, 0.157, 0.152, 0.15, 0.151, 0.156, 0.166, 0.181, 0.203, 0.228,
    0.285, 0.314, 0.333, 0.341, 0.349, 0.357, 0.365, 0.373, 0.382, 0.39,
    0.402, 0.423, 0.47, 0.517, 0.545, 0.557, 0.558, 0.553, 0.552, 0.57,
    0.614,
};
inline constexpr double kWH2022B_5C[] = {
    1.32, 1.31, 1.31, 1.3, 1.3, 1.29, 1.29, 1.28, 1.28, 1.27,
    1.27, 1.27, 1.26, 1.26, 1.25, 1.25, 1.24, 1.24, 1.24, 1.23,
    1.23, 1.23, 1.22, 1.22, 1.21, 1.21, 1.21, 1.2, 1.2, 1.2,
    1.19, 1.19, 1.19, 1.18, 1.18, 1.18, 1.17, 1.17, 1.17, 1.17,
    1.16, 1.16, 1.16, 1.15, 1.15, 1.15, 1.15, 1.14, 1.14, 1.14,
    1.13, 1.13, 1.13, 1.13, 1.12, 1.12, 1.12, 1.12, 1.11, 1.11,
    1.11,
};
static_assert(sizeof(kWH2022A_5C) == sizeof(kWH2022WavelengthsNm));
static_assert(sizeof(kWH2022B_5C) == sizeof(kWH2022WavelengthsNm));

// Per-type lookup, in the order of kWH2022TypeNames.
inline constexpr const double* kWH2022A[6] = {
    kWH2022A_IB, kWH2022A_II, kWH2022A_III, kWH2022A_1C, kWH2022A_3C, kWH2022A_5C,
};
inline constexpr const double* kWH2022B[6] = {
    kWH2022B_IB, kWH2022B_II, kWH2022B_III, kWH2022B_1C, kWH2022B_3C, kWH2022B_5C,
};

}  // namespace murk::optics::tables
