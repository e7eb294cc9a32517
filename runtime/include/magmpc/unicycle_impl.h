/*
 * magmpc runtime: the unicycle problem builder (see magmpc/unicycle.h). Included by generated .c files only.
 */
#ifndef MAGMPC_UNICYCLE_IMPL_H
#define MAGMPC_UNICYCLE_IMPL_H

#include "magmpc/qp/rate.h"
#include "magmpc/unicycle.h"

#define MAGMPC_INSTANCE_PART_UNICYCLE
#include "magmpc/instance.h"
#if MAGMPC_MODEL_NX != 3 || MAGMPC_NX != MAGMPC_UNICYCLE_NX(MAGMPC_RATE) || MAGMPC_NU != 2
#error "magmpc/unicycle.h: the unicycle has 3 states (5 with rate terms) and 2 inputs"
#endif

#define MAGMPC_PI MAGMPC_R(3.14159265358979323846)
#define MAGMPC_TWO_PI MAGMPC_R(6.28318530717958647692)
/* Angles beyond this magnitude are rejected as bad input (they carry no usable precision). */
#define MAGMPC_MAX_ANGLE MAGMPC_R(1e6)
/* Below this distance [length] the obstacle normal is taken from the reference heading instead. */
#define MAGMPC_MIN_OBSTACLE_DISTANCE MAGMPC_R(1e-9)

/* Spec constants of the unicycle problem (flash), fields as in magmpc/unicycle.h. */
typedef struct magmpc_unicycle_data {
    MAGMPC_UNICYCLE_DATA_TABLE(MAGMPC_DECLARE_FIELD, magmpc_real, MAGMPC_ELLIPSOID_ROWS_)
} magmpc_unicycle_data;

/* Wraps an angle of magnitude ≤ MAGMPC_MAX_ANGLE into (−π, π]. */
static magmpc_real magmpc_wrap_angle(magmpc_real a) {
    const long turns = (long)(a / MAGMPC_TWO_PI);
    a -= (magmpc_real)turns * MAGMPC_TWO_PI;
    if (a > MAGMPC_PI) a -= MAGMPC_TWO_PI;
    if (a <= -MAGMPC_PI) a += MAGMPC_TWO_PI;
    return a;
}

/* Exact discretisation of the unicycle linearised about (θ, v) (paper eq. 3). A: 3×3, B: 3×2, row-major. */
static void magmpc_unicycle_linearize(magmpc_real T, magmpc_real theta, magmpc_real v, magmpc_real A[3][3],
                                      magmpc_real B[3][2]) {
    const magmpc_real s = MAGMPC_SIN(theta);
    const magmpc_real c = MAGMPC_COS(theta);
    const magmpc_real half_t2 = MAGMPC_R(0.5) * T * T;
    A[0][0] = MAGMPC_R(1.0), A[0][1] = MAGMPC_R(0.0), A[0][2] = -T * v * s;
    A[1][0] = MAGMPC_R(0.0), A[1][1] = MAGMPC_R(1.0), A[1][2] = T * v * c;
    A[2][0] = MAGMPC_R(0.0), A[2][1] = MAGMPC_R(0.0), A[2][2] = MAGMPC_R(1.0);
    B[0][0] = T * c, B[0][1] = -half_t2 * v * s;
    B[1][0] = T * s, B[1][1] = half_t2 * v * c;
    B[2][0] = MAGMPC_R(0.0), B[2][1] = T;
}

/*
 * Half-space of one obstacle for the position p_{k+1} = q + p̃ (paper eqs. 7–9): aᵀ p̃ ≤ b, the tangent to the
 * boundary (radius + clearance) at its point nearest the linearisation point l, so a = (c − l)/‖c − l‖ and
 * b = aᵀ(c − q) − radius − clearance. Whatever l is, the half-space lies outside the boundary: l only decides
 * where it touches. The paper takes l = q, the reference sample; when l sits on the centre, a is the reference
 * heading's left normal (any unit vector is as good; this one is fixed). A moving obstacle's disc is the one
 * predicted for the stage's instant, tau after the state's: centre c + v tau, radius + growth tau.
 */
