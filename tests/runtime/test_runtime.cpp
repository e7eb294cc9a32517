// Unit tests of the runtime's building blocks: angle wrapping, the exact discretisation of the unicycle's
// linearisation (against finite differences of the exact plant step), obstacle half-spaces, the small
// Cholesky kernel, the splitting update with and without the soft-constraint prox.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "magmpc/mpc_layout.h"
#include "magmpc/unicycle.h"
#include "runtime_instance.h"

namespace {

/// The exact step of shared/BENCHMARK.md's plant (constant v, ω over T).
void plant(const double x[3], double v, double w, double T, double out[3]) {
    out[0] = x[0] + T * v * std::cos(x[2]) - 0.5 * T * T * v * w * std::sin(x[2]);
    out[1] = x[1] + T * v * std::sin(x[2]) + 0.5 * T * T * v * w * std::cos(x[2]);
    out[2] = x[2] + T * w;
}

TEST(Runtime, WrapAngle) {
    EXPECT_NEAR(rt_wrap_angle(3 * M_PI), M_PI, 1e-12);
    EXPECT_NEAR(rt_wrap_angle(-1.5 * M_PI), 0.5 * M_PI, 1e-12);
    EXPECT_NEAR(rt_wrap_angle(0.25), 0.25, 1e-15);
    EXPECT_NEAR(rt_wrap_angle(-M_PI), M_PI, 1e-12);  // the interval is (−π, π]
    EXPECT_NEAR(rt_wrap_angle(1000.0), std::remainder(1000.0, 2 * M_PI), 1e-9);
}

TEST(Runtime, LinearisationMatchesFiniteDifferences) {
    for (double theta : {0.0, 0.7, -2.4, 3.0}) {
        for (double v : {0.0, 0.5, 1.0}) {
            const double T = 1.0, w = 0.0, h = 1e-6;
            double A[3][3], B[3][2];
            rt_linearize(T, theta, v, A, B);
            const double x[3] = {0.3, -0.2, theta};
            for (int j = 0; j < 3; ++j) {
                double xp[3] = {x[0], x[1], x[2]}, xm[3] = {x[0], x[1], x[2]}, fp[3], fm[3];
                xp[j] += h;
                xm[j] -= h;
                plant(xp, v, w, T, fp);
                plant(xm, v, w, T, fm);
                for (int i = 0; i < 3; ++i) EXPECT_NEAR(A[i][j], (fp[i] - fm[i]) / (2 * h), 1e-6) << i << "," << j;
            }
            const double u[2] = {v, w};
            for (int j = 0; j < 2; ++j) {
                double up[2] = {u[0], u[1]}, um[2] = {u[0], u[1]}, fp[3], fm[3];
                up[j] += h;
                um[j] -= h;
                plant(x, up[0], up[1], T, fp);
                plant(x, um[0], um[1], T, fm);
                for (int i = 0; i < 3; ++i) EXPECT_NEAR(B[i][j], (fp[i] - fm[i]) / (2 * h), 1e-6) << i << "," << j;
            }
        }
    }
}

TEST(Runtime, ObstacleHalfSpace) {
    const double obstacle[6] = {3.0, 4.0, 1.0, 0, 0, 0};
    double a[2], b;
    const double origin[3] = {0.0, 0.0, 0.0};
    rt_halfspace(origin, origin, obstacle, 0.0, 0.25, a, &b);
    EXPECT_NEAR(a[0], 0.6, 1e-15);
    EXPECT_NEAR(a[1], 0.8, 1e-15);
    EXPECT_NEAR(b, 5.0 - 1.0 - 0.25, 1e-15);
    // Reference point on the centre: the heading's left normal, and b = −(r + clearance).
    const double on[6] = {1.0, 1.0, 0.5, 0, 0, 0};
    const double q[3] = {1.0, 1.0, M_PI / 2};
    rt_halfspace(q, q, on, 7.0, 0.1, a, &b);  // standing still: τ changes nothing
    EXPECT_NEAR(a[0], -1.0, 1e-12);
    EXPECT_NEAR(a[1], 0.0, 1e-12);
    EXPECT_NEAR(b, -0.6, 1e-15);
}

TEST(Runtime, MovingObstacleHalfSpaceIsTheStaticOneAtThePredictedDisc) {
    // A disc at (3, 4) moving at (−0.5, 0.25) per second, growing 0.1 per second: 2 s on it is the disc at (2, 4.5)
    // of radius 1.2, and its half-space the static one there, to the last bit of the arithmetic.
    const double moving[6] = {3.0, 4.0, 1.0, -0.5, 0.25, 0.1}, there[6] = {2.0, 4.5, 1.2, 0, 0, 0};
    const double q[3] = {0.5, -0.2, 0.3}, l[2] = {0.1, 0.4};
    double a[2], b, a_static[2], b_static;
    rt_halfspace(q, l, moving, 2.0, 0.25, a, &b);
    rt_halfspace(q, l, there, 0.0, 0.25, a_static, &b_static);
    EXPECT_NEAR(a[0], a_static[0], 1e-15);
    EXPECT_NEAR(a[1], a_static[1], 1e-15);
    EXPECT_NEAR(b, b_static, 1e-14);
    rt_halfspace(q, l, moving, 0.0, 0.25, a, &b);  // at the state's instant: the disc as given
    const double here[6] = {3.0, 4.0, 1.0, 0, 0, 0};
    rt_halfspace(q, l, here, 0.0, 0.25, a_static, &b_static);
    EXPECT_EQ(b, b_static);
}

TEST(Runtime, ObstacleHalfSpaceAtAnotherPointTouchesTheBoundaryThere) {
    // Reference sample q inside the disc (centre (1, 0), radius 0.3, clearance 0.2), linearised at l = (1, 2):
    // the tangent at the boundary's top, y ≥ 0.5, written on p̃ = p − q: −p̃_y ≤ b with b = q_y − 0.5.
    const double obstacle[6] = {1.0, 0.0, 0.3, 0, 0, 0};
    const double q[3] = {0.9, 0.1, 0.0}, l[2] = {1.0, 2.0};
    double a[2], b;
    rt_halfspace(q, l, obstacle, 0.0, 0.2, a, &b);
    EXPECT_NEAR(a[0], 0.0, 1e-15);
    EXPECT_NEAR(a[1], -1.0, 1e-15);
    EXPECT_NEAR(b, 0.1 - 0.5, 1e-15);
    // The half-space excludes the whole disc: its points all violate it (checked on a ring of them).
    for (int i = 0; i < 64; ++i) {
        const double phi = 2 * M_PI * i / 64, px = 1.0 + 0.5 * std::cos(phi), py = 0.5 * std::sin(phi);
        EXPECT_GE(a[0] * (px - q[0]) + a[1] * (py - q[1]), b - 1e-12) << "boundary point " << i;
    }
}

TEST(Runtime, ObstacleLinearisationPointsFollowTheShiftedPrediction) {
    const double ref[3][3] = {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}};
    const double dev[2][3] = {{0.0, 0.3, 0}, {0.1, 0.5, 0}};  // solution: p1 = (1, 0.3), p2 = (2.1, 0.5)
    double pts[2][2];
    // The paper: the reference samples, whatever was solved.
    EXPECT_EQ(rt_obstacle_points(0, ref, dev, 0, pts), 1);
    EXPECT_DOUBLE_EQ(pts[0][0], 1.0);
    EXPECT_DOUBLE_EQ(pts[0][1], 0.0);
    EXPECT_DOUBLE_EQ(pts[1][0], 2.0);
    // At the prediction: stage 0 takes the old p2, the last stage the old last step repeated (2 p2 − p1).
    EXPECT_EQ(rt_obstacle_points(1, ref, dev, 0, pts), 1);
    EXPECT_DOUBLE_EQ(pts[0][0], 2.1);
    EXPECT_DOUBLE_EQ(pts[0][1], 0.5);
    EXPECT_DOUBLE_EQ(pts[1][0], 3.2);
    EXPECT_DOUBLE_EQ(pts[1][1], 0.7);
    // A solve that did not end solved leaves no prediction: the reference samples again.
    EXPECT_EQ(rt_obstacle_points(1, ref, dev, 2, pts), 0);  // MAGMPC_STATUS_MAX_ITERATIONS
    EXPECT_DOUBLE_EQ(pts[0][0], 1.0);
    EXPECT_DOUBLE_EQ(pts[1][1], 0.0);
}

