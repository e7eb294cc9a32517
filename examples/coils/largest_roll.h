// The largest rotating field a coil system holds over a whole turn at one position, solved on the host as a
// second-order cone programme by a barrier method (Newton steps on the cone's logarithmic barrier, Eigen,
// double) — a different method from the board's (Lawson's re-weighted least squares, magmpc/coils/roll.h), so
// that the board's amplitude can be judged against it.
//
//   maximise s  over I0, Ic, Is
//   subject to  A I0 = y0,  A Ic = s·yc,  A Is = s·ys,  |I0_e| + √(Ic_e² + Is_e²) ≤ limit_e  for every coil e,
//
// with A the mapping rows per ampere (3 field rows, or 8 with the gradient's), y0 what cancels the offset, yc
// and ys the turn's two field directions at the requested amplitude. I(φ) = I0 + cos φ Ic + sin φ Is then
// stays within every limit at every phase, and s is the fraction of the request held.
#pragma once

#include <Eigen/Dense>

namespace magmpc::field_model {

struct LargestRoll {
    bool ok = false;     ///< false: no turn fits (the offset's currents alone break a limit) or A lost rank
    double scale = 0;    ///< the optimum s (not capped at 1)
    double gap = 0;      ///< certified: the optimum is within [scale, scale + gap]
    int newton_steps = 0;
    Eigen::VectorXd I0, Ic, Is;
};

/// move_offset_currents: false holds I0 at the given i0 (which must satisfy A i0 = y0: the board's choice),
/// true lets it move in the null space too (the problem as stated above).
LargestRoll largest_roll(const Eigen::MatrixXd& A, const Eigen::VectorXd& yc, const Eigen::VectorXd& ys,
                         const Eigen::VectorXd& i0, const Eigen::VectorXd& limit, bool move_offset_currents);

}  // namespace magmpc::field_model
