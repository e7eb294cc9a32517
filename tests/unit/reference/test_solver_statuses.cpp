// Hand-built problems whose answer is known: infeasible, unbounded, degenerate and edge cases.
#include <gtest/gtest.h>

#include <cmath>

#include "kkt_check.h"
#include "magmpc/reference/reference_solver.h"

namespace {

using magmpc::reference::kInfinity;
using magmpc::reference::QpProblem;
using magmpc::reference::Result;
using magmpc::reference::SparseMatrix;
using magmpc::reference::Status;
using magmpc::reference::Vector;

SparseMatrix dense_to_sparse(const Eigen::MatrixXd& m) { return m.sparseView(); }

/// A QP from dense data; empty l means no rows.
QpProblem make_qp(const Eigen::MatrixXd& P, const Vector& q, const Eigen::MatrixXd& A, const Vector& l,
                  const Vector& u, const Vector& lb, const Vector& ub) {
    QpProblem qp;
    qp.P = dense_to_sparse(P);
    qp.q = q;
    qp.A = dense_to_sparse(A);
    qp.l = l;
    qp.u = u;
    qp.lb = lb;
    qp.ub = ub;
    return qp;
}

Vector vec(std::initializer_list<double> v) {
    Vector out(static_cast<Eigen::Index>(v.size()));
    Eigen::Index k = 0;
    for (double x : v) out[k++] = x;
    return out;
}

void expect_optimal(const QpProblem& qp, const Result& r, double objective) {
    ASSERT_EQ(r.status, Status::kSolved) << r.message;
    EXPECT_NEAR(r.objective, objective, 1e-8 * (1.0 + std::abs(objective)));
    EXPECT_TRUE(magmpc::test::kkt_holds(qp, r, 1e-8, 1e-8));
}

TEST(SolverStatus, PrimalInfeasibleRowAgainstBounds) {
    // x1 + x2 ≥ 3 with 0 ≤ x ≤ 1.
    auto qp = make_qp(Eigen::MatrixXd::Identity(2, 2), vec({1, 1}), Eigen::MatrixXd::Ones(1, 2), vec({3}),
                      vec({kInfinity}), vec({0, 0}), vec({1, 1}));
    EXPECT_EQ(magmpc::reference::solve(qp).status, Status::kPrimalInfeasible);
}

TEST(SolverStatus, PrimalInfeasibleInconsistentEqualities) {
    // x1 + x2 = 1 and x1 + x2 = 2, free variables. (With a linear objective the problem would also be
    // unbounded along x1 + x2 = const, so P = I keeps the answer unique.)
    Eigen::MatrixXd A = Eigen::MatrixXd::Ones(2, 2);
    auto qp = make_qp(Eigen::MatrixXd::Identity(2, 2), vec({1, 0}), A, vec({1, 2}), vec({1, 2}),
                      vec({-kInfinity, -kInfinity}), vec({kInfinity, kInfinity}));
    EXPECT_EQ(magmpc::reference::solve(qp).status, Status::kPrimalInfeasible);
}

TEST(SolverStatus, PrimalAndDualInfeasibleLpIsReportedInfeasible) {
    // min x1 over the empty set {x1 + x2 = 1, x1 + x2 = 2}: both infeasibilities hold; either status is right.
    Eigen::MatrixXd A = Eigen::MatrixXd::Ones(2, 2);
    auto qp = make_qp(Eigen::MatrixXd::Zero(2, 2), vec({1, 0}), A, vec({1, 2}), vec({1, 2}),
                      vec({-kInfinity, -kInfinity}), vec({kInfinity, kInfinity}));
    const auto status = magmpc::reference::solve(qp).status;
    EXPECT_TRUE(status == Status::kPrimalInfeasible || status == Status::kDualInfeasible)
        << magmpc::reference::status_name(status);
}

TEST(SolverStatus, PrimalInfeasibleCrossingRows) {
    // min x² with rows x ≥ 2 and x ≤ 1.
    Eigen::MatrixXd A(2, 1);
    A << 1, 1;
    auto qp = make_qp(Eigen::MatrixXd::Identity(1, 1), vec({0}), A, vec({2, -kInfinity}), vec({kInfinity, 1}),
                      vec({-kInfinity}), vec({kInfinity}));
    EXPECT_EQ(magmpc::reference::solve(qp).status, Status::kPrimalInfeasible);
}

TEST(SolverStatus, PrimalInfeasibleFoundByPresolve) {
    // x1 fixed at 1, row 2·x1 ∈ [3, 4] has no free variable left.
    Eigen::MatrixXd A(1, 2);
    A << 2, 0;
    auto qp = make_qp(Eigen::MatrixXd::Identity(2, 2), vec({0, 0}), A, vec({3}), vec({4}), vec({1, 0}), vec({1, 5}));
    const auto r = magmpc::reference::solve(qp);
    EXPECT_EQ(r.status, Status::kPrimalInfeasible);
    EXPECT_NE(r.message.find("presolve"), std::string::npos) << r.message;
}

TEST(SolverStatus, DualInfeasibleLp) {
    // min −x1 − x2, x ≥ 0, x1 − x2 ≤ 1.
    Eigen::MatrixXd A(1, 2);
    A << 1, -1;
    auto qp = make_qp(Eigen::MatrixXd::Zero(2, 2), vec({-1, -1}), A, vec({-kInfinity}), vec({1}), vec({0, 0}),
                      vec({kInfinity, kInfinity}));
    EXPECT_EQ(magmpc::reference::solve(qp).status, Status::kDualInfeasible);
}

TEST(SolverStatus, DualInfeasibleQpAlongNullSpaceOfP) {
    // min x1² − x2 s.t. x1 + x2 ≥ 0, free variables: x2 → ∞ in P's null space.
    Eigen::MatrixXd P = Eigen::MatrixXd::Zero(2, 2);
    P(0, 0) = 2;
    auto qp = make_qp(P, vec({0, -1}), Eigen::MatrixXd::Ones(1, 2), vec({0}), vec({kInfinity}),
                      vec({-kInfinity, -kInfinity}), vec({kInfinity, kInfinity}));
    EXPECT_EQ(magmpc::reference::solve(qp).status, Status::kDualInfeasible);
}

TEST(SolverStatus, DegenerateLpWithManyOptima) {
    // min x1 + x2 s.t. x1 + x2 ≥ 1, x ≥ 0: a whole edge is optimal, objective 1.
    auto qp = make_qp(Eigen::MatrixXd::Zero(2, 2), vec({1, 1}), Eigen::MatrixXd::Ones(1, 2), vec({1}),
                      vec({kInfinity}), vec({0, 0}), vec({kInfinity, kInfinity}));
    const auto r = magmpc::reference::solve(qp);
    expect_optimal(qp, r, 1.0);
}

TEST(SolverStatus, DegenerateVertex) {
    // min −x1 − x2 with x1 + x2 ≤ 1, x1 − x2 ≤ 1, −x1 + x2 ≤ 1, x ≥ 0: three constraints meet at (1, 0)…
    // and the optimum is the edge x1 + x2 = 1 with objective −1.
    Eigen::MatrixXd A(3, 2);
    A << 1, 1, 1, -1, -1, 1;
    auto qp = make_qp(Eigen::MatrixXd::Zero(2, 2), vec({-1, -1}), A, vec({-kInfinity, -kInfinity, -kInfinity}),
                      vec({1, 1, 1}), vec({0, 0}), vec({kInfinity, kInfinity}));
    expect_optimal(qp, magmpc::reference::solve(qp), -1.0);
}

TEST(SolverStatus, DependentEqualityRows) {
    // Rows 1 and 2 repeat each other, row 3 is their sum doubled: rank 1. min ½‖x‖² s.t. x1 + x2 = 2.
    Eigen::MatrixXd A(3, 2);
    A << 1, 1, 1, 1, 2, 2;
    auto qp = make_qp(Eigen::MatrixXd::Identity(2, 2), vec({0, 0}), A, vec({2, 2, 4}), vec({2, 2, 4}),
                      vec({-kInfinity, -kInfinity}), vec({kInfinity, kInfinity}));
    const auto r = magmpc::reference::solve(qp);
    expect_optimal(qp, r, 1.0);
    EXPECT_NEAR(r.x[0], 1.0, 1e-8);
    EXPECT_NEAR(r.x[1], 1.0, 1e-8);
}

TEST(SolverStatus, UnconstrainedQp) {
    Eigen::MatrixXd P(2, 2);
    P << 4, 1, 1, 3;
    const Vector q = vec({1, 2});
    auto qp = make_qp(P, q, Eigen::MatrixXd::Zero(0, 2), Vector(0), Vector(0), vec({-kInfinity, -kInfinity}),
                      vec({kInfinity, kInfinity}));
    const Vector x = -P.ldlt().solve(q);
    const auto r = magmpc::reference::solve(qp);
    expect_optimal(qp, r, 0.5 * x.dot(P * x) + q.dot(x));
    EXPECT_LE((r.x - x).lpNorm<Eigen::Infinity>(), 1e-9);
}

TEST(SolverStatus, AllVariablesFixed) {
    Eigen::MatrixXd A(1, 2);
    A << 1, 1;
    auto qp = make_qp(Eigen::MatrixXd::Identity(2, 2), vec({1, 0}), A, vec({0}), vec({5}), vec({1, 2}), vec({1, 2}));
    qp.c = 0.5;
    const auto r = magmpc::reference::solve(qp);
    expect_optimal(qp, r, 0.5 * (1 + 4) + 1 + 0.5);
}

TEST(SolverStatus, FreeRowsAreIgnored) {
    Eigen::MatrixXd A(1, 1);
    A << 1;
    auto qp = make_qp(Eigen::MatrixXd::Identity(1, 1), vec({-1}), A, vec({-kInfinity}), vec({kInfinity}),
                      vec({-kInfinity}), vec({kInfinity}));
    const auto r = magmpc::reference::solve(qp);
    expect_optimal(qp, r, -0.5);
    EXPECT_EQ(r.y[0], 0.0);
}

TEST(SolverStatus, InvalidProblems) {
    auto qp = make_qp(Eigen::MatrixXd::Identity(1, 1), vec({0}), Eigen::MatrixXd::Ones(1, 1), vec({2}), vec({1}),
                      vec({0}), vec({1}));
    EXPECT_EQ(magmpc::reference::solve(qp).status, Status::kInvalidProblem);  // l > u
    qp.l[0] = 0;
    qp.q[0] = std::nan("");
    EXPECT_EQ(magmpc::reference::solve(qp).status, Status::kInvalidProblem);  // NaN
    qp.q[0] = 0;
    qp.P.resize(2, 2);
    EXPECT_EQ(magmpc::reference::solve(qp).status, Status::kInvalidProblem);  // wrong size
}

TEST(SolverStatus, StatusNames) {
    EXPECT_STREQ(magmpc::reference::status_name(Status::kSolved), "solved");
    EXPECT_STREQ(magmpc::reference::status_name(Status::kPrimalInfeasible), "primal_infeasible");
    EXPECT_STREQ(magmpc::reference::status_name(Status::kDualInfeasible), "dual_infeasible");
    EXPECT_STREQ(magmpc::reference::status_name(Status::kMaxIterations), "max_iterations");
    EXPECT_STREQ(magmpc::reference::status_name(Status::kNumericalError), "numerical_error");
}

}  // namespace
