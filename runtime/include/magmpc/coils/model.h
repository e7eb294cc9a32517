/*
 * magmpc runtime, the coil mapping: the constant data of one coil system and its field model
 * (point dipoles, the fitted polynomial or an MPEM multipole expansion): the mapping matrix A(p) at a position
 * and the field and gradient that currents make there.
 * A part of magmpc/coils_impl.h, which states the instance it needs and includes the parts in order.
 */
#ifndef MAGMPC_COILS_MODEL_H
#define MAGMPC_COILS_MODEL_H

#ifndef MAGMPC_COILS_IMPL_H
#error "include magmpc/coils_impl.h, not its parts"
#endif

/* Constant data of one coil system (flash), fields as in magmpc/coils_layout.h. */
#if MAGMPC_COILS_MODEL == MAGMPC_COILS_MODEL_POLY
#define MAGMPC_COILS_MODEL_TABLE MAGMPC_COILS_POLY_MODEL_TABLE
#elif MAGMPC_COILS_MODEL == MAGMPC_COILS_MODEL_MULTIPOLE
#define MAGMPC_COILS_MODEL_TABLE(field_, real, NC, NT) \
    MAGMPC_COILS_MULTIPOLE_MODEL_TABLE(field_, real, MAGMPC_COILS_NS, MAGMPC_COILS_NO, MAGMPC_COILS_NK)
#else
#define MAGMPC_COILS_MODEL_TABLE MAGMPC_COILS_DIPOLE_MODEL_TABLE
#endif
typedef struct magmpc_coils_data {
    MAGMPC_COILS_DATA_HEAD_TABLE(MAGMPC_DECLARE_FIELD, magmpc_real)
    MAGMPC_COILS_MODEL_TABLE(MAGMPC_DECLARE_FIELD, magmpc_real, MAGMPC_COILS_NC, MAGMPC_COILS_NT)
    MAGMPC_COILS_DATA_TAIL_TABLE(MAGMPC_DECLARE_FIELD, magmpc_real, MAGMPC_COILS_NC)
} magmpc_coils_data;

typedef MAGMPC_COILS_WS_T magmpc_coils_ws;

static int magmpc_coils_inside(const magmpc_coils_data* d, const magmpc_real p[3]) {
    int i;
    for (i = 0; i < 3; ++i)
        if (!magmpc_is_finite(p[i]) || p[i] < d->ws_min[i] || p[i] > d->ws_max[i]) return 0;
#if MAGMPC_COILS_MODEL == MAGMPC_COILS_MODEL_MULTIPOLE
    {
        int k;
        for (k = 0; k < d->keep_out_count; ++k) {
            magmpc_real r2 = MAGMPC_R(0.0);
            for (i = 0; i < 3; ++i) {
                const magmpc_real t = p[i] - d->keep_out_center[k][i];
                r2 += t * t;
            }
            if (r2 < d->keep_out_radius2) return 0; /* a calibration source's own term dominates here */
        }
    }
#endif
    return 1;
}

#if MAGMPC_COILS_MODEL == MAGMPC_COILS_MODEL_POLY
/* Monomials x^i y^j z^k with i + j + k ≤ D (i outermost, then j, then k) and, with `gradient`, their derivatives. */
static void magmpc_coils_basis(const magmpc_coils_data* d, magmpc_coils_ws* ws, const magmpc_real p[3], int gradient) {
    magmpc_real pw[3][MAGMPC_COILS_DEGREE + 1];  /* powers of each normalised coordinate */
    magmpc_real dpw[3][MAGMPC_COILS_DEGREE + 1]; /* their derivatives with respect to p (chain rule) */
    int axis, e, i, j, k, t = 0;
    for (axis = 0; axis < 3; ++axis) {
        const magmpc_real s = (p[axis] - d->center[axis]) * d->inv_half[axis];
        pw[axis][0] = MAGMPC_R(1.0);
        dpw[axis][0] = MAGMPC_R(0.0);
        for (e = 1; e <= MAGMPC_COILS_DEGREE; ++e) {
            pw[axis][e] = pw[axis][e - 1] * s;
            dpw[axis][e] = (magmpc_real)e * pw[axis][e - 1] * d->inv_half[axis];
        }
    }
    for (i = 0; i <= MAGMPC_COILS_DEGREE; ++i)
        for (j = 0; i + j <= MAGMPC_COILS_DEGREE; ++j)
            for (k = 0; i + j + k <= MAGMPC_COILS_DEGREE; ++k, ++t) {
                const magmpc_real yz = pw[1][j] * pw[2][k];
                ws->basis[0][t] = pw[0][i] * yz;
                if (!gradient) continue;
                ws->basis[1][t] = dpw[0][i] * yz;
                ws->basis[2][t] = pw[0][i] * dpw[1][j] * pw[2][k];
                ws->basis[3][t] = pw[0][i] * pw[1][j] * dpw[2][k];
            }
}

