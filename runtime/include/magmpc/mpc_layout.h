/*
 * magmpc runtime: what a generated header needs from the runtime, independent of precision — the ABI
 * version, the solve status codes, the model kinds, and the solver workspace as a table of fields grouped by
 * owner. The generator reads the same table (and the ABI number) from this header to compute the sizes its
 * manifest states; every generated .c asserts them against sizeof.
 */
#ifndef MAGMPC_MPC_LAYOUT_H
#define MAGMPC_MPC_LAYOUT_H

/* ABI version of the runtime's instantiation interface; generated headers check it. */
#define MAGMPC_RUNTIME_ABI 9

/* "No bound": a bound at or beyond this magnitude is none. The one home of the number: the runtime's
   MAGMPC_INFINITY_BOUND (magmpc/real.h), the generator's bounds and the generated <PREFIX>_NO_BOUND. */
#define MAGMPC_NO_BOUND 1e30

/* Return codes of every API call (the generated <PREFIX>_OK, <PREFIX>_ERROR_* are these), apart from the
   solve's outcome in info.status. */
#define MAGMPC_OK 0
#define MAGMPC_ERROR_BAD_INPUT (-1)    /* a NULL pointer, a NaN/Inf, a value out of its range */
#define MAGMPC_ERROR_NO_REFERENCE (-2) /* unicycle: solve called before set_reference */
#define MAGMPC_ERROR_NO_DYNAMICS (-2)  /* ltv: solve called before set_dynamics */

/* Solve outcomes (the generated <PREFIX>_STATUS_* values are these). */
#define MAGMPC_STATUS_SOLVED 0
#define MAGMPC_STATUS_SOLVED_INACCURATE 1
#define MAGMPC_STATUS_MAX_ITERATIONS 2
#define MAGMPC_STATUS_PRIMAL_INFEASIBLE 3
#define MAGMPC_STATUS_BAD_INPUT 4
#define MAGMPC_STATUS_NUMERICAL_ERROR 5
#define MAGMPC_STATUS_NOT_SOLVED 6

/* The model a generated solver was made for (its header's <PREFIX>_MODEL). */
#define MAGMPC_MODEL_UNICYCLE 1
#define MAGMPC_MODEL_LTV 2
#define MAGMPC_MODEL_LTI 3

/* The solver method of a generated solver (its header's <PREFIX>_METHOD). */
#define MAGMPC_METHOD_ADMM 1
#define MAGMPC_METHOD_IPM 2

/*
 * Field tables. A table lists fields as field_(type, name, extent) — extent the bracketed array dimensions,
 * empty for a scalar — inside groups group_(struct|union, name, fields). C declares them with
 * MAGMPC_DECLARE_FIELD / MAGMPC_DECLARE_GROUP; the generator evaluates the same table for its sizes.
 */
#define MAGMPC_DECLARE_FIELD(type, name, extent) type name extent;
#define MAGMPC_DECLARE_GROUP(kind, name, fields) kind { fields } name;

/* The groups every solver of the stage-wise QP has (magmpc/qp/problem.h, magmpc/qp/riccati.h):
 *   qp        the problem data of this solve (written by the model's builder, read by the solver); its linear
 *             cost terms q, r exist per stage when the instance has them (NQ = N, MAGMPC_LINEAR_COST), else
 *             NQ = 1 and they are never read; E couples a stage's input rows to its
 *             start state x_k (rows C x_k + D u_k) when the instance has cross terms (NE = N·NCU·NX, stage by
 *             stage and row by row: MAGMPC_QP_E of magmpc/qp/problem.h; MAGMPC_CROSS), else NE = 1, never read;
 *   scratch   free between iterations: the Riccati step's solution and its backward pass, or, during a
 *             check, the gradients of the residuals (the two never live at once);
 *   factors   the Riccati factors of the step for the current row weights. */
#define MAGMPC_QP_GROUPS(group_, field_, real, N, NX, NU, NCU, NCX, NQ, NE)                                          \
    group_(struct, qp,                                                                                       \
           field_(real, A, [N][NX][NX]) field_(real, B, [N][NX][NU]) field_(real, x0, [NX])                  \
           field_(real, F, [N][NCU][NU]) field_(real, lu, [N][NCU]) field_(real, uu, [N][NCU])               \
           field_(real, G, [N][NCX][NX]) field_(real, lx, [N][NCX]) field_(real, ux, [N][NCX])               \
           field_(real, q, [NQ][NX]) field_(real, r, [NQ][NU]) field_(real, E, [NE]))                 \
    group_(union, scratch,                                                                                   \
           group_(struct, step,                                                                              \
                  field_(real, u, [N][NU]) field_(real, x, [N][NX]) field_(real, d, [N][NU])                 \
                  field_(real, s, [N][NX]))                                                                  \
           group_(struct, grad,                                                                              \
                  field_(real, gu, [N][NU]) field_(real, gx, [N][NX]) field_(real, hu, [N][NU])              \
                  field_(real, hx, [N][NX])))                                                                \
    group_(struct, factors,                                                                                  \
           field_(real, S, [N][NX][NX]) field_(real, K, [N][NU][NX]) field_(real, L, [N][NU][NU])            \
           field_(real, weight_u, [N][NCU]) field_(real, weight_x, [N][NCX]))

