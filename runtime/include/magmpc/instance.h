/*
 * magmpc runtime: the instantiation contract. A generated .c (or a test that instantiates the runtime by hand)
 * defines these before it includes the runtime's implementation headers; each of those headers asks for its
 * part here, and a define that is missing stops the build with its name. Nothing has a default: a forgotten
 * define is an error, never a silent value.
 *
 * Every instance
 *   MAGMPC_REAL_IS_FLOAT        1: float32, 0: float64 (magmpc/real.h checks it)
 * An MPC solver (part QP: magmpc/qp/problem.h)
 *   MAGMPC_N                    horizon (stages)
 *   MAGMPC_MODEL_NX             the model's state size (the API's: 3 for the unicycle)
 *   MAGMPC_RATE                 1: input-rate terms (magmpc/qp/rate.h: the QP's state carries the input in force)
 *   MAGMPC_NX, MAGMPC_NU        the QP's state and input sizes: MAGMPC_NX = MAGMPC_MODEL_NX (+ MAGMPC_NU with rate
 *                               terms), the same meaning as the generated <PREFIX>_QP_NX; <PREFIX>_NX is the model's
 *   MAGMPC_NCU, MAGMPC_NCX      input rows and state rows per stage
 *   MAGMPC_SOFT_ROWS            1: some row has a soft (exact-penalty) weight; 0: the soft tests fold away
 *   MAGMPC_LINEAR_COST          1: the cost has linear terms qp.q, qp.r per stage (tracking); 0: they fold away
 *   MAGMPC_ELLIPSOID_FIRST      first row of the terminal ellipsoid among the last stage's state rows
 *   MAGMPC_ELLIPSOID_COUNT      its rows (0: no ellipsoid; then FIRST is 0)
 *   MAGMPC_INELASTIC_X_FIRST    state rows from this index on need no elastic slack (the rows on the input in
 *                               force with rate terms; MAGMPC_NCX when there are none)
 *   MAGMPC_CROSS                1: the stage couples x_k and u_k — a cross weight costs.S and input rows with a
 *                               part qp.E on x_k (magmpc/qp/cross.h); 0: both fold away
 *   MAGMPC_COUPLED_U_FIRST      input rows from this index on couple x_k (elastic when hard, as state rows are:
 *                               x_k may make them infeasible); MAGMPC_NCU when there are none
 *   MAGMPC_WS_T                 the generated workspace struct
 *   MAGMPC_COSTS_T              the generated costs struct (MAGMPC_QP_COSTS_TABLE of magmpc/mpc_layout.h)
 * Its method (part SOLVER: magmpc/mpc_ipm_impl.h or magmpc/mpc_admm_impl.h)
 *   MAGMPC_SETTINGS_T, MAGMPC_INFO_T   the generated settings and info structs
 *   ADMM only: MAGMPC_SCALING_ITERATIONS (Ruiz passes of the on-board preconditioner, 0: none) and
 *              MAGMPC_FIRST_POLISH (iteration of the first polishing try, 0: none before convergence)
 * Its model (part UNICYCLE: magmpc/unicycle_impl.h; part LINEAR: magmpc/linear_impl.h)
 *   unicycle: MAGMPC_MAX_OBSTACLES (≥ 0), MAGMPC_UNICYCLE_TURNING, MAGMPC_UNICYCLE_WORKSPACE,
 *             MAGMPC_UNICYCLE_TERMINAL_BOX (each 0 or 1)
 *   linear:   MAGMPC_LINEAR_TIME_VARYING (1: ltv, the dynamics set at run time; 0: lti, the spec's),
 *             MAGMPC_LINEAR_TRACKING (1: references x_r, u_r set at run time), MAGMPC_LINEAR_AFFINE (1: an
 *             affine term c_k in the dynamics), MAGMPC_LINEAR_ROWS_X, MAGMPC_LINEAR_ROWS_U and MAGMPC_LINEAR_ROWS_XU
 *             (the general rows of the state, the input and the coupled groups, each ≥ 0), MAGMPC_LINEAR_RUNTIME_WEIGHTS (1: Q, R, P set at run
 *             time into the workspace's costs); MAGMPC_LINEAR_COST is TRACKING or AFFINE
 * A coil mapping (part COILS: magmpc/coils_impl.h)
 *   MAGMPC_COILS_NC, MAGMPC_COILS_NT   coils, terms of the field model
 *   MAGMPC_COILS_MODEL                 MAGMPC_COILS_MODEL_DIPOLE, _POLY or _MULTIPOLE (magmpc/coils_layout.h)
 *   MAGMPC_COILS_DEGREE                the polynomial's total degree (read by the POLY model only)
 *   MAGMPC_COILS_MAP_ROWS              3 (field) or 8 (field and gradient)
 *   MAGMPC_COILS_ROLL_LARGEST          1: the rolling field's largest amplitude in the null space
 *   MAGMPC_COILS_GRADIENT_REQUESTED    1: the gradient rows take the caller's gradient (0: zero, or none)
 *   MAGMPC_COILS_WS_T                  the generated workspace struct
 *   MAGMPC_COILS_RESULT_T, MAGMPC_COILS_ROLL_INFO_T   the generated result and roll info structs
 *   multipole only: MAGMPC_COILS_NS, MAGMPC_COILS_NO, MAGMPC_COILS_NK, MAGMPC_COILS_HAS_A
 *
 * The runtime's own constants (the ADMM's early-polish schedule, the coil mapping's bisection steps and the
 * largest roll's stopping rule) are the algorithm's, the same for every instance; they are not part of this
 * contract. The one a test may set is MAGMPC_COILS_ROLL_GAP (0: the largest roll runs to its iteration cap,
 * the worst case the M4F budget measures).
 *
 * No include guard: each header defines MAGMPC_INSTANCE_PART_<NAME> before including this file, and each
 * part is checked once.
 */

