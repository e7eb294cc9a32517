/*
 * magmpc runtime, the coil mapping: the currents of one request: the LQ factorisation of the weighted
 * rows, the minimum-power solve, redistribution onto the free coils when a limit binds, the direction-keeping
 * scale, the fault ramp and the mapping of one field (and gradient) request.
 * A part of magmpc/coils_impl.h, which states the instance it needs and includes the parts in order.
 */
#ifndef MAGMPC_COILS_SOLVE_H
#define MAGMPC_COILS_SOLVE_H

#ifndef MAGMPC_COILS_IMPL_H
#error "include magmpc/coils_impl.h, not its parts"
#endif

/* All coils free again. */
static void magmpc_coils_free_all(magmpc_coils_ws* ws) {
    int e;
    for (e = 0; e < MAGMPC_COILS_NC; ++e) ws->fixed[e] = 0;
}

/*
 * LQ factorisation of the free coils' scaled rows, W A D^½ = L Q (D^½ = diag(sqrt_d); for minimum power
 * D = diag(1/R_e)): Q's rows orthonormal in
 * ws->M, L lower triangular in ws->gram, by Gram–Schmidt with a second orthogonalisation pass, so that the
 * condition number is not squared (as it would be in the normal equations). Returns 0 when the free coils no
 * longer span the rows: a row's remainder below rank_tolerance × the largest row norm.
 */
static int magmpc_coils_factor(const magmpc_coils_data* d, magmpc_coils_ws* ws, const magmpc_real sqrt_d[]) {
    magmpc_real norm_max = MAGMPC_R(0.0);
    int r, k, e, pass;
    for (r = 0; r < MAGMPC_COILS_MAP_ROWS; ++r) {
        magmpc_real* q = ws->M[r];
        magmpc_real norm2 = MAGMPC_R(0.0), norm;
        for (e = 0; e < MAGMPC_COILS_NC; ++e) {
            q[e] = ws->fixed[e] ? MAGMPC_R(0.0) : d->row_weight[r] * ws->A[r][e] * sqrt_d[e];
            norm2 += q[e] * q[e];
        }
        norm_max = magmpc_max(norm_max, MAGMPC_SQRT(norm2));
        for (k = 0; k < r; ++k) ws->gram[r][k] = MAGMPC_R(0.0);
        for (pass = 0; pass < 2; ++pass)
            for (k = 0; k < r; ++k) {
                magmpc_real h = MAGMPC_R(0.0);
                for (e = 0; e < MAGMPC_COILS_NC; ++e) h += q[e] * ws->M[k][e];
                for (e = 0; e < MAGMPC_COILS_NC; ++e) q[e] -= h * ws->M[k][e];
                ws->gram[r][k] += h;
            }
        norm2 = MAGMPC_R(0.0);
        for (e = 0; e < MAGMPC_COILS_NC; ++e) norm2 += q[e] * q[e];
        norm = MAGMPC_SQRT(norm2);
        if (!(norm > d->rank_tolerance * norm_max)) return 0;
        ws->gram[r][r] = norm;
        for (e = 0; e < MAGMPC_COILS_NC; ++e) q[e] /= norm;
    }
    return 1;
}

/*
 * Currents of the free coils for the weighted right-hand side y that minimise Σ i_e²/D_e (minimum power for
 * D = 1/R), the fixed coils at the values I already holds: L w = y − W A_fixed I_fixed, I_free = D^½ Qᵀ w.
 * Needs magmpc_coils_factor with the same sqrt_d first.
 */
static void magmpc_coils_solve(const magmpc_coils_data* d, const magmpc_coils_ws* ws, const magmpc_real sqrt_d[],
                               const magmpc_real y[MAGMPC_COILS_MAP_ROWS], magmpc_real I[]) {
    magmpc_real w[MAGMPC_COILS_MAP_ROWS];
    int r, k, e;
    for (r = 0; r < MAGMPC_COILS_MAP_ROWS; ++r) {
        magmpc_real sum = y[r];
        for (e = 0; e < MAGMPC_COILS_NC; ++e)
            if (ws->fixed[e]) sum -= d->row_weight[r] * ws->A[r][e] * I[e];
        for (k = 0; k < r; ++k) sum -= ws->gram[r][k] * w[k];
        w[r] = sum / ws->gram[r][r];
    }
    for (e = 0; e < MAGMPC_COILS_NC; ++e) {
        magmpc_real sum = MAGMPC_R(0.0);
        if (ws->fixed[e]) continue;
        for (r = 0; r < MAGMPC_COILS_MAP_ROWS; ++r) sum += ws->M[r][e] * w[r];
        I[e] = sqrt_d[e] * sum;
    }
}