TEST(Runtime, CholeskySolveAndRejection) {
    double M[4] = {4, 2, 2, 3};
    double rhs[2] = {2, 1};
    ASSERT_TRUE(rt_cholesky_solve(2, M, rhs));
    EXPECT_NEAR(4 * rhs[0] + 2 * rhs[1], 2, 1e-14);
    EXPECT_NEAR(2 * rhs[0] + 3 * rhs[1], 1, 1e-14);
    double indefinite[4] = {1, 2, 2, 1};
    double r2[2] = {1, 1};
    EXPECT_FALSE(rt_cholesky_solve(2, indefinite, r2));
    const double nan = std::numeric_limits<double>::quiet_NaN();
    double with_nan[4] = {nan, 0, 0, 1};
    EXPECT_FALSE(rt_cholesky_solve(2, with_nan, r2));  // a NaN pivot is not positive
}

TEST(Runtime, SplittingUpdateProjectsOrPenalises) {
    double v, y;
    // Hard row: projection onto [0, 1], y = ρ (t − v).
    y = 0.0;
    rt_update_row(1.5, 0.0, 1.0, 2.0, 0.0, &v, &y);
    EXPECT_DOUBLE_EQ(v, 1.0);
    EXPECT_DOUBLE_EQ(y, 1.0);
    // Soft row with weight 0.4, ρ = 2: the prox moves t = 1.5 by 0.2 only, so |y| = weight.
    y = 0.0;
    rt_update_row(1.5, 0.0, 1.0, 2.0, 0.4, &v, &y);
    EXPECT_DOUBLE_EQ(v, 1.3);
    EXPECT_DOUBLE_EQ(y, 0.4);
    // Inside the interval nothing moves, whatever the weight.
    y = 0.0;
    rt_update_row(0.5, 0.0, 1.0, 2.0, 0.4, &v, &y);
    EXPECT_DOUBLE_EQ(v, 0.5);
    EXPECT_DOUBLE_EQ(y, 0.0);
}

