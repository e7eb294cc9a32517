/*
 * magmpc runtime, the coil mapping: the rolling field: a whole turn planned at once (its scale over the
 * turn, the largest amplitude in the null space when the spec asks for it) and the tick that plays the plan.
 * A part of magmpc/coils_impl.h, which states the instance it needs and includes the parts in order.
 */
#ifndef MAGMPC_COILS_ROLL_H
#define MAGMPC_COILS_ROLL_H

#ifndef MAGMPC_COILS_IMPL_H
#error "include magmpc/coils_impl.h, not its parts"
#endif

/*
 * Largest fraction s ≤ 1 of the rotating field that fits every limit over a whole turn: the currents are
 * s(cos φ I_c + sin φ I_s) + I_0, whose per-coil peak is s·√(I_c² + I_s²) + |I_0|.
 */
static magmpc_real magmpc_coils_turn_scale(const magmpc_coils_data* d, const magmpc_real Ic[], const magmpc_real Is[],
                                           const magmpc_real I0[]) {
    magmpc_real s = MAGMPC_R(1.0), q2 = MAGMPC_R(0.0), q1 = MAGMPC_R(0.0), q0 = MAGMPC_R(0.0);
    int e;
    for (e = 0; e < MAGMPC_COILS_NC; ++e) {
        const magmpc_real peak = MAGMPC_SQRT(Ic[e] * Ic[e] + Is[e] * Is[e]);
        const magmpc_real room = d->current_max[e] - MAGMPC_FABS(I0[e]);
        if (room <= MAGMPC_R(0.0)) return MAGMPC_R(0.0);
        if (peak * s > room) s = room / peak;
        q2 += d->resistance[e] * peak * peak;
        q1 += d->resistance[e] * peak * MAGMPC_FABS(I0[e]);
        q0 += d->resistance[e] * I0[e] * I0[e];
    }
    if (d->power_max > MAGMPC_R(0.0) && q2 > MAGMPC_R(0.0)) {
        /* bound on the power over a turn: Σ R (s·peak + |I_0|)² ≤ P */
        const magmpc_real disc = q1 * q1 - q2 * (q0 - d->power_max);
        if (q0 >= d->power_max || disc < MAGMPC_R(0.0)) return MAGMPC_R(0.0);
        s = magmpc_min(s, (MAGMPC_SQRT(disc) - q1) / q2);
    }
    return magmpc_max(s, MAGMPC_R(0.0));
}

#if MAGMPC_COILS_ROLL_LARGEST
/*
 * The largest rotating field over a whole turn, with I0 held: the turn's currents Ic, Is (for the request,
 * W A Ic = yc, W A Is = ys) that minimise the largest r_e = √(Ic_e² + Is_e²) / room_e, room_e = limit_e − |I0_e|,
 * over the null space of the mapping rows. A discrete ℓ∞ problem, solved by Lawson's iteration: each step is the
 * weighted least-squares solution min Σ λ_e r_e² subject to the rows, then λ_e ← λ_e r_e. Every step is a
 * feasible turn (max r_e is an upper bound U on the optimum t*), and √(Σ λ_e r_e² / Σ λ_e) ≤ t* is a lower
 * bound L for every λ ≥ 0, so the loop stops when L ≥ (1 − MAGMPC_COILS_ROLL_GAP) U: the amplitude 1/U is then
 * certified within that fraction of the optimum 1/t* ∈ [1/U, 1/L].
 *
 * The steps solve the small normal equations (W A D Aᵀ Wᵀ) w = y, D = diag(room_e² / λ_e), by Cholesky — about a
 * third of the factorisation's work —, as they only steer the weights; the turn handed to the plan is solved
 * once more for the best weights by the mapping's own LQ factorisation, so that its field is exact to rounding.
 * Writes that turn into the plan and returns 1/L (the bound on the scale; a large number when L is 0), or 0
 * when no turn fits (then, and when the factorisation fails, the plan keeps the minimum-power turn).
 */