static void magmpc_obstacle_halfspace(const magmpc_real q[3], const magmpc_real l[2], const magmpc_real obstacle[],
                                      magmpc_real tau, magmpc_real clearance, magmpc_real a[2], magmpc_real* b) {
    const magmpc_real cx = obstacle[MAGMPC_UNICYCLE_OBSTACLE_X] + obstacle[MAGMPC_UNICYCLE_OBSTACLE_VX] * tau;
    const magmpc_real cy = obstacle[MAGMPC_UNICYCLE_OBSTACLE_Y] + obstacle[MAGMPC_UNICYCLE_OBSTACLE_VY] * tau;
    const magmpc_real radius = obstacle[MAGMPC_UNICYCLE_OBSTACLE_RADIUS] + obstacle[MAGMPC_UNICYCLE_OBSTACLE_GROWTH] * tau;
    const magmpc_real dx = cx - l[0];
    const magmpc_real dy = cy - l[1];
    const magmpc_real dist = MAGMPC_SQRT(dx * dx + dy * dy);
    if (dist > MAGMPC_MIN_OBSTACLE_DISTANCE) {
        a[0] = dx / dist;
        a[1] = dy / dist;
    } else {
        a[0] = -MAGMPC_SIN(q[2]);
        a[1] = MAGMPC_COS(q[2]);
    }
    /* aᵀ(c − q) = ‖c − l‖ + aᵀ(l − q): the paper's b exactly when l = q */
    *b = dist - radius - clearance + (a[0] * (l[0] - q[0]) + a[1] * (l[1] - q[1]));
}

/*
 * Where the half-spaces of stage k (on p_{k+1}) touch the boundary. The paper: the reference sample q. At the
 * prediction: the previous solve's position for the same instant — its p_{k+2}, the solver being replanned
 * every sample time — and for the last stage the previous last step repeated. Linearised there, the constraint
 * lets the robot go round an obstacle the reference runs through, instead of holding it back behind the
 * tangent at the reference's point (the sequential convex programme's step of the non-convex disc).
 */
static void magmpc_obstacle_point(const MAGMPC_WS_T* w, int k, const magmpc_real q[3], magmpc_real l[2]) {
    if (w->obstacles_at_prediction && w->has_prediction) {
        if (k + 1 < MAGMPC_N) {
            l[0] = w->prediction[k + 1][0];
            l[1] = w->prediction[k + 1][1];
        } else { /* the last step repeated (N = 1: the last position) */
            const int last = MAGMPC_N - 1, before = MAGMPC_N >= 2 ? MAGMPC_N - 2 : 0;
            l[0] = MAGMPC_R(2.0) * w->prediction[last][0] - w->prediction[before][0];
            l[1] = MAGMPC_R(2.0) * w->prediction[last][1] - w->prediction[before][1];
        }
        return;
    }
    l[0] = q[0];
    l[1] = q[1];
}

/* After a solve: the solution's positions become the next solve's linearisation points (when it has one). */
static void magmpc_unicycle_keep_prediction(MAGMPC_WS_T* w, int status) {
    int k;
    /* a solved (or inaccurate) iterate is finite: the solvers judge it so */
    w->has_prediction = status == MAGMPC_STATUS_SOLVED || status == MAGMPC_STATUS_SOLVED_INACCURATE;
    if (!w->has_prediction) return;
    for (k = 0; k < MAGMPC_N; ++k) {
        w->prediction[k][0] = w->reference[k + 1][0] + w->iterate.x[k][0];
        w->prediction[k][1] = w->reference[k + 1][1] + w->iterate.x[k][1];
    }
}

static void magmpc_unicycle_set_row(magmpc_real* row, int n, const magmpc_real* values) {
    int i;
    for (i = 0; i < n; ++i) row[i] = values[i];
}