/*
 * The ADMM solver's storage, by owner: the QP groups above, and
 *   iterate   the primal z = (u, x), splitting v and dual y with the penalty ρ: kept between solves (warm start);
 *   certificate  the dual iterate of the last check (its difference is the infeasibility certificate);
 *   scaling   the diagonal preconditioner D of the states and inputs (unused without);
 *   polish    the ADMM iterate and the rows' bounds, kept while an active set is tried.
 */
#define MAGMPC_ADMM_TABLE(group_, field_, real, N, NX, NU, NCU, NCX, NQ, NE)                                         \
    MAGMPC_QP_GROUPS(group_, field_, real, N, NX, NU, NCU, NCX, NQ, NE)                                              \
    group_(struct, iterate,                                                                                  \
           field_(real, u, [N][NU]) field_(real, x, [N][NX]) field_(real, vu, [N][NCU])                      \
           field_(real, vx, [N][NCX]) field_(real, yu, [N][NCU]) field_(real, yx, [N][NCX])                  \
           field_(real, rho, ) field_(int, warm, ))                                                          \
    group_(struct, certificate, field_(real, yu, [N][NCU]) field_(real, yx, [N][NCX]))                      \
    group_(struct, scaling, field_(real, x, [NX]) field_(real, u, [NU]))                                     \
    group_(struct, polish,                                                                                   \
           field_(real, u, [N][NU]) field_(real, x, [N][NX]) field_(real, yu, [N][NCU])                      \
           field_(real, yx, [N][NCX]) field_(real, lu, [N][NCU]) field_(real, uu, [N][NCU])                  \
           field_(real, lx, [N][NCX]) field_(real, ux, [N][NCX]))

/*
 * The interior-point solver's storage: the QP groups above, and
 *   iterate   the primal z = (u, x) and, per constraint row, its interior-point variables (the elastic slack t,
 *             the slacks and multipliers of its lower and upper sides, the multiplier of t ≥ 0: the last index,
 *             MAGMPC_IPM_T .. MAGMPC_IPM_Z_T), with the barrier parameter μ; kept between solves (warm start);
 *   rows      per row, what one iteration needs after it linearised the row (residuals, ratios, the e terms:
 *             magmpc/ipm/rows.h) and the row's step (Δv, Δt), at the indices MAGMPC_IPM_R_LO .. MAGMPC_IPM_DT;
 *   gradient  the Lagrangian's gradient of the iterate (gu, gx);
 *   refine    the corrector's linear terms and a copy of its step, for the refinement of its Riccati solve;
 *   scale     this solve's scales (magmpc/ipm/scale.h): the step's regularisation per component (and how often
 *             it was raised), the factor on the elastic weights, the problem's cost and multiplier scales.
 */