static magmpc_real magmpc_coils_roll_largest(const magmpc_coils_data* d, magmpc_coils_ws* ws,
                                             const magmpc_real yc[MAGMPC_COILS_MAP_ROWS],
                                             const magmpc_real ys[MAGMPC_COILS_MAP_ROWS]) {
    /* coil index innermost: the loops over the coils are the long ones */
    magmpc_real room2[MAGMPC_COILS_NC], col[MAGMPC_COILS_MAP_ROWS][MAGMPC_COILS_NC];
    magmpc_real upper = MAGMPC_R(0.0), lower = MAGMPC_R(0.0);
    int e, r, q, k, improved = 0;
    for (e = 0; e < MAGMPC_COILS_NC; ++e) {
        const magmpc_real room = d->current_max[e] - MAGMPC_FABS(ws->plan_I0[e]);
        if (room <= MAGMPC_R(0.0)) return MAGMPC_R(0.0); /* no turn fits at all */
        room2[e] = room * room;
        upper = magmpc_max(upper, MAGMPC_SQRT((ws->plan_Ic[e] * ws->plan_Ic[e] + ws->plan_Is[e] * ws->plan_Is[e]) / room2[e]));
        ws->roll_weight[e] = MAGMPC_R(1.0);
    }
    for (r = 0; r < MAGMPC_COILS_MAP_ROWS; ++r)
        for (e = 0; e < MAGMPC_COILS_NC; ++e) col[r][e] = d->row_weight[r] * ws->A[r][e];
    for (k = 0; k < MAGMPC_COILS_ROLL_ITERATIONS; ++k) {
        magmpc_real M[MAGMPC_COILS_MAP_ROWS][MAGMPC_COILS_MAP_ROWS], wc[MAGMPC_COILS_MAP_ROWS], wsn[MAGMPC_COILS_MAP_ROWS];
        magmpc_real Dcol[MAGMPC_COILS_MAP_ROWS][MAGMPC_COILS_NC], ic[MAGMPC_COILS_NC], is[MAGMPC_COILS_NC];
        magmpc_real ratio[MAGMPC_COILS_NC];
        magmpc_real u = MAGMPC_R(0.0), l2 = MAGMPC_R(0.0), total = MAGMPC_R(0.0), largest = MAGMPC_R(0.0);
        int singular = 0;
        /* D_e = room_e² / λ_e; M = Σ D_e c_e c_eᵀ (lower triangle), then its Cholesky factor in place */
        for (e = 0; e < MAGMPC_COILS_NC; ++e) ratio[e] = room2[e] / ws->roll_weight[e]; /* D, for now */
        for (r = 0; r < MAGMPC_COILS_MAP_ROWS; ++r)
            MAGMPC_COILS_UNROLL for (e = 0; e < MAGMPC_COILS_NC; ++e) Dcol[r][e] = ratio[e] * col[r][e];
        for (r = 0; r < MAGMPC_COILS_MAP_ROWS; ++r)
            for (q = 0; q <= r; ++q) {
                magmpc_real sum = MAGMPC_R(0.0);
                MAGMPC_COILS_UNROLL for (e = 0; e < MAGMPC_COILS_NC; ++e) sum += Dcol[r][e] * col[q][e];
                M[r][q] = sum;
            }
        for (r = 0; r < MAGMPC_COILS_MAP_ROWS && !singular; ++r) {
            for (q = 0; q <= r; ++q) {
                magmpc_real sum = M[r][q];
                int j;
                for (j = 0; j < q; ++j) sum -= M[r][j] * M[q][j];
                if (q < r) {
                    M[r][q] = sum / M[q][q];
                } else if (sum > MAGMPC_R(0.0)) {
                    M[r][r] = MAGMPC_SQRT(sum);
                } else {
                    singular = 1;
                }
            }
        }
        if (singular) break;
        for (r = 0; r < MAGMPC_COILS_MAP_ROWS; ++r) { /* L z = y */
            magmpc_real sc = yc[r], ss = ys[r];
            for (q = 0; q < r; ++q) {
                sc -= M[r][q] * wc[q];
                ss -= M[r][q] * wsn[q];
            }
            wc[r] = sc / M[r][r];
            wsn[r] = ss / M[r][r];
        }
        for (r = MAGMPC_COILS_MAP_ROWS - 1; r >= 0; --r) { /* Lᵀ w = z */
            magmpc_real sc = wc[r], ss = wsn[r];
            for (q = r + 1; q < MAGMPC_COILS_MAP_ROWS; ++q) {
                sc -= M[q][r] * wc[q];
                ss -= M[q][r] * wsn[q];
            }
            wc[r] = sc / M[r][r];
            wsn[r] = ss / M[r][r];
        }
        /* the turn I = D Cᵀ w, and r_e */
        MAGMPC_COILS_UNROLL for (e = 0; e < MAGMPC_COILS_NC; ++e) {
            ic[e] = Dcol[0][e] * wc[0];
            is[e] = Dcol[0][e] * wsn[0];
        }
        for (r = 1; r < MAGMPC_COILS_MAP_ROWS; ++r)
            MAGMPC_COILS_UNROLL for (e = 0; e < MAGMPC_COILS_NC; ++e) {
                ic[e] += Dcol[r][e] * wc[r];
                is[e] += Dcol[r][e] * wsn[r];
            }
        for (e = 0; e < MAGMPC_COILS_NC; ++e) {
            const magmpc_real r2 = (ic[e] * ic[e] + is[e] * is[e]) / room2[e];
            ratio[e] = MAGMPC_SQRT(r2);
            u = magmpc_max(u, ratio[e]);
            l2 += ws->roll_weight[e] * r2;
            total += ws->roll_weight[e];
        }
        lower = magmpc_max(lower, MAGMPC_SQRT(l2 / total));
        ws->plan_iterations = k + 1;
        if (u < upper) { /* the best weights so far, kept in roll_scale */
            upper = u;
            improved = 1;
            for (e = 0; e < MAGMPC_COILS_NC; ++e) ws->roll_scale[e] = ws->roll_weight[e];
        }
        if (lower >= (MAGMPC_R(1.0) - MAGMPC_COILS_ROLL_GAP) * upper) break;
        for (e = 0; e < MAGMPC_COILS_NC; ++e) { /* Lawson's step: λ_e ← λ_e r_e, normalised to the largest */
            ws->roll_weight[e] *= ratio[e];
            largest = magmpc_max(largest, ws->roll_weight[e]);
        }
        if (!(largest > MAGMPC_R(0.0))) break;
        for (e = 0; e < MAGMPC_COILS_NC; ++e)
            ws->roll_weight[e] = magmpc_max(ws->roll_weight[e] / largest, MAGMPC_COILS_ROLL_WEIGHT_FLOOR);
    }
    if (improved) { /* the best weights' turn, by the LQ factorisation: D^½ = room_e / √λ_e */
        for (e = 0; e < MAGMPC_COILS_NC; ++e) ws->roll_scale[e] = MAGMPC_SQRT(room2[e] / ws->roll_scale[e]);
        if (magmpc_coils_factor(d, ws, ws->roll_scale)) {
            magmpc_coils_solve(d, ws, ws->roll_scale, yc, ws->plan_Ic);
            magmpc_coils_solve(d, ws, ws->roll_scale, ys, ws->plan_Is);
        }
    }
    return lower > MAGMPC_R(0.0) ? MAGMPC_R(1.0) / lower : MAGMPC_INFINITY_BOUND;
}
#endif

