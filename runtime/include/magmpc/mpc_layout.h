/*
 * magmpc runtime: what a generated header needs from the runtime, independent of precision — the solve
 * outcome codes, the ABI version, and the solver workspace as a field list.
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

/*
 * The solver's storage, as a field list so that the generated header can declare a complete (static-
 * allocatable) workspace type while its contents stay the runtime's business.
 */
#define MAGMPC_ADMM_FIELDS(real, N, NX, NU, NCU, NCX)                                                    \
    /* problem data of this solve */                                                                   \
    real A[N][NX][NX];                                                                                 \
    real B[N][NX][NU];                                                                                 \
    real x0[NX];                                                                                       \
    real F[N][NCU][NU];                                                                                \
    real lu[N][NCU];                                                                                   \
    real uu[N][NCU];                                                                                   \
    real G[N][NCX][NX];                                                                                \
    real lx[N][NCX];                                                                                   \
    real ux[N][NCX];                                                                                   \
    /* iterate: primal z = (u, x), splitting v, dual y, and the step's z̃ (scratch between steps) */   \
    real u[N][NU];                                                                                     \
    real x[N][NX];                                                                                     \
    real vu[N][NCU];                                                                                   \
    real vx[N][NCX];                                                                                   \
    real yu[N][NCU];                                                                                   \
    real yx[N][NCX];                                                                                   \
    real ut[N][NU];                                                                                    \
    real xt[N][NX];                                                                                    \
    real dyu[N][NCU]; /* dual step of the last checked iteration (infeasibility certificate) */        \
    real dyx[N][NCX];                                                                                  \
    /* Riccati factors of the step */                                                                  \
    real S[N][NX][NX]; /* value-function Hessian of x_{k+1} */                                         \
    real K[N][NU][NX]; /* feedback gain */                                                             \
    real L[N][NU][NU]; /* Cholesky factor of R̄_k + B_kᵀ S_k B_k */                                    \
    real s[N][NX];     /* value-function gradient of x_{k+1} */                                        \
    real d[N][NU];     /* feed-forward term */                                                         \
    real rhou[N][NCU]; /* penalty of each row for the current ρ and bounds (0: the row is inert) */   \
    real rhox[N][NCX];                                                                                 \
    real scale_x[NX]; /* diagonal preconditioner D of the states and inputs (unused without) */       \
    real scale_u[NU];                                                                                  \
    /* polishing: the ADMM solution and the row bounds, kept while the active set is tried */          \
    real pu[N][NU];                                                                                    \
    real px[N][NX];                                                                                    \
    real pyu[N][NCU];                                                                                  \
    real pyx[N][NCX];                                                                                  \
    real plu[N][NCU];                                                                                  \
    real puu[N][NCU];                                                                                  \
    real plx[N][NCX];                                                                                  \
    real pux[N][NCX];                                                                                  \
    real rho;                                                                                          \
    int warm; /* 1 when (u, x, v, y) hold a previous solution */

#endif /* MAGMPC_MPC_LAYOUT_H */