#if defined(MAGMPC_INSTANCE_PART_QP) && !defined(MAGMPC_INSTANCE_QP_CHECKED)
#define MAGMPC_INSTANCE_QP_CHECKED
#ifndef MAGMPC_REAL_IS_FLOAT
#error "magmpc instance: define MAGMPC_REAL_IS_FLOAT (magmpc/instance.h)"
#endif
#ifndef MAGMPC_N
#error "magmpc instance: define MAGMPC_N (magmpc/instance.h)"
#endif
#ifndef MAGMPC_MODEL_NX
#error "magmpc instance: define MAGMPC_MODEL_NX (magmpc/instance.h)"
#endif
#ifndef MAGMPC_RATE
#error "magmpc instance: define MAGMPC_RATE (magmpc/instance.h)"
#endif
#ifndef MAGMPC_NX
#error "magmpc instance: define MAGMPC_NX (magmpc/instance.h)"
#endif
#ifndef MAGMPC_NU
#error "magmpc instance: define MAGMPC_NU (magmpc/instance.h)"
#endif
#ifndef MAGMPC_NCU
#error "magmpc instance: define MAGMPC_NCU (magmpc/instance.h)"
#endif
#ifndef MAGMPC_NCX
#error "magmpc instance: define MAGMPC_NCX (magmpc/instance.h)"
#endif
#ifndef MAGMPC_SOFT_ROWS
#error "magmpc instance: define MAGMPC_SOFT_ROWS (magmpc/instance.h)"
#endif
#ifndef MAGMPC_LINEAR_COST
#error "magmpc instance: define MAGMPC_LINEAR_COST (magmpc/instance.h)"
#endif
#ifndef MAGMPC_ELLIPSOID_FIRST
#error "magmpc instance: define MAGMPC_ELLIPSOID_FIRST (magmpc/instance.h)"
#endif
#ifndef MAGMPC_ELLIPSOID_COUNT
#error "magmpc instance: define MAGMPC_ELLIPSOID_COUNT (magmpc/instance.h)"
#endif
#ifndef MAGMPC_INELASTIC_X_FIRST
#error "magmpc instance: define MAGMPC_INELASTIC_X_FIRST (magmpc/instance.h)"
#endif
#ifndef MAGMPC_CROSS
#error "magmpc instance: define MAGMPC_CROSS (magmpc/instance.h)"
#endif
#ifndef MAGMPC_COUPLED_U_FIRST
#error "magmpc instance: define MAGMPC_COUPLED_U_FIRST (magmpc/instance.h)"
#endif
#if !MAGMPC_CROSS && MAGMPC_COUPLED_U_FIRST != MAGMPC_NCU
#error "magmpc instance: input rows couple x_k only with MAGMPC_CROSS"
#endif
#ifndef MAGMPC_WS_T
#error "magmpc instance: define MAGMPC_WS_T (magmpc/instance.h)"
#endif
#ifndef MAGMPC_COSTS_T
#error "magmpc instance: define MAGMPC_COSTS_T (magmpc/instance.h)"
#endif
#if MAGMPC_NX != MAGMPC_MODEL_NX + (MAGMPC_RATE ? MAGMPC_NU : 0)
#error "magmpc instance: MAGMPC_NX is the model's state, plus the input in force with rate terms"
#endif
#endif /* part QP */