#define MAGMPC_IPM_ROW_VARIABLES 6
#define MAGMPC_IPM_T 0     /* elastic slack t ≥ 0 (soft rows; hard state rows with a large weight) */
#define MAGMPC_IPM_S_LO 1  /* slack of the lower side: c z − lo + t */
#define MAGMPC_IPM_S_HI 2  /* slack of the upper side: hi − c z + t */
#define MAGMPC_IPM_Z_LO 3  /* multipliers of the sides */
#define MAGMPC_IPM_Z_HI 4
#define MAGMPC_IPM_Z_T 5   /* the multiplier z_t of t ≥ 0 — for an elastic (hard) row w − z_t instead, moderate where
                              z_t is near its large weight, so that t's dual residual w − z_lo − z_hi − z_t keeps its
                              digits (a soft row's z_t goes to 0 when it is violated, and keeps them as it is) */
#define MAGMPC_IPM_R_LO 0      /* primal residuals of the sides, dual residual of t */
#define MAGMPC_IPM_R_HI 1
#define MAGMPC_IPM_R_T 2
#define MAGMPC_IPM_D_LO 3      /* multiplier / slack of each side */
#define MAGMPC_IPM_D_HI 4
#define MAGMPC_IPM_D_T 5
#define MAGMPC_IPM_INV_D_SUM 6 /* 1 / (D_lo + D_hi + D_t) */
#define MAGMPC_IPM_E_LO 7      /* the e terms of the current complementarity targets */
#define MAGMPC_IPM_E_HI 8
#define MAGMPC_IPM_E_T 9
#define MAGMPC_IPM_DV 10       /* the row's step: Δv = c Δz, Δt */
#define MAGMPC_IPM_DT 11
#define MAGMPC_IPM_DSDZ_LO 12  /* the predictor's Δs Δz of each side (the corrector's second-order terms) */
#define MAGMPC_IPM_DSDZ_HI 13
#define MAGMPC_IPM_DSDZ_T 14
#define MAGMPC_IPM_INV_SCALE 15 /* 1/ρ, the row's scale for this solve (magmpc/ipm/scale.h); kept while polishing */
#define MAGMPC_IPM_ROW_SCRATCH 16
/* The same scratch while polishing (magmpc/ipm/polish.h), after the iteration: */
#define MAGMPC_IPM_POLISH_MODE 0 /* MAGMPC_IPM_FREE, _ACTIVE (an equality at POLISH_B), _FIXED (multiplier ±w) */
#define MAGMPC_IPM_POLISH_Y 1    /* the row's multiplier y (z_hi − z_lo) */
#define MAGMPC_IPM_POLISH_B 2    /* the bound an active row is held at */
#define MAGMPC_IPM_POLISH_RHO_ROW 3 /* an active row's penalty */
#define MAGMPC_IPM_POLISH_GAP 4     /* its last |c z − b| / ρ */
#define MAGMPC_IPM_POLISH_D 5       /* c z − b at the current point (summed wide, then rounded) */
#define MAGMPC_IPM_TABLE(group_, field_, real, N, NX, NU, NCU, NCX, NQ, NE)                                          \
    MAGMPC_QP_GROUPS(group_, field_, real, N, NX, NU, NCU, NCX, NQ, NE)                                              \
    group_(struct, iterate,                                                                                  \
           field_(real, u, [N][NU]) field_(real, x, [N][NX])                                                 \
           field_(real, ru, [N][NCU][MAGMPC_IPM_ROW_VARIABLES])                                              \
           field_(real, rx, [N][NCX][MAGMPC_IPM_ROW_VARIABLES]) field_(real, mu, ) field_(int, warm, ))     \
    group_(struct, rows, field_(real, u, [N][NCU][MAGMPC_IPM_ROW_SCRATCH]) field_(real, x, [N][NCX][MAGMPC_IPM_ROW_SCRATCH])) \
    group_(struct, gradient, field_(real, u, [N][NU]) field_(real, x, [N][NX]))                           \
    group_(struct, refine, field_(real, rhs_u, [N][NU]) field_(real, rhs_x, [N][NX])                      \
           field_(real, keep_u, [N][NU]) field_(real, keep_x, [N][NX]))                                  \
    group_(struct, scale, field_(real, sigma_u, [NU]) field_(real, sigma_x, [NX]) field_(real, gain, )      \
           field_(real, cost, ) field_(real, dual, ) field_(int, raises, ))

/* Cost matrices and per-row exact-penalty weights of a generated solver (constant, in flash). S: the cross
   weight x_kᵀ S u_k (NS = NX with MAGMPC_CROSS, else 1 and never read). */
#define MAGMPC_QP_COSTS_TABLE(field_, real, NX, NU, NCU, NCX, NS)                                           \
    field_(real, Q, [NX][NX]) field_(real, P, [NX][NX]) field_(real, R, [NU][NU]) field_(real, S, [NS][NU])  \
    field_(real, soft_u, [NCU]) /* exact-penalty weight of each input row, 0 = hard */                       \
    field_(real, soft_x, [NCX]) /* the same for each state row */                                            \
    field_(real, ellipsoid_radius, ) /* √α of the terminal ellipsoid (unused without one) */

/* The workspace fields of each solver, for the generated workspace struct. */
#define MAGMPC_ADMM_FIELDS(real, N, NX, NU, NCU, NCX, NQ, NE) \
    MAGMPC_ADMM_TABLE(MAGMPC_DECLARE_GROUP, MAGMPC_DECLARE_FIELD, real, N, NX, NU, NCU, NCX, NQ, NE)
#define MAGMPC_IPM_FIELDS(real, N, NX, NU, NCU, NCX, NQ, NE) \
    MAGMPC_IPM_TABLE(MAGMPC_DECLARE_GROUP, MAGMPC_DECLARE_FIELD, real, N, NX, NU, NCU, NCX, NQ, NE)

#endif /* MAGMPC_MPC_LAYOUT_H */