static magmpc_real magmpc_coils_dot(const magmpc_real* a, const magmpc_real* b) {
    magmpc_real sum = MAGMPC_R(0.0);
    int t;
    for (t = 0; t < MAGMPC_COILS_NT; ++t) sum += a[t] * b[t];
    return sum;
}

/* Fills ws->A at p from the polynomial model (the gradient rows only with `gradient`). */
static void magmpc_coils_model_columns(const magmpc_coils_data* d, magmpc_coils_ws* ws, const magmpc_real p[3], int gradient) {
    int e, c;
    magmpc_coils_basis(d, ws, p, gradient);
    for (e = 0; e < MAGMPC_COILS_NC; ++e) {
        for (c = 0; c < 3; ++c) ws->A[MAGMPC_COILS_ROW_BX + c][e] = magmpc_coils_dot(d->coef[e][c], ws->basis[0]);
        if (!gradient) continue;
        ws->A[MAGMPC_COILS_ROW_DXBX][e] = magmpc_coils_dot(d->coef[e][0], ws->basis[1]);
        ws->A[MAGMPC_COILS_ROW_DYBX][e] = magmpc_coils_dot(d->coef[e][0], ws->basis[2]);
        ws->A[MAGMPC_COILS_ROW_DZBX][e] = magmpc_coils_dot(d->coef[e][0], ws->basis[3]);
        ws->A[MAGMPC_COILS_ROW_DYBY][e] = magmpc_coils_dot(d->coef[e][1], ws->basis[2]);
        ws->A[MAGMPC_COILS_ROW_DZBY][e] = magmpc_coils_dot(d->coef[e][1], ws->basis[3]);
    }
}
#elif MAGMPC_COILS_MODEL == MAGMPC_COILS_MODEL_MULTIPOLE
/*
 * The scalar potential of one source, ψ = Σ_n (A_n rⁿ + B_n r^-(n+1)) P_n(c) with r = |p − p_s| and
 * c = d·(p − p_s)/r, written as g(r, t) with t = d·(p − p_s): then ∇ψ = g_r u + g_t d and
 * ∇∇ψ = g_rr u uᵀ + g_rt (u dᵀ + d uᵀ) + g_tt d dᵀ + g_r (I − u uᵀ)/r (u the unit vector from the source).
 * The field per ampere is −∇ψ, its gradient −∇∇ψ (symmetric and traceless: ψ is harmonic); adds both to the
 * rows out[8] (the field rows only without `gradient`: the second derivatives are skipped).
 */