#if defined(MAGMPC_INSTANCE_PART_SOLVER) && !defined(MAGMPC_INSTANCE_SOLVER_CHECKED)
#define MAGMPC_INSTANCE_SOLVER_CHECKED
#ifndef MAGMPC_SETTINGS_T
#error "magmpc instance: define MAGMPC_SETTINGS_T (magmpc/instance.h)"
#endif
#ifndef MAGMPC_INFO_T
#error "magmpc instance: define MAGMPC_INFO_T (magmpc/instance.h)"
#endif
#endif /* part SOLVER */

#if defined(MAGMPC_INSTANCE_PART_ADMM) && !defined(MAGMPC_INSTANCE_ADMM_CHECKED)
#define MAGMPC_INSTANCE_ADMM_CHECKED
#ifndef MAGMPC_SCALING_ITERATIONS
#error "magmpc instance: define MAGMPC_SCALING_ITERATIONS (magmpc/instance.h)"
#endif
#ifndef MAGMPC_FIRST_POLISH
#error "magmpc instance: define MAGMPC_FIRST_POLISH (magmpc/instance.h)"
#endif
#endif /* part ADMM */

#if defined(MAGMPC_INSTANCE_PART_UNICYCLE) && !defined(MAGMPC_INSTANCE_UNICYCLE_CHECKED)
#define MAGMPC_INSTANCE_UNICYCLE_CHECKED
#ifndef MAGMPC_MAX_OBSTACLES
#error "magmpc instance: define MAGMPC_MAX_OBSTACLES (magmpc/instance.h)"
#endif
#ifndef MAGMPC_UNICYCLE_TURNING
#error "magmpc instance: define MAGMPC_UNICYCLE_TURNING (magmpc/instance.h)"
#endif
#ifndef MAGMPC_UNICYCLE_WORKSPACE
#error "magmpc instance: define MAGMPC_UNICYCLE_WORKSPACE (magmpc/instance.h)"
#endif
#ifndef MAGMPC_UNICYCLE_TERMINAL_BOX
#error "magmpc instance: define MAGMPC_UNICYCLE_TERMINAL_BOX (magmpc/instance.h)"
#endif
#endif /* part UNICYCLE */

