/*
 * magmpc runtime: what a generated header needs from the runtime, independent of precision — the ABI
 * version, the solve status codes, the model kinds, and the solver workspace as a table of fields grouped by
 * owner. The generator reads the same table (and the ABI number) from this header to compute the sizes its
 * manifest states; every generated .c asserts them against sizeof.
 */
#ifndef MAGMPC_MPC_LAYOUT_H
#define MAGMPC_MPC_LAYOUT_H

/* ABI version of the runtime's instantiation interface; generated headers check it. */
#define MAGMPC_RUNTIME_ABI 3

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

/*
 * Field tables. A table lists fields as field_(type, name, extent) — extent the bracketed array dimensions,
 * empty for a scalar — inside groups group_(struct|union, name, fields). C declares them with
 * MAGMPC_DECLARE_FIELD / MAGMPC_DECLARE_GROUP; the generator evaluates the same table for its sizes.
 */
#define MAGMPC_DECLARE_FIELD(type, name, extent) type name extent;
#define MAGMPC_DECLARE_GROUP(kind, name, fields) kind { fields } name;

/*
 * The ADMM solver's storage, by owner:
 *   qp        the problem data of this solve (written by the model's builder, read by the solver);
 *   iterate   the primal z = (u, x), splitting v and dual y with the penalty ρ: kept between solves (warm start);
 *   scratch   free between iterations: the Riccati step's z̃ and its backward pass, or, during a check, the
 *             gradients of the residuals (the two never live at once);
 *   factors   the Riccati factors of the step for the current row weights (ADMM: each row's ρ);
 *   certificate  the dual iterate of the last check (its difference is the infeasibility certificate);
 *   scaling   the diagonal preconditioner D of the states and inputs (unused without);
 *   polish    the ADMM iterate and the rows' bounds, kept while an active set is tried.
 */
#define MAGMPC_ADMM_TABLE(group_, field_, real, N, NX, NU, NCU, NCX)                                         \
    group_(struct, qp,                                                                                       \
           field_(real, A, [N][NX][NX]) field_(real, B, [N][NX][NU]) field_(real, x0, [NX])                  \
           field_(real, F, [N][NCU][NU]) field_(real, lu, [N][NCU]) field_(real, uu, [N][NCU])               \
           field_(real, G, [N][NCX][NX]) field_(real, lx, [N][NCX]) field_(real, ux, [N][NCX]))              \
    group_(struct, iterate,                                                                                  \
           field_(real, u, [N][NU]) field_(real, x, [N][NX]) field_(real, vu, [N][NCU])                      \
           field_(real, vx, [N][NCX]) field_(real, yu, [N][NCU]) field_(real, yx, [N][NCX])                  \
           field_(real, rho, ) field_(int, warm, ))                                                          \
    group_(union, scratch,                                                                                   \
           group_(struct, step,                                                                              \
                  field_(real, u, [N][NU]) field_(real, x, [N][NX]) field_(real, d, [N][NU])                 \
                  field_(real, s, [N][NX]))                                                                  \
           group_(struct, grad,                                                                              \
                  field_(real, gu, [N][NU]) field_(real, gx, [N][NX]) field_(real, hu, [N][NU])              \
                  field_(real, hx, [N][NX])))                                                                \
    group_(struct, factors,                                                                                  \
           field_(real, S, [N][NX][NX]) field_(real, K, [N][NU][NX]) field_(real, L, [N][NU][NU])            \
           field_(real, weight_u, [N][NCU]) field_(real, weight_x, [N][NCX]))                                \
    group_(struct, certificate, field_(real, yu, [N][NCU]) field_(real, yx, [N][NCX]))                      \
    group_(struct, scaling, field_(real, x, [NX]) field_(real, u, [NU]))                                     \
    group_(struct, polish,                                                                                   \
           field_(real, u, [N][NU]) field_(real, x, [N][NX]) field_(real, yu, [N][NCU])                      \
           field_(real, yx, [N][NCX]) field_(real, lu, [N][NCU]) field_(real, uu, [N][NCU])                  \
           field_(real, lx, [N][NCX]) field_(real, ux, [N][NCX]))

/* Cost matrices and per-row exact-penalty weights of a generated solver (constant, in flash). */
#define MAGMPC_QP_COSTS_TABLE(field_, real, NX, NU, NCU, NCX)                                               \
    field_(real, Q, [NX][NX]) field_(real, P, [NX][NX]) field_(real, R, [NU][NU])                            \
    field_(real, soft_u, [NCU]) /* exact-penalty weight of each input row, 0 = hard */                       \
    field_(real, soft_x, [NCX]) /* the same for each state row */                                            \
    field_(real, ellipsoid_radius, ) /* √α of the terminal ellipsoid (unused without one) */

/* The ADMM workspace fields, for the generated workspace struct. */
#define MAGMPC_ADMM_FIELDS(real, N, NX, NU, NCU, NCX) \
    MAGMPC_ADMM_TABLE(MAGMPC_DECLARE_GROUP, MAGMPC_DECLARE_FIELD, real, N, NX, NU, NCU, NCX)

#endif /* MAGMPC_MPC_LAYOUT_H */
