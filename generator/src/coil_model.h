// The coil system's actuation matrix A(p) in double precision, at design time: for the row normalisation
// emitted into the generated code and the conditioning the manifest reports.
#pragma once

#include <Eigen/Dense>
#include <array>

#include "coil_spec.h"

namespace magmpc::gen {

/// 8 × count: rows Bx, By, Bz, ∂Bx/∂x, ∂Bx/∂y, ∂Bx/∂z, ∂By/∂y, ∂By/∂z per ampere of each coil.
Eigen::MatrixXd actuation_matrix(const CoilSpec& c, const std::array<double, 3>& p);

/// Rows the mapping mode satisfies (3 or 8).
int mapping_rows(const CoilSpec& c);

/// Per-row weights: the relative weight of the group over the RMS of its entries at the workspace centre.
std::array<double, 8> row_weights(const CoilSpec& c);

/// Condition number of the weighted mapping rows at the 27 corners, edge and face midpoints and centre of
/// the workspace: the worst one, and where.
struct Conditioning {
    double centre;
    double worst;
    std::array<double, 3> worst_at;
};
Conditioning conditioning(const CoilSpec& c);

}  // namespace magmpc::gen