static magmpc_real magmpc_coils_power(const magmpc_coils_data* d, const magmpc_real I[]) {
    magmpc_real p = MAGMPC_R(0.0);
    int e;
    for (e = 0; e < MAGMPC_COILS_NC; ++e) p += d->resistance[e] * I[e] * I[e];
    return p;
}

static int magmpc_coils_power_ok(const magmpc_coils_data* d, const magmpc_real I[]) {
    return d->power_max <= MAGMPC_R(0.0) || magmpc_coils_power(d, I) <= d->power_max;
}

/*
 * Redistribution: currents for y within the limits, using the null space — coils over their limit are held
 * there and the others re-solved, at most NC rounds. Returns 1 and the currents in ws->trial when it
 * succeeds, 0 when the held coils leave the rest unable to produce y. Leaves ws->fixed as it ended.
 */
static int magmpc_coils_redistribute(const magmpc_coils_data* d, magmpc_coils_ws* ws,
                                     const magmpc_real y[MAGMPC_COILS_MAP_ROWS]) {
    int round, e;
    magmpc_coils_free_all(ws);
    for (round = 0; round <= MAGMPC_COILS_NC; ++round) {
        int clipped = 0;
        if (!magmpc_coils_factor(d, ws, d->sqrt_conductance)) return 0;
        magmpc_coils_solve(d, ws, d->sqrt_conductance, y, ws->trial);
        for (e = 0; e < MAGMPC_COILS_NC; ++e) {
            const magmpc_real limit = d->current_max[e];
            if (ws->fixed[e] || MAGMPC_FABS(ws->trial[e]) <= limit) continue;
            ws->trial[e] = ws->trial[e] > MAGMPC_R(0.0) ? limit : -limit;
            ws->fixed[e] = 1;
            clipped = 1;
        }
        if (!clipped) return magmpc_coils_power_ok(d, ws->trial);
    }
    return 0;
}

/*
 * Largest s in [0, 1] for which the currents s·a − c keep every limit (and the power limit): each coil
 * gives an interval of s, their intersection is an interval. Returns −1 when even s = 0 breaks a limit.
 */
static magmpc_real magmpc_coils_linear_scale(const magmpc_coils_data* d, const magmpc_real a[], const magmpc_real c[]) {
    magmpc_real lo = MAGMPC_R(0.0), hi = MAGMPC_R(1.0);
    int e;
    for (e = 0; e < MAGMPC_COILS_NC; ++e) {
        const magmpc_real limit = d->current_max[e];
        if (MAGMPC_FABS(a[e]) <= MAGMPC_REAL_EPSILON * limit) {
            if (MAGMPC_FABS(c[e]) > limit) return MAGMPC_R(-1.0);
            continue;
        }
        {
            const magmpc_real s1 = (c[e] - limit) / a[e], s2 = (c[e] + limit) / a[e];
            lo = magmpc_max(lo, magmpc_min(s1, s2));
            hi = magmpc_min(hi, magmpc_max(s1, s2));
        }
    }
    if (d->power_max > MAGMPC_R(0.0)) {
        /* Σ R (s a − c)² ≤ P: q2 s² − 2 q1 s + q0 ≤ P */
        magmpc_real q2 = MAGMPC_R(0.0), q1 = MAGMPC_R(0.0), q0 = MAGMPC_R(0.0), disc;
        for (e = 0; e < MAGMPC_COILS_NC; ++e) {
            q2 += d->resistance[e] * a[e] * a[e];
            q1 += d->resistance[e] * a[e] * c[e];
            q0 += d->resistance[e] * c[e] * c[e];
        }
        if (q0 > d->power_max) return MAGMPC_R(-1.0);
        if (q2 > MAGMPC_R(0.0)) {
            disc = q1 * q1 - q2 * (q0 - d->power_max);
            hi = magmpc_min(hi, (q1 + MAGMPC_SQRT(magmpc_max(disc, MAGMPC_R(0.0)))) / q2);
        }
    }
    return lo <= hi ? hi : MAGMPC_R(-1.0);
}

/* The currents of the last call ramped one step toward zero (the safe state), and handed out. */
static void magmpc_coils_ramp_down(const magmpc_coils_data* d, magmpc_coils_ws* ws, magmpc_real out[]) {
    int e;
    for (e = 0; e < MAGMPC_COILS_NC; ++e) {
        const magmpc_real step = d->ramp_step[e];
        magmpc_real c = ws->currents[e];
        if (!magmpc_is_finite(c)) c = MAGMPC_R(0.0);
        c = magmpc_clamp(c, -d->current_max[e], d->current_max[e]);
        c = c > step ? c - step : (c < -step ? c + step : MAGMPC_R(0.0));
        ws->currents[e] = c;
        if (out) out[e] = c;
    }
}