#if defined(MAGMPC_INSTANCE_PART_LINEAR) && !defined(MAGMPC_INSTANCE_LINEAR_CHECKED)
#define MAGMPC_INSTANCE_LINEAR_CHECKED
#ifndef MAGMPC_LINEAR_TIME_VARYING
#error "magmpc instance: define MAGMPC_LINEAR_TIME_VARYING (magmpc/instance.h)"
#endif
#ifndef MAGMPC_LINEAR_TRACKING
#error "magmpc instance: define MAGMPC_LINEAR_TRACKING (magmpc/instance.h)"
#endif
#ifndef MAGMPC_LINEAR_AFFINE
#error "magmpc instance: define MAGMPC_LINEAR_AFFINE (magmpc/instance.h)"
#endif
#ifndef MAGMPC_LINEAR_ROWS_X
#error "magmpc instance: define MAGMPC_LINEAR_ROWS_X (magmpc/instance.h)"
#endif
#ifndef MAGMPC_LINEAR_ROWS_U
#error "magmpc instance: define MAGMPC_LINEAR_ROWS_U (magmpc/instance.h)"
#endif
#ifndef MAGMPC_LINEAR_ROWS_XU
#error "magmpc instance: define MAGMPC_LINEAR_ROWS_XU (magmpc/instance.h)"
#endif
#ifndef MAGMPC_LINEAR_RUNTIME_WEIGHTS
#error "magmpc instance: define MAGMPC_LINEAR_RUNTIME_WEIGHTS (magmpc/instance.h)"
#endif
#if MAGMPC_LINEAR_COST != (MAGMPC_LINEAR_TRACKING || MAGMPC_LINEAR_AFFINE)
#error "magmpc instance: MAGMPC_LINEAR_COST is 1 exactly when there are references or an affine term"
#endif
#endif /* part LINEAR */

#if defined(MAGMPC_INSTANCE_PART_COILS) && !defined(MAGMPC_INSTANCE_COILS_CHECKED)
#define MAGMPC_INSTANCE_COILS_CHECKED
#ifndef MAGMPC_REAL_IS_FLOAT
#error "magmpc instance: define MAGMPC_REAL_IS_FLOAT (magmpc/instance.h)"
#endif
#ifndef MAGMPC_COILS_NC
#error "magmpc instance: define MAGMPC_COILS_NC (magmpc/instance.h)"
#endif
#ifndef MAGMPC_COILS_NT
#error "magmpc instance: define MAGMPC_COILS_NT (magmpc/instance.h)"
#endif
#ifndef MAGMPC_COILS_MODEL
#error "magmpc instance: define MAGMPC_COILS_MODEL (magmpc/instance.h)"
#endif
#ifndef MAGMPC_COILS_DEGREE
#error "magmpc instance: define MAGMPC_COILS_DEGREE (magmpc/instance.h)"
#endif
#ifndef MAGMPC_COILS_MAP_ROWS
#error "magmpc instance: define MAGMPC_COILS_MAP_ROWS (magmpc/instance.h)"
#endif
#ifndef MAGMPC_COILS_ROLL_LARGEST
#error "magmpc instance: define MAGMPC_COILS_ROLL_LARGEST (magmpc/instance.h)"
#endif
#ifndef MAGMPC_COILS_GRADIENT_REQUESTED
#error "magmpc instance: define MAGMPC_COILS_GRADIENT_REQUESTED (magmpc/instance.h)"
#endif
#ifndef MAGMPC_COILS_WS_T
#error "magmpc instance: define MAGMPC_COILS_WS_T (magmpc/instance.h)"
#endif
#ifndef MAGMPC_COILS_RESULT_T
#error "magmpc instance: define MAGMPC_COILS_RESULT_T (magmpc/instance.h)"
#endif
#ifndef MAGMPC_COILS_ROLL_INFO_T
#error "magmpc instance: define MAGMPC_COILS_ROLL_INFO_T (magmpc/instance.h)"
#endif
#if MAGMPC_COILS_MODEL == MAGMPC_COILS_MODEL_MULTIPOLE && \
    (!defined(MAGMPC_COILS_NS) || !defined(MAGMPC_COILS_NO) || !defined(MAGMPC_COILS_NK) || !defined(MAGMPC_COILS_HAS_A))
#error "magmpc instance: a multipole model needs MAGMPC_COILS_NS, _NO, _NK and _HAS_A (magmpc/instance.h)"
#endif
#endif /* part COILS */