/* The first state row of each group (magmpc/unicycle.h). */
enum {
    MAGMPC_UNICYCLE_OBSTACLE0_ = MAGMPC_UNICYCLE_FIRST_OBSTACLE(MAGMPC_UNICYCLE_WORKSPACE),
    MAGMPC_UNICYCLE_TERMINAL0_ = MAGMPC_UNICYCLE_FIRST_TERMINAL(MAGMPC_UNICYCLE_WORKSPACE, MAGMPC_MAX_OBSTACLES),
    MAGMPC_UNICYCLE_ELLIPSOID0_ =
        MAGMPC_UNICYCLE_FIRST_ELLIPSOID(MAGMPC_UNICYCLE_WORKSPACE, MAGMPC_MAX_OBSTACLES, MAGMPC_UNICYCLE_TERMINAL_BOX),
    MAGMPC_UNICYCLE_INPUT0_ = MAGMPC_UNICYCLE_FIRST_INPUT(MAGMPC_UNICYCLE_WORKSPACE, MAGMPC_MAX_OBSTACLES,
                                                          MAGMPC_UNICYCLE_TERMINAL_BOX, MAGMPC_ELLIPSOID_COUNT)
};
#if MAGMPC_ELLIPSOID_COUNT > 0 && MAGMPC_ELLIPSOID_FIRST != MAGMPC_UNICYCLE_FIRST_ELLIPSOID(MAGMPC_UNICYCLE_WORKSPACE, \
    MAGMPC_MAX_OBSTACLES, MAGMPC_UNICYCLE_TERMINAL_BOX)
#error "magmpc/unicycle_impl.h: MAGMPC_ELLIPSOID_FIRST must be MAGMPC_UNICYCLE_FIRST_ELLIPSOID of this layout"
#endif

/*
 * (v, ω) brought inside the input bounds and the turning cone; (max(v_min, 0) clamped, 0) when either is not
 * finite.
 */
static void magmpc_unicycle_clamp_input(const magmpc_unicycle_data* d, magmpc_real v, magmpc_real om, magmpc_real u[2]) {
    if (!magmpc_is_finite(v) || !magmpc_is_finite(om)) {
        v = MAGMPC_R(0.0);
        om = MAGMPC_R(0.0);
    }
    v = magmpc_clamp(v, d->v_min, d->v_max);
    om = magmpc_clamp(om, d->omega_min, d->omega_max);
#if MAGMPC_UNICYCLE_TURNING
    {
        const magmpc_real cone = d->kappa * magmpc_max(v, MAGMPC_R(0.0));
        om = magmpc_clamp(om, -cone, cone);
    }
#endif
    u[0] = v;
    u[1] = om;
}

/* Row r of the rows on ũ_k (magmpc/unicycle.h): an input row of stage k, or with rate terms a state row on
   the tail of x'_{k+1}. */
static void magmpc_unicycle_input_row(MAGMPC_WS_T* w, int k, int r, const magmpc_real row[2], magmpc_real lo,
                                      magmpc_real hi) {
#if MAGMPC_RATE
    const int s = MAGMPC_UNICYCLE_INPUT0_ + r;
    w->qp.G[k][s][3] = row[0];
    w->qp.G[k][s][4] = row[1];
    w->qp.lx[k][s] = lo;
    w->qp.ux[k][s] = hi;
#else
    magmpc_unicycle_set_row(w->qp.F[k][r], 2, row);
    w->qp.lu[k][r] = lo;
    w->qp.uu[k][r] = hi;
#endif
}

/*
 * Fills the stage-wise QP (qp/problem.h) from the reference, the obstacles and the measured state (x, y, θ). The
 * reference and the obstacles were validated when they were set (the generated set_reference and
 * set_obstacles refuse non-finite values), so only the state is checked here. Returns 0 for a non-finite
 * state or a heading beyond MAGMPC_MAX_ANGLE; nothing is changed then.
 */
