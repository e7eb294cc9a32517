// Binds host-side harness code (cross-check, benchmarks) to one generated solver, chosen at compile time by
// MAGMPC_CC_PREFIX (the C prefix), MAGMPC_CC_UPPER (it in capitals) and MAGMPC_CC_HEADER ("NAME.h").
#pragma once

#include <vector>

#include "host_qp_model.h"
#include MAGMPC_CC_HEADER

#define CC_CAT2(a, b) a##b
#define CC_CAT(a, b) CC_CAT2(a, b)
#define CC(name) CC_CAT(MAGMPC_CC_PREFIX, name)
#define CCU(name) CC_CAT(MAGMPC_CC_UPPER, name)

namespace magmpc::crosscheck {

using Real = CC(_real);

/// Loads an instance into the generated solver as the board would (reference, obstacles) and solves from
/// its state. Returns the solve's error code (0 when it ran), or -1 when the data was refused.
inline int solve_generated(CC(_workspace) & ws, const Instance& in, CC(_info) & info) {
    const int N = CCU(_N);
    std::vector<Real> xr(static_cast<std::size_t>(N + 1)), yr(xr.size()), tr(xr.size());
    for (std::size_t k = 0; k < xr.size(); ++k) {
        xr[k] = static_cast<Real>(in.reference[k][0]);
        yr[k] = static_cast<Real>(in.reference[k][1]);
        tr[k] = static_cast<Real>(in.reference[k][2]);
    }
    std::vector<Real> cx, cy, r;
    for (const auto& o : in.obstacles) {
        cx.push_back(static_cast<Real>(o[0]));
        cy.push_back(static_cast<Real>(o[1]));
        r.push_back(static_cast<Real>(o[2]));
    }
    if (CC(_set_reference)(&ws, xr.data(), yr.data(), tr.data()) != 0) return -1;
    if (CC(_set_obstacles)(&ws, static_cast<int>(cx.size()), cx.data(), cy.data(), r.data()) != 0) return -1;
    const Real state[3] = {static_cast<Real>(in.state[0]), static_cast<Real>(in.state[1]), static_cast<Real>(in.state[2])};
    return CC(_solve)(&ws, state, &info);
}

}  // namespace magmpc::crosscheck
