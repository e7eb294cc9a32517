/*
 * magmpc runtime, ADMM: the primal infeasibility certificate (as OSQP: the dual iterate's step between two
 * checks converges to a Farkas certificate when the hard constraints cannot be met).
 */
#ifndef MAGMPC_ADMM_INFEASIBILITY_H
#define MAGMPC_ADMM_INFEASIBILITY_H

#include "magmpc/admm/residuals.h"

/* Normalised infeasibility-certificate tolerance: in float32 the dual step is the difference of two growing
   iterates and keeps only a few digits, so its residual floor is higher. */
#if MAGMPC_REAL_IS_FLOAT
#define MAGMPC_INFEASIBILITY_TOL MAGMPC_R(1e-4)
#else
#define MAGMPC_INFEASIBILITY_TOL MAGMPC_R(1e-5)
#endif

/* Support term of one row at dy: hi·dy for dy > 0, lo·dy for dy < 0. dy has been through
   magmpc_admm_certificate_sign, so the bound it multiplies is finite. */
static magmpc_real magmpc_admm_support(magmpc_real lo, magmpc_real hi, magmpc_real dy) {
    if (dy > MAGMPC_R(0.0)) return hi * dy;
    if (dy < MAGMPC_R(0.0)) return lo * dy;
    return MAGMPC_R(0.0);
}


/* dy with the components that would need an infinite bound set to 0. */
static magmpc_real magmpc_admm_certificate_sign(magmpc_real lo, magmpc_real hi, magmpc_real dy) {
    if (dy > MAGMPC_R(0.0) && hi >= MAGMPC_INFINITY_BOUND) return MAGMPC_R(0.0);
    if (dy < MAGMPC_R(0.0) && lo <= -MAGMPC_INFINITY_BOUND) return MAGMPC_R(0.0);
    return dy;
}


/*
 * Farkas test on the last dual step dy (hard rows only): Cᵀdy + Gᵀν = 0 for the dynamics' ν (the adjoint
 * recursion), and support(dy) + ν-term < 0 prove that no input sequence meets the hard constraints. gu, gx:
 * scratch of N·NU and N·NX entries.
 */
static int magmpc_admm_primal_infeasible(MAGMPC_WS_T* w, const magmpc_qp_costs* c, magmpc_real* gu, magmpc_real* gx) {
    enum { N = MAGMPC_N, NX = MAGMPC_NX, NCU = MAGMPC_NCU, NCX = MAGMPC_NCX };
    magmpc_real lambda1[NX];
    magmpc_real a0x0[NX];
    magmpc_real norm = MAGMPC_R(0.0);
    magmpc_real support = MAGMPC_R(0.0);
    magmpc_real residual;
    int k, r, i;
    /* Multipliers of the wrong sign for a side without a bound cannot be part of a certificate: drop them
       (the projected dy is as valid a candidate, and noise of that sign would otherwise void the test). */
    for (k = 0; k < N; ++k) {
        for (r = 0; r < NCU; ++r) {
            const magmpc_real dy = c->soft_u[r] > MAGMPC_R(0.0) ? MAGMPC_R(0.0) : w->iterate.yu[k][r] - w->certificate.yu[k][r];
            w->certificate.yu[k][r] = magmpc_admm_certificate_sign(w->qp.lu[k][r], w->qp.uu[k][r], dy);
        }
        for (r = 0; r < NCX; ++r) {
            const magmpc_real dy = c->soft_x[r] > MAGMPC_R(0.0) ? MAGMPC_R(0.0) : w->iterate.yx[k][r] - w->certificate.yx[k][r];
            w->certificate.yx[k][r] = magmpc_admm_certificate_sign(w->qp.lx[k][r], w->qp.ux[k][r], dy);
        }
    }
    for (k = 0; k < N; ++k) {
        norm = magmpc_max(norm, magmpc_max(magmpc_norm_inf(NCU, w->certificate.yu[k]), magmpc_norm_inf(NCX, w->certificate.yx[k])));
        for (r = 0; r < NCU; ++r) support += magmpc_admm_support(w->qp.lu[k][r], w->qp.uu[k][r], w->certificate.yu[k][r]);
        for (r = 0; r < NCX; ++r)
            if (!magmpc_qp_is_ellipsoid_row(k, r)) support += magmpc_admm_support(w->qp.lx[k][r], w->qp.ux[k][r], w->certificate.yx[k][r]);
    }
    if (MAGMPC_ELLIPSOID_COUNT > 0) {
        /* The ball's support function: sup over ‖v‖ ≤ radius of dyᵀv = radius·‖dy‖. */
        magmpc_real norm2 = MAGMPC_R(0.0);
        for (r = 0; r < MAGMPC_ELLIPSOID_COUNT; ++r) norm2 += w->certificate.yx[N - 1][MAGMPC_ELLIPSOID_FIRST + r] * w->certificate.yx[N - 1][MAGMPC_ELLIPSOID_FIRST + r];
        support += c->ellipsoid_radius * MAGMPC_SQRT(norm2);
    }
#if MAGMPC_CROSS
    /* a coupled row of stage 0 holds F u_0 within its bounds moved by E_0 x_0 (data) */
    for (r = MAGMPC_COUPLED_U_FIRST; r < NCU; ++r) {
        magmpc_real e = MAGMPC_R(0.0);
        for (i = 0; i < NX; ++i) e += MAGMPC_QP_E(w, 0, r)[i] * w->qp.x0[i];
        support -= e * w->certificate.yu[0][r];
    }
#endif
    if (!(norm > MAGMPC_R(0.0))) return 0;
    magmpc_qp_ct(w, &w->certificate.yu[0][0], &w->certificate.yx[0][0], gu, gx);
    residual = magmpc_qp_reduced_gradient(w, gu, gx, lambda1, 0);
    /* x_1 = A_0 x_0 + B_0 u_0: the dynamics' right-hand side enters through λ_1 (ν_0 = −λ_1). */
    magmpc_mv(NX, NX, &w->qp.A[0][0][0], w->qp.x0, a0x0);
    for (i = 0; i < NX; ++i) support -= a0x0[i] * lambda1[i];
    return residual <= MAGMPC_INFEASIBILITY_TOL * norm && support < -MAGMPC_INFEASIBILITY_TOL * norm;
}

#endif /* MAGMPC_ADMM_INFEASIBILITY_H */