static int magmpc_unicycle_build(MAGMPC_WS_T* w, const magmpc_unicycle_data* d, const magmpc_qp_costs* c,
                                 const magmpc_real state[3]) {
    enum { N = MAGMPC_N, NCU = MAGMPC_NCU, NCX = MAGMPC_NCX };
    const magmpc_real T = d->sample_time;
    const magmpc_real inf = MAGMPC_INFINITY_BOUND;
    int k, r, j;
    for (j = 0; j < 3; ++j)
        if (!magmpc_is_finite(state[j])) return 0;
    if (MAGMPC_FABS(state[2]) > MAGMPC_MAX_ANGLE) return 0;

    w->qp.x0[0] = state[0] - w->reference[0][0];
    w->qp.x0[1] = state[1] - w->reference[0][1];
    w->qp.x0[2] = magmpc_wrap_angle(state[2] - w->reference[0][2]);
    for (k = 0; k < N; ++k) {
        const magmpc_real* p = w->reference[k];
        const magmpc_real* q = w->reference[k + 1];
        const magmpc_real dx = q[0] - p[0], dy = q[1] - p[1];
        const magmpc_real v_r = MAGMPC_SQRT(dx * dx + dy * dy) / T;
        const magmpc_real w_r = magmpc_wrap_angle(q[2] - p[2]) / T;
        w->u_ref[k][0] = v_r;
        w->u_ref[k][1] = w_r;
#if MAGMPC_RATE
        {
            magmpc_real A[3][3], B[3][2];
            magmpc_unicycle_linearize(T, p[2], v_r, A, B);
            magmpc_rate_set_dynamics(w, k, &A[0][0], &B[0][0]);
        }
#else
        magmpc_unicycle_linearize(T, p[2], v_r, w->qp.A[k], w->qp.B[k]);
#endif

        /* State rows on x'_{k+1}: none until set (then the rows on ũ_k with rate terms). */
        for (r = 0; r < NCX; ++r) {
            for (j = 0; j < MAGMPC_NX; ++j) w->qp.G[k][r][j] = MAGMPC_R(0.0);
            w->qp.lx[k][r] = -inf;
            w->qp.ux[k][r] = inf;
        }
        /* Rows on ũ_k in deviation form: u_min − u_r ≤ ũ ≤ u_max − u_r. */
        {
            const magmpc_real row_v[2] = {MAGMPC_R(1.0), MAGMPC_R(0.0)};
            const magmpc_real row_w[2] = {MAGMPC_R(0.0), MAGMPC_R(1.0)};
            magmpc_unicycle_input_row(w, k, MAGMPC_UNICYCLE_ROW_V, row_v, d->v_min - v_r, d->v_max - v_r);
            magmpc_unicycle_input_row(w, k, MAGMPC_UNICYCLE_ROW_OMEGA, row_w, d->omega_min - w_r, d->omega_max - w_r);
#if MAGMPC_RATE
            /* The rate box on Δu_k = w_k + Δu_r,k (Δu_r,0 = 0: x'_0 holds u_{-1} − u_r,0); a side the spec leaves
               open stays at ±MAGMPC_INFINITY_BOUND (scaled by T it would pass for a bound). */
            {
                const magmpc_real step_r[2] = {k > 0 ? v_r - w->u_ref[k - 1][0] : MAGMPC_R(0.0),
                                               k > 0 ? w_r - w->u_ref[k - 1][1] : MAGMPC_R(0.0)};
                for (j = 0; j < 2; ++j) {
                    const int row = j == 0 ? MAGMPC_UNICYCLE_ROW_RATE_V : MAGMPC_UNICYCLE_ROW_RATE_OMEGA;
                    magmpc_unicycle_set_row(w->qp.F[k][row], 2, j == 0 ? row_v : row_w);
                    w->qp.lu[k][row] = d->rate_min[j] > -inf ? T * d->rate_min[j] - step_r[j] : -inf;
                    w->qp.uu[k][row] = d->rate_max[j] < inf ? T * d->rate_max[j] - step_r[j] : inf;
                }
            }
#endif
        }
#if MAGMPC_UNICYCLE_TURNING
        {
            /* ±(ω_r + ω̃) − κ(v_r + ṽ) ≤ 0, scaled by 1/√(1 + κ²). */
            const magmpc_real scale = MAGMPC_R(1.0) / MAGMPC_SQRT(MAGMPC_R(1.0) + d->kappa * d->kappa);
            const magmpc_real row_plus[2] = {-d->kappa * scale, scale};
            const magmpc_real row_minus[2] = {-d->kappa * scale, -scale};
            /* The cone's two rows imply v ≥ |ω|/κ ≥ 0: a lower speed bound at or below 0 is redundant, and kept it
               would make the stop (v = ω = 0) a vertex of three active rows on two inputs, whose multipliers are
               not unique (an interior-point iteration then loses its digits there). */
            const magmpc_real v_lo = d->v_min <= MAGMPC_R(0.0) ? -inf : d->v_min - v_r;
            const magmpc_real row_v[2] = {MAGMPC_R(1.0), MAGMPC_R(0.0)};
            magmpc_unicycle_input_row(w, k, MAGMPC_UNICYCLE_ROW_TURN_LEFT, row_plus, -inf, (d->kappa * v_r - w_r) * scale);
            magmpc_unicycle_input_row(w, k, MAGMPC_UNICYCLE_ROW_TURN_RIGHT, row_minus, -inf, (d->kappa * v_r + w_r) * scale);
            magmpc_unicycle_input_row(w, k, MAGMPC_UNICYCLE_ROW_V, row_v, v_lo, d->v_max - v_r);
        }
#endif
        (void)NCU;
#if MAGMPC_UNICYCLE_WORKSPACE
        r = MAGMPC_UNICYCLE_FIRST_WORKSPACE;
        w->qp.G[k][r][0] = MAGMPC_R(1.0);
        w->qp.lx[k][r] = d->x_min - q[0];
        w->qp.ux[k][r] = d->x_max - q[0];
        w->qp.G[k][r + 1][1] = MAGMPC_R(1.0);
        w->qp.lx[k][r + 1] = d->y_min - q[1];
        w->qp.ux[k][r + 1] = d->y_max - q[1];
#endif
        if (w->num_obstacles > 0) { /* one touching point per stage, whatever the obstacle */
            magmpc_real l[2];
            magmpc_obstacle_point(w, k, q, l);
            for (j = 0; j < w->num_obstacles; ++j) {
                magmpc_real a[2];
                magmpc_real b;
                magmpc_obstacle_halfspace(q, l, w->obstacles[j], (magmpc_real)(k + 1) * d->sample_time, d->clearance, a, &b);
                w->qp.G[k][MAGMPC_UNICYCLE_OBSTACLE0_ + j][0] = a[0];
                w->qp.G[k][MAGMPC_UNICYCLE_OBSTACLE0_ + j][1] = a[1];
                w->qp.ux[k][MAGMPC_UNICYCLE_OBSTACLE0_ + j] = b;
            }
        }
#if MAGMPC_UNICYCLE_TERMINAL_BOX
        if (k == N - 1)
            for (j = 0; j < 3; ++j) {
                w->qp.G[k][MAGMPC_UNICYCLE_TERMINAL0_ + j][j] = MAGMPC_R(1.0);
                w->qp.lx[k][MAGMPC_UNICYCLE_TERMINAL0_ + j] = -d->terminal[j];
                w->qp.ux[k][MAGMPC_UNICYCLE_TERMINAL0_ + j] = d->terminal[j];
            }
#endif
        /* The terminal ellipsoid's rows: ‖G x̃_N‖ ≤ radius. */
        if (MAGMPC_ELLIPSOID_COUNT > 0 && k == N - 1)
            for (j = 0; j < MAGMPC_ELLIPSOID_COUNT; ++j) {
                magmpc_unicycle_set_row(w->qp.G[k][MAGMPC_UNICYCLE_ELLIPSOID0_ + j], 3, d->root_p[j]);
                w->qp.lx[k][MAGMPC_UNICYCLE_ELLIPSOID0_ + j] = -c->ellipsoid_radius;
                w->qp.ux[k][MAGMPC_UNICYCLE_ELLIPSOID0_ + j] = c->ellipsoid_radius;
            }
    }
#if MAGMPC_RATE
    /* x'_0's tail: the command in force against the reference's first input; when none was set, that input
       brought inside the bounds (held, it meets every row on ũ: the inelastic rows stay satisfiable). */
    {
        magmpc_real u[2];
        if (w->has_previous_input) {
            u[0] = w->previous_input[0];
            u[1] = w->previous_input[1];
        } else {
            magmpc_unicycle_clamp_input(d, w->u_ref[0][0], w->u_ref[0][1], u);
        }
        w->qp.x0[3] = u[0] - w->u_ref[0][0];
        w->qp.x0[4] = u[1] - w->u_ref[0][1];
    }
#endif
    return 1;
}

/* The first command in absolute terms, u_r,0 + ũ_0, brought inside the bounds whatever state the iterate is in. */
static void magmpc_unicycle_command(const MAGMPC_WS_T* w, const magmpc_unicycle_data* d, magmpc_real u[2]) {
    magmpc_unicycle_clamp_input(d, w->u_ref[0][0] + magmpc_rate_input(w, 0, 0),
                                w->u_ref[0][1] + magmpc_rate_input(w, 0, 1), u);
}

#endif /* MAGMPC_UNICYCLE_IMPL_H */