static void magmpc_coils_source(const magmpc_coils_data* d, int s, const magmpc_real p[3], int gradient,
                                magmpc_real out[MAGMPC_COILS_ROWS]) {
    static const int grad_i[MAGMPC_COILS_GRADIENT_ROWS] = {0, 0, 0, 1, 1}; /* row → (i, j) of ∂B_i/∂r_j */
    static const int grad_j[MAGMPC_COILS_GRADIENT_ROWS] = {0, 1, 2, 1, 2};
    const magmpc_real* dir = d->source_direction[s];
    magmpc_real u[3], r2 = MAGMPC_R(0.0), r, inv_r, c = MAGMPC_R(0.0);
    magmpc_real P[MAGMPC_COILS_NO + 1], dP[MAGMPC_COILS_NO + 1], ddP[MAGMPC_COILS_NO + 1];
    magmpc_real g_r = MAGMPC_R(0.0), g_t = MAGMPC_R(0.0), g_rr = MAGMPC_R(0.0), g_rt = MAGMPC_R(0.0), g_tt = MAGMPC_R(0.0);
    magmpc_real inv_rn; /* r^-(n+1) as n grows */
#if MAGMPC_COILS_HAS_A
    magmpc_real rn = MAGMPC_R(1.0); /* r^(n-1) */
#endif
    int i, n, g;
    for (i = 0; i < 3; ++i) {
        u[i] = p[i] - d->source_position[s][i];
        r2 += u[i] * u[i];
    }
    r = MAGMPC_SQRT(r2);
    inv_r = MAGMPC_R(1.0) / r;
    for (i = 0; i < 3; ++i) {
        u[i] *= inv_r;
        c += dir[i] * u[i];
    }
    /* Legendre P_n(c) and its first two derivatives: (n+1) P_{n+1} = (2n+1) c P_n − n P_{n−1},
       P'_{n+1} = P'_{n−1} + (2n+1) P_n, P''_{n+1} = P''_{n−1} + (2n+1) P'_n. */
    P[0] = MAGMPC_R(1.0);
    dP[0] = MAGMPC_R(0.0);
    ddP[0] = MAGMPC_R(0.0);
    P[1] = c;
    dP[1] = MAGMPC_R(1.0);
    ddP[1] = MAGMPC_R(0.0);
    for (n = 1; n < MAGMPC_COILS_NO; ++n) {
        const magmpc_real k = (magmpc_real)(2 * n + 1);
        P[n + 1] = (k * c * P[n] - (magmpc_real)n * P[n - 1]) / (magmpc_real)(n + 1);
        dP[n + 1] = dP[n - 1] + k * P[n];
        ddP[n + 1] = ddP[n - 1] + k * dP[n];
    }
    inv_rn = inv_r;
    for (n = 1; n <= MAGMPC_COILS_NO; ++n) {
        const magmpc_real fn = (magmpc_real)n;
        const magmpc_real Pn = P[n], dPn = dP[n], ddPn = ddP[n];
        /* g = R(r) P_n(t/r): with R, R', R'' of the term, and dividing by r where the chain rule does */
        magmpc_real R, R1, R2;
        inv_rn *= inv_r; /* r^-(n+1) */
        R = d->source_b[s][n - 1] * inv_rn;
        R1 = -(fn + MAGMPC_R(1.0)) * R * inv_r;
        R2 = -(fn + MAGMPC_R(2.0)) * R1 * inv_r;
#if MAGMPC_COILS_HAS_A
        {
            const magmpc_real a = d->source_a[s][n - 1];
            R += a * rn * r;
            R1 += fn * a * rn;
            R2 += n > 1 ? (fn - MAGMPC_R(1.0)) * fn * a * rn * inv_r : MAGMPC_R(0.0);
            rn *= r;
        }
#endif
        g_t += R * dPn * inv_r;
        g_r += R1 * Pn - R * dPn * c * inv_r;
        if (!gradient) continue;
        g_tt += R * ddPn * inv_r * inv_r;
        g_rt += (R1 * inv_r - R * inv_r * inv_r) * dPn - R * c * ddPn * inv_r * inv_r;
        g_rr += R2 * Pn - MAGMPC_R(2.0) * R1 * dPn * c * inv_r +
                R * (ddPn * c * c + MAGMPC_R(2.0) * dPn * c) * inv_r * inv_r;
    }
    for (i = 0; i < 3; ++i) out[MAGMPC_COILS_ROW_BX + i] -= g_r * u[i] + g_t * dir[i];
    if (!gradient) return;
    for (g = 0; g < MAGMPC_COILS_GRADIENT_ROWS; ++g) {
        const int a = grad_i[g], b = grad_j[g];
        const magmpc_real uu = u[a] * u[b];
        out[MAGMPC_COILS_ROW_DXBX + g] -= g_rr * uu + g_rt * (u[a] * dir[b] + dir[a] * u[b]) + g_tt * dir[a] * dir[b] +
                                         g_r * ((a == b ? MAGMPC_R(1.0) : MAGMPC_R(0.0)) - uu) * inv_r;
    }
}

/* Fills ws->A at p from the multipole sources, and adds the offset field's sources to ws->offset (the gradient
   rows only with `gradient`). The generator keeps every source outside the workspace and refuses positions near
   the close ones, so r > 0. */