/* Clamps currents into their limits, remembers and hands them out. */
static void magmpc_coils_commit(const magmpc_coils_data* d, magmpc_coils_ws* ws, const magmpc_real I[],
                                magmpc_real out[]) {
    int e;
    for (e = 0; e < MAGMPC_COILS_NC; ++e) {
        ws->currents[e] = magmpc_clamp(I[e], -d->current_max[e], d->current_max[e]);
        out[e] = ws->currents[e];
    }
}

/* Weighted right-hand side s·(target − offset) − (1 − s)·offset = s·target − offset on the mapping rows. */
static void magmpc_coils_rhs(const magmpc_coils_data* d, const magmpc_coils_ws* ws,
                             const magmpc_real target[MAGMPC_COILS_ROWS], magmpc_real s, magmpc_real y[MAGMPC_COILS_MAP_ROWS]) {
    int r;
    for (r = 0; r < MAGMPC_COILS_MAP_ROWS; ++r) {
        y[r] = d->row_weight[r] * (s * target[r] - ws->offset[r]);
    }
}

/*
 * Currents for the requested field and gradient rows `target` at p (p already checked). Writes the
 * currents into I and the scale applied to the request into *scale (1: exact). Returns a MAGMPC_COILS_*
 * outcome; on MAGMPC_COILS_SINGULAR, I is untouched.
 */
static int magmpc_coils_map(const magmpc_coils_data* d, magmpc_coils_ws* ws, const magmpc_real p[3],
                            const magmpc_real target[MAGMPC_COILS_ROWS], magmpc_real I[], magmpc_real* scale,
                            int* used_null_space) {
    magmpc_real a[MAGMPC_COILS_NC], c[MAGMPC_COILS_NC], y[MAGMPC_COILS_MAP_ROWS];
    magmpc_real lo, hi, s_lin;
    int e, step;
    magmpc_coils_model(d, ws, p, MAGMPC_COILS_ROWS); /* every row: the caller reports the gradient made */
    magmpc_coils_free_all(ws);
    *used_null_space = 0;
    if (!magmpc_coils_factor(d, ws, d->sqrt_conductance)) return MAGMPC_COILS_SINGULAR;
    magmpc_coils_rhs(d, ws, target, MAGMPC_R(1.0), y);
    magmpc_coils_solve(d, ws, d->sqrt_conductance, y, a); /* a − c: currents of the whole request */
    magmpc_coils_rhs(d, ws, target, MAGMPC_R(0.0), y);
    magmpc_coils_solve(d, ws, d->sqrt_conductance, y, c); /* −c: currents that cancel the offset */
    for (e = 0; e < MAGMPC_COILS_NC; ++e) {
        a[e] -= c[e];
        c[e] = -c[e];
    }
    s_lin = magmpc_coils_linear_scale(d, a, c);
    lo = magmpc_max(s_lin, MAGMPC_R(0.0));
    for (e = 0; e < MAGMPC_COILS_NC; ++e) I[e] = lo * a[e] - c[e];
    *scale = s_lin < MAGMPC_R(0.0) ? MAGMPC_R(0.0) : lo;
    if (s_lin >= MAGMPC_R(1.0)) return MAGMPC_COILS_OK;
    if (MAGMPC_COILS_NC == MAGMPC_COILS_MAP_ROWS || s_lin < MAGMPC_R(0.0)) return MAGMPC_COILS_SATURATED;
    /* the null space: first the whole request, then bisection on the scale between lo (feasible) and hi */
    magmpc_coils_rhs(d, ws, target, MAGMPC_R(1.0), y);
    if (magmpc_coils_redistribute(d, ws, y)) {
        for (e = 0; e < MAGMPC_COILS_NC; ++e) I[e] = ws->trial[e];
        *scale = MAGMPC_R(1.0);
        *used_null_space = 1;
        return MAGMPC_COILS_OK;
    }
    hi = MAGMPC_R(1.0);
    for (step = 0; step < MAGMPC_COILS_BISECTIONS; ++step) {
        const magmpc_real mid = MAGMPC_R(0.5) * (lo + hi);
        magmpc_coils_rhs(d, ws, target, mid, y);
        if (magmpc_coils_redistribute(d, ws, y)) {
            lo = mid;
            for (e = 0; e < MAGMPC_COILS_NC; ++e) I[e] = ws->trial[e];
            *used_null_space = 1;
        } else {
            hi = mid;
        }
    }
    *scale = lo;
    return MAGMPC_COILS_SATURATED;
}

#endif /* MAGMPC_COILS_SOLVE_H */