TEST(Runtime, FiniteTest) {
    EXPECT_TRUE(rt_is_finite(1.0));
    EXPECT_FALSE(rt_is_finite(std::numeric_limits<double>::infinity()));
    EXPECT_FALSE(rt_is_finite(-std::numeric_limits<double>::infinity()));
    EXPECT_FALSE(rt_is_finite(std::numeric_limits<double>::quiet_NaN()));
}

}  // namespace

namespace {

TEST(Runtime, WholeSolveSteersBackToTheLine) {
    double u[2];
    int iterations = 0;
    ASSERT_EQ(rt_solve_line(0.1, u, &iterations), 0);  // MAGMPC_STATUS_SOLVED
    EXPECT_GT(u[0], 0.0);
    EXPECT_LT(u[1], 0.0);  // to the left of the line: turn right
    EXPECT_GT(iterations, 0);
    ASSERT_EQ(rt_solve_line(-0.1, u, &iterations), 0);
    EXPECT_GT(u[1], 0.0);
    EXPECT_GE(u[1], -0.4);
    EXPECT_LE(u[1], 0.4);
}

// Ruiz equilibration on the board: with Q = P = diag(1, 1, 1000) and no cost on the inputs, the heading's
// column is dominated by its weight, so one pass gives D_θ = 1/√1000 and the second keeps it (the scaled
// column norm is 1); the positions and inputs, whose rows and dynamics entries are O(1), stay at 1. The
// preconditioned solve must reach the same command as the plain one.
TEST(Runtime, PreconditionerEquilibratesTheHeadingAndKeepsTheSolution) {
    double u_plain[2], u_scaled[2], dx[3], du[2];
    int iterations_plain = 0, iterations_scaled = 0;
    ASSERT_EQ(rt_solve_line(0.1, u_plain, &iterations_plain), 0);
    ASSERT_EQ(rts_solve_line(0.1, u_scaled, &iterations_scaled), 0);
    rts_scales(dx, du);
    EXPECT_NEAR(dx[2], 1.0 / std::sqrt(1000.0), 1e-12);
    EXPECT_NEAR(dx[0], 1.0, 1e-12);
    EXPECT_NEAR(dx[1], 1.0, 1e-12);
    EXPECT_NEAR(du[0], 1.0, 1e-12);
    EXPECT_NEAR(du[1], 1.0, 1e-12);
    EXPECT_NEAR(u_scaled[0], u_plain[0], 1e-6);
    EXPECT_NEAR(u_scaled[1], u_plain[1], 1e-6);
    EXPECT_GT(iterations_scaled, 0);
}

// Polishing's row rules. A hard row at its upper bound with a positive multiplier becomes an equality; an
// inactive one loses its bounds and multiplier; a soft row whose multiplier sits at its weight is violated and
// leaves the polished QP as a fixed multiplier ±weight with no bound.
TEST(Runtime, PolishRowGuessesTheActiveSetAndFixesViolatedSoftRows) {
    double lo = -1.0, hi = 1.0, y = 0.5;
    ASSERT_EQ(rt_polish_row(1.0, 0.0, &lo, &hi, &y), 1);
    EXPECT_EQ(lo, 1.0);
    EXPECT_EQ(hi, 1.0);
    lo = -1.0, hi = 1.0, y = 0.0;
    ASSERT_EQ(rt_polish_row(0.2, 0.0, &lo, &hi, &y), 1);
    EXPECT_LE(lo, -1e30);
    EXPECT_GE(hi, 1e30);
    EXPECT_EQ(y, 0.0);
    lo = -1.0, hi = 1.0, y = -99.99;  // weight 100: saturated within the rounding allowance
    ASSERT_EQ(rt_polish_row(-1.5, 100.0, &lo, &hi, &y), 1);
    EXPECT_EQ(y, -100.0);
    EXPECT_LE(lo, -1e30);
    EXPECT_GE(hi, 1e30);
    lo = -1.0, hi = 1.0, y = 40.0;  // soft, active but not violated: an equality like a hard row
    ASSERT_EQ(rt_polish_row(1.0, 100.0, &lo, &hi, &y), 1);
    EXPECT_EQ(lo, 1.0);
    EXPECT_EQ(y, 40.0);
}

// The soft row's subdifferential test after polishing.
TEST(Runtime, SoftRowOptimality) {
    const double tol = 1e-6;
    EXPECT_TRUE(rt_soft_row_ok(0.0, 0.0, -1.0, 1.0, 10.0, tol));     // inside, no multiplier
    EXPECT_TRUE(rt_soft_row_ok(1.0, 4.0, -1.0, 1.0, 10.0, tol));     // at the upper bound, 0 ≤ y ≤ w
    EXPECT_TRUE(rt_soft_row_ok(1.5, 10.0, -1.0, 1.0, 10.0, tol));    // beyond it, y = w
    EXPECT_FALSE(rt_soft_row_ok(1.5, 4.0, -1.0, 1.0, 10.0, tol));    // beyond it with y < w
    EXPECT_FALSE(rt_soft_row_ok(0.0, 4.0, -1.0, 1.0, 10.0, tol));    // inside with y ≠ 0
    EXPECT_FALSE(rt_soft_row_ok(1.0, 12.0, -1.0, 1.0, 10.0, tol));   // y above the weight
    EXPECT_FALSE(rt_soft_row_ok(-1.5, 10.0, -1.0, 1.0, 10.0, tol));  // below the lower bound with y > 0
}

// A hard row's test after polishing is complementarity, not the sign alone: on a two-sided row a multiplier
// pushing away from the bound the row sits at marks a wrong active set (the sign-only test let such points through:
// ell_n10_f64 once at |U − U*| = 5.1e-2, and with polishing tried early the paper's limacon at N = 50 at up to
// 3.7e-2, residuals 1e-11 — crosscheck_bench_n50_r0_f64 replays that family).
TEST(Runtime, HardRowComplementarity) {
    const double tol = 1e-6;
    EXPECT_TRUE(rt_hard_row_ok(0.0, 0.0, -1.0, 1.0, tol));    // inside, no multiplier
    EXPECT_TRUE(rt_hard_row_ok(1.0, 3.0, -1.0, 1.0, tol));    // at the upper bound, y ≥ 0
    EXPECT_TRUE(rt_hard_row_ok(-1.0, -3.0, -1.0, 1.0, tol));  // at the lower bound, y ≤ 0
    EXPECT_TRUE(rt_hard_row_ok(2.0, 5.0, 2.0, 2.0, tol));     // an equality takes either sign
    EXPECT_TRUE(rt_hard_row_ok(2.0, -5.0, 2.0, 2.0, tol));
    EXPECT_FALSE(rt_hard_row_ok(1.0, -3.0, -1.0, 1.0, tol));  // at the upper bound pulling outward
    EXPECT_FALSE(rt_hard_row_ok(-1.0, 3.0, -1.0, 1.0, tol));  // at the lower bound pulling outward
    EXPECT_FALSE(rt_hard_row_ok(0.0, 3.0, -1.0, 1.0, tol));   // inside with a multiplier
    EXPECT_FALSE(rt_hard_row_ok(0.0, -3.0, -1e31, 1.0, tol));  // no lower bound to hold y < 0
}

// Between polishing rounds: a wrong-sign active row is released, a violated inactive row fixed at its bound.
TEST(Runtime, PolishActiveSetCorrection) {
    const double tol = 1e-6, inf = 1e31;
    double lo = 1.0, hi = 1.0, y = -0.5, v = 1.0;  // held at the upper bound, multiplier pulling outward
    EXPECT_EQ(rt_refine_row(1.0, -1.0, 1.0, tol, &lo, &hi, &y, &v), 1);
    EXPECT_LE(lo, -1e30);
    EXPECT_GE(hi, 1e30);
    EXPECT_EQ(y, 0.0);
    lo = -inf, hi = inf, y = 0.0, v = 0.0;  // left out, but the polished point crosses the lower bound
    EXPECT_EQ(rt_refine_row(-1.2, -1.0, 1.0, tol, &lo, &hi, &y, &v), 1);
    EXPECT_EQ(lo, -1.0);
    EXPECT_EQ(hi, -1.0);
    EXPECT_EQ(v, -1.0);
    lo = 1.0, hi = 1.0, y = 0.5, v = 1.0;  // right sign: unchanged
    EXPECT_EQ(rt_refine_row(1.0, -1.0, 1.0, tol, &lo, &hi, &y, &v), 0);
    EXPECT_EQ(lo, 1.0);
    EXPECT_EQ(y, 0.5);
    lo = -inf, hi = inf, y = 0.0, v = 0.3;  // inside: unchanged
    EXPECT_EQ(rt_refine_row(0.3, -1.0, 1.0, tol, &lo, &hi, &y, &v), 0);
    lo = 2.0, hi = 2.0, y = -4.0, v = 2.0;  // an equality row is never released
    EXPECT_EQ(rt_refine_row(2.0, 2.0, 2.0, tol, &lo, &hi, &y, &v), 0);
}

}  // namespace