static void magmpc_coils_model_columns(const magmpc_coils_data* d, magmpc_coils_ws* ws, const magmpc_real p[3], int gradient) {
    magmpc_real col[MAGMPC_COILS_ROWS];
    const int rows = gradient ? MAGMPC_COILS_ROWS : MAGMPC_COILS_FIELD_ROWS;
    int s, r;
    for (r = 0; r < rows; ++r) {
        int e;
        for (e = 0; e < MAGMPC_COILS_NC; ++e) ws->A[r][e] = MAGMPC_R(0.0);
    }
    for (s = 0; s < MAGMPC_COILS_NS; ++s) {
        const int e = d->source_coil[s];
        for (r = 0; r < rows; ++r) col[r] = MAGMPC_R(0.0);
        magmpc_coils_source(d, s, p, gradient, col);
        for (r = 0; r < rows; ++r) {
            if (e < MAGMPC_COILS_NC) ws->A[r][e] += col[r];
            else ws->offset[r] += col[r];
        }
    }
}
#else
/* Fills ws->A at p from the point dipoles (DESIGN §2; the gradient rows only with `gradient`); the generator
   keeps every dipole outside the workspace, so |r| > 0 here. */
static void magmpc_coils_model_columns(const magmpc_coils_data* d, magmpc_coils_ws* ws, const magmpc_real p[3], int gradient) {
    static const int grad_i[MAGMPC_COILS_GRADIENT_ROWS] = {0, 0, 0, 1, 1}; /* row → (i, j) of ∂B_i/∂r_j */
    static const int grad_j[MAGMPC_COILS_GRADIENT_ROWS] = {0, 1, 2, 1, 2};
    int e, i, g;
    for (e = 0; e < MAGMPC_COILS_NC; ++e) {
        const magmpc_real* m = d->dipole_moment[e];
        magmpc_real r[3], u[3], r2 = MAGMPC_R(0.0), inv_r, inv_r3, mu = MAGMPC_R(0.0);
        for (i = 0; i < 3; ++i) {
            r[i] = p[i] - d->dipole_position[e][i];
            r2 += r[i] * r[i];
        }
        inv_r = MAGMPC_R(1.0) / MAGMPC_SQRT(r2);
        inv_r3 = inv_r * inv_r * inv_r;
        for (i = 0; i < 3; ++i) {
            u[i] = r[i] * inv_r;
            mu += m[i] * u[i];
        }
        for (i = 0; i < 3; ++i) ws->A[MAGMPC_COILS_ROW_BX + i][e] = (MAGMPC_R(3.0) * mu * u[i] - m[i]) * inv_r3;
        if (!gradient) continue;
        for (g = 0; g < MAGMPC_COILS_GRADIENT_ROWS; ++g) {
            const int a = grad_i[g], b = grad_j[g];
            const magmpc_real delta = a == b ? MAGMPC_R(1.0) : MAGMPC_R(0.0);
            ws->A[MAGMPC_COILS_ROW_DXBX + g][e] =
                MAGMPC_R(3.0) * inv_r3 * inv_r *
                (mu * (delta - MAGMPC_R(5.0) * u[a] * u[b]) + m[a] * u[b] + m[b] * u[a]);
        }
    }
}
#endif

/* The model at p: the first `rows` rows of ws->A and of ws->offset (the field and gradient with all currents
   zero) — MAGMPC_COILS_ROWS, or MAGMPC_COILS_FIELD_ROWS where only the field is needed (the rest then stale). */
static void magmpc_coils_model(const magmpc_coils_data* d, magmpc_coils_ws* ws, const magmpc_real p[3], int rows) {
    int r;
    for (r = 0; r < rows; ++r) ws->offset[r] = r < MAGMPC_COILS_FIELD_ROWS ? d->offset[r] : MAGMPC_R(0.0);
    magmpc_coils_model_columns(d, ws, p, rows > MAGMPC_COILS_FIELD_ROWS);
}

/* The first `rows` field and gradient rows produced by currents I at the position of ws->A (offset included). */
static void magmpc_coils_apply(const magmpc_coils_ws* ws, const magmpc_real I[], int rows, magmpc_real out[MAGMPC_COILS_ROWS]) {
    int r, e;
    for (r = 0; r < rows; ++r) {
        magmpc_real sum = ws->offset[r];
        for (e = 0; e < MAGMPC_COILS_NC; ++e) sum += ws->A[r][e] * I[e];
        out[r] = sum;
    }
}

#endif /* MAGMPC_COILS_MODEL_H */