/*
 * The rolling field at p, planned for a whole turn: B(φ) = B0 [cos φ ẑ + sin φ h], h = (cos θ, sin θ, 0),
 * made by I(φ) = I0 + cos φ Ic + sin φ Is (the mapping is linear at a fixed position). The amplitude is the
 * largest that keeps every coil within its limit at every phase of the turn; f = v / (η·perimeter), held
 * below margin × step-out for that amplitude. A positive v turns the field from ẑ toward h, i.e. about the
 * rolling axis a = ẑ × h, which rolls the robot along +h. Stores the plan in ws (the phase is untouched, so
 * it stays continuous across plans). Returns MAGMPC_COILS_OK, _SATURATED or _SINGULAR (then no plan).
 */
static int magmpc_coils_roll_plan(const magmpc_coils_data* d, magmpc_coils_ws* ws, const magmpc_real p[3], magmpc_real v,
                                  magmpc_real theta) {
    magmpc_real target[MAGMPC_COILS_ROWS] = {0}, y[MAGMPC_COILS_MAP_ROWS], rows[MAGMPC_COILS_ROWS];
    magmpc_real s, s_bound, f, f_cap;
    const magmpc_real B0 = d->roll_field;
    int e, i;
    magmpc_coils_model(d, ws, p, MAGMPC_COILS_MAP_ROWS); /* the plan needs the mapping rows only */
    magmpc_coils_free_all(ws);
    if (!magmpc_coils_factor(d, ws, d->sqrt_conductance)) {
        ws->plan_status = MAGMPC_COILS_SINGULAR;
        return MAGMPC_COILS_SINGULAR;
    }
    magmpc_coils_rhs(d, ws, target, MAGMPC_R(0.0), y);
    magmpc_coils_solve(d, ws, d->sqrt_conductance, y, ws->plan_I0); /* cancels the offset */
    target[MAGMPC_COILS_ROW_BZ] = B0;
    magmpc_coils_rhs(d, ws, target, MAGMPC_R(1.0), y);
    magmpc_coils_solve(d, ws, d->sqrt_conductance, y, ws->plan_Ic);
    target[MAGMPC_COILS_ROW_BX] = B0 * MAGMPC_COS(theta);
    target[MAGMPC_COILS_ROW_BY] = B0 * MAGMPC_SIN(theta);
    target[MAGMPC_COILS_ROW_BZ] = MAGMPC_R(0.0);
    magmpc_coils_rhs(d, ws, target, MAGMPC_R(1.0), y);
    magmpc_coils_solve(d, ws, d->sqrt_conductance, y, ws->plan_Is);
    for (e = 0; e < MAGMPC_COILS_NC; ++e) {
        ws->plan_Ic[e] -= ws->plan_I0[e];
        ws->plan_Is[e] -= ws->plan_I0[e];
    }
    s_bound = MAGMPC_INFINITY_BOUND;
    ws->plan_iterations = 0;
    s = magmpc_coils_turn_scale(d, ws->plan_Ic, ws->plan_Is, ws->plan_I0);
#if MAGMPC_COILS_ROLL_LARGEST
    if (s < MAGMPC_R(1.0)) {
        /* the minimum-power turn does not hold the request: move it in the null space (target still holds the
           turn's in-plane field, B0 h) */
        magmpc_real yc[MAGMPC_COILS_MAP_ROWS] = {0}, ys[MAGMPC_COILS_MAP_ROWS] = {0};
        yc[MAGMPC_COILS_ROW_BZ] = d->row_weight[MAGMPC_COILS_ROW_BZ] * B0;
        ys[MAGMPC_COILS_ROW_BX] = d->row_weight[MAGMPC_COILS_ROW_BX] * target[MAGMPC_COILS_ROW_BX];
        ys[MAGMPC_COILS_ROW_BY] = d->row_weight[MAGMPC_COILS_ROW_BY] * target[MAGMPC_COILS_ROW_BY];
        s_bound = magmpc_coils_roll_largest(d, ws, yc, ys);
        s = magmpc_coils_turn_scale(d, ws->plan_Ic, ws->plan_Is, ws->plan_I0);
    }
#endif
    for (e = 0; e < MAGMPC_COILS_NC; ++e) {
        ws->plan_Ic[e] *= s;
        ws->plan_Is[e] *= s;
    }
    magmpc_coils_apply(ws, ws->plan_I0, MAGMPC_COILS_FIELD_ROWS, rows);
    for (i = 0; i < 3; ++i) ws->plan_field[0][i] = rows[i];
    magmpc_coils_apply(ws, ws->plan_Ic, MAGMPC_COILS_FIELD_ROWS, rows);
    for (i = 0; i < 3; ++i) ws->plan_field[1][i] = rows[i] - ws->offset[i];
    magmpc_coils_apply(ws, ws->plan_Is, MAGMPC_COILS_FIELD_ROWS, rows);
    for (i = 0; i < 3; ++i) ws->plan_field[2][i] = rows[i] - ws->offset[i];
    ws->plan_amplitude = s * B0;
    ws->plan_amplitude_bound = magmpc_min(magmpc_max(s_bound, s), MAGMPC_R(1.0)) * B0;
    f = v / d->roll_distance_per_turn;
    f_cap = d->frequency_margin * d->step_out_per_tesla * ws->plan_amplitude;
    ws->plan_flags = (s < MAGMPC_R(1.0) ? 1 : 0) | (f > f_cap || f < -f_cap ? 2 : 0);
    ws->plan_frequency = magmpc_clamp(f, -f_cap, f_cap);
    ws->plan_status = s < MAGMPC_R(1.0) ? MAGMPC_COILS_SATURATED : MAGMPC_COILS_OK;
    return ws->plan_status;
}