// The entry points of magmpc/unicycle_api.h, bound by hand as a generated .c binds them: every error code and a
// whole solve, without the generator.
TEST(RuntimeApi, EntryPointsCheckTheirInputAndSolveThroughTheMethod) {
    constexpr double nan = std::numeric_limits<double>::quiet_NaN();
    EXPECT_EQ(rt_api_init(1), MAGMPC_ERROR_BAD_INPUT);
    ASSERT_EQ(rt_api_init(0), MAGMPC_OK);
    const double state[3] = {0.0, 0.1, 0.0};
    int status = -1, iterations = -1;
    EXPECT_EQ(rt_api_solve(state, &status, &iterations), MAGMPC_ERROR_NO_REFERENCE);
    EXPECT_EQ(status, MAGMPC_STATUS_BAD_INPUT);
    double u[2] = {nan, nan};
    ASSERT_EQ(rt_api_get_command(u), MAGMPC_OK);  // never solved: the stop command
    EXPECT_EQ(u[0], 0.0);
    EXPECT_EQ(u[1], 0.0);

    const double x[3] = {0.0, 0.5, 1.0}, y[3] = {0, 0, 0}, bad_theta[3] = {0, nan, 0}, theta[3] = {0, 0, 0};
    EXPECT_EQ(rt_api_set_reference(x, y, bad_theta), MAGMPC_ERROR_BAD_INPUT);
    ASSERT_EQ(rt_api_set_reference(x, y, theta), MAGMPC_OK);
    const double cx[2] = {3, 4}, cy[2] = {3, 4}, r[2] = {0.5, -1};
    EXPECT_EQ(rt_api_set_obstacles(2, cx, cy, r), MAGMPC_ERROR_BAD_INPUT);  // one slot
    EXPECT_EQ(rt_api_set_obstacles(1, cx, cy, r + 1), MAGMPC_ERROR_BAD_INPUT);  // negative radius
    EXPECT_EQ(rt_api_set_obstacles(1, cx, cy, r), MAGMPC_OK);  // far from the path: inactive
    EXPECT_EQ(rt_api_set_obstacle_linearization(2), MAGMPC_ERROR_BAD_INPUT);
    EXPECT_EQ(rt_api_set_obstacle_linearization(MAGMPC_UNICYCLE_OBSTACLES_AT_PREDICTION), MAGMPC_OK);
    const double bad_u[2] = {nan, 0};
    EXPECT_EQ(rt_api_set_previous_input(bad_u), MAGMPC_ERROR_BAD_INPUT);
    EXPECT_EQ(rt_api_set_previous_input(nullptr), MAGMPC_OK);
    EXPECT_EQ(rt_api_solve(nullptr, &status, &iterations), MAGMPC_ERROR_BAD_INPUT);

    ASSERT_EQ(rt_api_solve(state, &status, &iterations), MAGMPC_OK);
    EXPECT_EQ(status, MAGMPC_STATUS_SOLVED);
    EXPECT_GT(iterations, 0);
    ASSERT_EQ(rt_api_get_command(u), MAGMPC_OK);
    EXPECT_GE(u[0], 0.0);
    EXPECT_LE(u[0], 1.0);
    EXPECT_LT(u[1], 0.0);  // 0.1 to the left of the line: turn right, back toward it
    EXPECT_GE(u[1], -0.4);
    double traj_x[3][3], traj_u[2][2];
    ASSERT_EQ(rt_api_get_trajectory(traj_x, traj_u), MAGMPC_OK);
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(traj_x[0][i], state[i], 1e-12) << i;  // x_0 is the measured state
    EXPECT_NEAR(traj_u[0][0], u[0], 1e-9);
    EXPECT_NEAR(traj_u[0][1], u[1], 1e-9);
}
