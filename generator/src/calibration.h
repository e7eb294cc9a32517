// Measured unit-current field maps (the MFG-100 format of shared/calibration/mfg-100/README.md) and the
// smooth model the generated code evaluates: per coil and field component a polynomial of total degree D in
// the normalised coordinates s = (p − centre) / half-width, fitted by least squares.
//
// Why a fitted polynomial and not tricubic interpolation of the grid on the board: on the MFG-100 data the
// degree-6 fit reproduces held-out grid points to 2e-5 of the centre field (the files carry 5 significant
// digits) with 84 coefficients per component, 8 KB of flash for 8 coils in float32, against 128 KB of grid
// data for an interpolant; its gradient is analytic and smooth everywhere. BENCHMARKS.md has the table.
#pragma once

#include <array>
#include <string>
#include <vector>

namespace magmpc::gen {

struct CalibrationGrid {
    std::string file;
    std::array<int, 3> n{};             ///< points along x, y, z
    std::array<double, 3> lo{}, hi{};   ///< m
    /// Unit-current field (T/A) at grid index (ix, iy, iz), stored at (ix·ny + iy)·nz + iz.
    std::vector<std::array<double, 3>> field;
    std::array<double, 3> point(int ix, int iy, int iz) const;
    const std::array<double, 3>& at(int ix, int iy, int iz) const {
        return field[static_cast<std::size_t>((ix * n[1] + iy) * n[2] + iz)];
    }
};

/// Reads one calibration file; every defect is a SpecError naming the file and line. `text` receives the
/// file's bytes.
CalibrationGrid read_calibration(const std::string& path, std::string* text = nullptr);

/// Held-out error of one degree: interior points on the odd sublattice ((ix+iy+iz) odd) are left out of the
/// fit and predicted; errors relative to the largest centre field of the coils.
struct DegreeError {
    int degree;
    double rms_rel;
    double max_rel;
};

struct FieldFit {
    int degree = 0;
    int terms = 0;
    std::array<double, 3> center{}, half{};
    /// coef[coil][component][term], terms in the runtime's order: i (x power) outermost, then j, then k.
    std::vector<std::array<std::vector<double>, 3>> coef;
    std::vector<DegreeError> heldout;  ///< every degree tried
    double fit_rms_rel = 0, fit_max_rel = 0;  ///< of the final fit (all points) against the data
};

int polynomial_terms(int degree);

/// Fits the grids (same axes) with the given degree, or — degree 0 — the smallest degree in 2..8 whose
/// held-out max error is within 10 % of the best one. Held-out errors are reported for every degree.
FieldFit fit_field(const std::vector<CalibrationGrid>& grids, int degree);

/// Evaluates the fit: unit-current field of `coil` at p, and its Jacobian d[i][j] = ∂B_i/∂p_j.
void evaluate_fit(const FieldFit& fit, int coil, const std::array<double, 3>& p, std::array<double, 3>& b,
                  std::array<std::array<double, 3>, 3>* jacobian = nullptr);

}  // namespace magmpc::gen