/*
 * One field tick of the plan in ws: the phase advances by 2π f·tick_period and the currents are the plan's at
 * the new phase (a handful of operations per coil, whatever the field model). Without a usable plan the
 * currents ramp toward zero and the plan's fault status is returned. field (may be 0): the field made [T].
 */
static int magmpc_coils_roll_tick(const magmpc_coils_data* d, magmpc_coils_ws* ws, magmpc_real I[], magmpc_real field[3]) {
    magmpc_real cphi, sphi;
    int e, i;
    if (ws->plan_status != MAGMPC_COILS_OK && ws->plan_status != MAGMPC_COILS_SATURATED) {
        magmpc_coils_ramp_down(d, ws, I);
        if (field)
            for (i = 0; i < 3; ++i) field[i] = MAGMPC_R(0.0);
        return ws->plan_status;
    }
    ws->phase += MAGMPC_COILS_TWO_PI * ws->plan_frequency * d->tick_period;
    if (!magmpc_is_finite(ws->phase)) ws->phase = MAGMPC_R(0.0);
    if (ws->phase >= MAGMPC_COILS_TWO_PI) ws->phase -= MAGMPC_COILS_TWO_PI;
    if (ws->phase < MAGMPC_R(0.0)) ws->phase += MAGMPC_COILS_TWO_PI;
    cphi = MAGMPC_COS(ws->phase);
    sphi = MAGMPC_SIN(ws->phase);
    for (e = 0; e < MAGMPC_COILS_NC; ++e) I[e] = cphi * ws->plan_Ic[e] + sphi * ws->plan_Is[e] + ws->plan_I0[e];
    magmpc_coils_commit(d, ws, I, I);
    if (field)
        for (i = 0; i < 3; ++i)
            field[i] = ws->plan_field[0][i] + cphi * ws->plan_field[1][i] + sphi * ws->plan_field[2][i];
    return ws->plan_status;
}

#endif /* MAGMPC_COILS_ROLL_H */
