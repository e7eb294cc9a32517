// The linear models of an MPC spec: `ltv` (nx, nu given; A_k, B_k set at run time) and `lti` (A, B in the
// spec; P may come from the discrete algebraic Riccati equation). They regulate the state to the origin of
// the user's coordinates, or track references set at run time (`tracking: true`): x_{k+1} = A_k x_k + B_k u_k
// (+ c_k: `c:` in `model`, or `model.affine: true` for ltv), box bounds on every input and state and named groups of
// general rows (`constraints.rows`; all bounds per stage at run time if the user wishes), and a terminal set.
#include <Eigen/Dense>
#include <complex>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <limits>

#include "spec_parts.h"

namespace magmpc::gen::detail {

namespace {

// Stage matrices are dense on the board; beyond this the spec is refused at its line (what fits a board's memory is
// the manifest's workspace and the spec's `solver.max_workspace_bytes`).
constexpr int kMaxDimension = 64;
constexpr double kInf = std::numeric_limits<double>::infinity();

Eigen::MatrixXd to_eigen(const Matrix& m) {
    const auto rows = static_cast<Eigen::Index>(m.size());
    const auto cols = rows ? static_cast<Eigen::Index>(m[0].size()) : 0;
    Eigen::MatrixXd e(rows, cols);
    for (Eigen::Index i = 0; i < rows; ++i)
        for (Eigen::Index j = 0; j < cols; ++j) e(i, j) = m[static_cast<std::size_t>(i)][static_cast<std::size_t>(j)];
    return e;
}

Matrix from_eigen(const Eigen::MatrixXd& e) {
    Matrix m(static_cast<std::size_t>(e.rows()), std::vector<double>(static_cast<std::size_t>(e.cols())));
    for (Eigen::Index i = 0; i < e.rows(); ++i)
        for (Eigen::Index j = 0; j < e.cols(); ++j) m[static_cast<std::size_t>(i)][static_cast<std::size_t>(j)] = e(i, j);
    return m;
}

/// A dense matrix: a list of `rows` lists of equal length (`cols` of them when cols > 0).
Matrix matrix(const Reader& r, const YAML::Node& node, const std::string& path, std::size_t rows, std::size_t cols) {
    if (!node.IsSequence() || node.size() == 0 || (rows > 0 && node.size() != rows))
        r.fail(node, "'" + path + "' must be a list of " + (rows ? std::to_string(rows) + " " : "") + "rows");
    if (!node[0].IsSequence() || node[0].size() == 0) r.fail(node, "'" + path + "' must be a list of rows (lists of numbers)");
    const std::size_t width = cols > 0 ? cols : node[0].size();
    Matrix m;
    for (std::size_t i = 0; i < node.size(); ++i) m.push_back(r.numbers(node[i], path + "[" + std::to_string(i) + "]", width));
    return m;
}

/// A bound: a number, or .inf / -.inf for none (on the side it is given).
double bound(const Reader& r, const YAML::Node& node, const std::string& path, bool upper) {
    if (node.IsScalar()) {
        const std::string t = node.Scalar();
        if (t == (upper ? ".inf" : "-.inf") || (upper && t == "+.inf")) return upper ? kInf : -kInf;
        if (t == ".inf" || t == "-.inf" || t == "+.inf")
            r.fail(node, "'" + path + "' is " + t + ": a " + (upper ? "upper" : "lower") + " bound of that sign excludes everything");
    }
    return r.number(node, path);
}

/// `lower` / `upper` lists of n bounds of a group (absent group or side: unbounded).
void bounds(const Reader& r, const YAML::Node& group, const std::string& path, std::size_t n, std::vector<double>& lo,
            std::vector<double>& hi, const std::vector<std::string>& keys = {"lower", "upper", "soft"}) {
    lo.assign(n, -kInf);
    hi.assign(n, kInf);
    if (!group) return;
    r.check_keys(group, path, keys);
    for (const bool upper : {false, true}) {
        const char* key = upper ? "upper" : "lower";
        const YAML::Node list = group[key];
        if (!list) continue;
        if (!list.IsSequence() || list.size() != n)
            r.fail(list, "'" + path + "." + key + "' must be a list of " + std::to_string(n) + " bounds (numbers or " +
                             (upper ? ".inf" : "-.inf") + ")");
        for (std::size_t i = 0; i < n; ++i)
            (upper ? hi : lo)[i] = bound(r, list[i], path + "." + key + "[" + std::to_string(i) + "]", upper);
    }
    for (std::size_t i = 0; i < n; ++i)
        if (lo[i] > hi[i])
            r.fail(group["lower"], "'" + path + "' entry " + std::to_string(i) + ": the lower bound " + Reader::number_text(lo[i]) +
                                       " exceeds the upper bound " + Reader::number_text(hi[i]));
}

/// A C identifier (a group's name becomes part of the generated API's names).
bool is_identifier(const std::string& t) {
    if (t.empty() || !(std::isalpha(static_cast<unsigned char>(t[0])) || t[0] == '_')) return false;
    for (const char ch : t)
        if (!(std::isalnum(static_cast<unsigned char>(ch)) || ch == '_')) return false;
    return true;
}

/// `constraints.rows`: a list of groups, each {name, C or D, lower/upper, soft, stages}.
std::vector<RowGroup> parse_row_groups(const Reader& r, const YAML::Node& list, int nx, int nu, int horizon,
                                       const std::string& path) {
    if (!list.IsSequence() || list.size() == 0) r.fail(list, "'" + path + "' must be a list of row groups");
    std::vector<RowGroup> groups;
    for (std::size_t g = 0; g < list.size(); ++g) {
        const YAML::Node node = list[g];
        const std::string at = path + "[" + std::to_string(g) + "]";
        r.expect_map(node, at);
        r.check_keys(node, at, {"name", "C", "D", "lower", "upper", "soft", "stages"});
        RowGroup group;
        group.name = r.text(r.required(node, "name", at), at + ".name");
        if (!is_identifier(group.name))
            r.fail(node["name"], "'" + at + ".name' must be a C identifier (letters, digits, '_'): it names the group in the generated API");
        for (const auto& other : groups)
            if (other.name == group.name) r.fail(node["name"], "'" + at + ".name': a second group named '" + group.name + "'");
        if (!node["C"] && !node["D"])
            r.fail(node, "'" + at + "' needs its rows: C (on the state), D (on the input) or both (C x_k + D u_k)");
        group.coupled = node["C"] && node["D"];
        group.on_state = node["C"] && !node["D"];
        // a coupled group's row i is C[i] x_k + D[i] u_k: zero only when both parts are
        const auto read_rows = [&](const char* key, std::size_t width, const char* what, Matrix& out) {
            const YAML::Node m = node[key];
            if (!m.IsSequence() || m.size() == 0)
                r.fail(m, "'" + at + "." + key + "' must be a non-empty list of rows of " + std::to_string(width) + " numbers");
            for (std::size_t i = 0; i < m.size(); ++i) {
                if (!m[i].IsSequence() || m[i].size() != width)
                    r.fail(m[i], "'" + at + "." + key + "[" + std::to_string(i) + "]' must be a row of " + std::to_string(width) +
                                     " numbers (the " + what + ")");
                out.push_back(r.numbers(m[i], at + "." + key + "[" + std::to_string(i) + "]", width));
            }
        };
        if (node["C"]) read_rows("C", static_cast<std::size_t>(nx), "states", group.coefficients);
        if (node["D"]) read_rows("D", static_cast<std::size_t>(nu), "inputs", group.coupled ? group.input_coefficients : group.coefficients);
        if (group.coupled && group.coefficients.size() != group.input_coefficients.size())
            r.fail(node["D"], "'" + at + "': C has " + std::to_string(group.coefficients.size()) + " rows and D " +
                                  std::to_string(group.input_coefficients.size()) + ": a coupled group's row i is C[i] x_k + D[i] u_k");
        for (std::size_t i = 0; i < group.coefficients.size(); ++i) {
            double norm = 0;
            for (const double v : group.coefficients[i]) norm = std::max(norm, std::fabs(v));
            if (group.coupled)
                for (const double v : group.input_coefficients[i]) norm = std::max(norm, std::fabs(v));
            const char* key = group.on_state || group.coupled ? "C" : "D";
            if (!(norm > 0)) r.fail(node[key][i], "'" + at + "." + key + "[" + std::to_string(i) + "]' is a zero row: it constrains nothing");
        }
        if (!node["lower"] && !node["upper"]) r.fail(node, "'" + at + "' needs 'lower' and/or 'upper' bounds");
        bounds(r, node, at, group.coefficients.size(), group.lo, group.hi, {"name", "C", "D", "lower", "upper", "soft", "stages"});
        group.soft = parse_soft(r, node, at);
        // stages: `all` (default), `terminal` (a state group: x_N only), or [first, last] in the group's numbering
        const int lowest = group.on_state ? 1 : 0, highest = group.on_state ? horizon : horizon - 1;
        group.first_stage = lowest;
        group.last_stage = highest;
        if (const YAML::Node st = node["stages"]) {
            if (st.IsScalar() && st.Scalar() == "all") {
            } else if (st.IsScalar() && st.Scalar() == "terminal") {
                if (!group.on_state) r.fail(st, "'" + at + ".stages: terminal' is for a group on the state (C): an input has no terminal stage");
                group.first_stage = horizon;
            } else if (st.IsSequence() && st.size() == 2) {
                const std::string range = std::to_string(lowest) + ".." + std::to_string(highest);
                group.first_stage = r.integer(st[0], at + ".stages[0]", lowest, highest);
                group.last_stage = r.integer(st[1], at + ".stages[1]", group.first_stage, highest);
                (void)range;
            } else {
                r.fail(st, "'" + at + ".stages' must be all, terminal or [first, last] (" + (group.on_state ? "x_1..x_N: 1.." : "u_0..u_{N-1}: 0..") +
                               std::to_string(highest) + ")");
            }
        }
        groups.push_back(std::move(group));
    }
    return groups;
}

/// `weights.S` (nx × nu): the cross weight of x_k and u_k; the stage cost [[Q, S], [Sᵀ, R]] must stay positive
/// semidefinite (else the QP is unbounded or nonconvex).
Matrix parse_cross_weight(const Reader& r, const YAML::Node& node, const Matrix& Q, const Matrix& R) {
    const std::size_t nx = Q.size(), nu = R.size();
    if (!node.IsSequence() || node.size() != nx)
        r.fail(node, "'weights.S' must be " + std::to_string(nx) + " rows (the states) of " + std::to_string(nu) + " numbers (the inputs)");
    Matrix S;
    for (std::size_t i = 0; i < nx; ++i) {
        if (!node[i].IsSequence() || node[i].size() != nu)
            r.fail(node[i], "'weights.S[" + std::to_string(i) + "]' must be a row of " + std::to_string(nu) + " numbers (the inputs)");
        S.push_back(r.numbers(node[i], "weights.S[" + std::to_string(i) + "]", nu));
    }
    const Eigen::MatrixXd s = to_eigen(S);
    Eigen::MatrixXd H(static_cast<Eigen::Index>(nx + nu), static_cast<Eigen::Index>(nx + nu));
    H << to_eigen(Q), s, s.transpose(), to_eigen(R);
    const Eigen::VectorXd lambda = Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(H).eigenvalues();
    const double top = std::max(lambda.cwiseAbs().maxCoeff(), std::numeric_limits<double>::min());
    if (lambda.minCoeff() < -1e-12 * top)
        r.fail(node, "'weights.S' makes the stage cost indefinite: [[Q, S], [Sᵀ, R]] has the eigenvalue " +
                         Reader::number_text(lambda.minCoeff()) + " (it must be positive semidefinite)");
    return S;
}

void reject_unicycle_keys(const Reader& r, const YAML::Node& root, const YAML::Node& constraints) {
    if (root["length_unit"])
        r.fail(root["length_unit"], "'length_unit' belongs to the unicycle model (a linear model's units are the user's)");
    if (!constraints || !constraints.IsMap()) return;  // (not a map: its own check says so)
    for (const char* key : {"turning", "workspace", "obstacles"})
        if (constraints[key])
            r.fail(constraints[key], std::string("'constraints.") + key +
                                         "' belongs to the unicycle model (a linear model has 'input', 'state' and 'terminal')");
}

}  // namespace

Matrix solve_dare_cross(const Matrix& A_, const Matrix& B_, const Matrix& Q_, const Matrix& R_, const Matrix& S_) {
    // x ᵀQx + 2xᵀSu + uᵀRu with u = v − R⁻¹Sᵀx is xᵀ(Q − SR⁻¹Sᵀ)x + vᵀRv for x⁺ = (A − BR⁻¹Sᵀ)x + Bv: the same P.
    const Eigen::MatrixXd A = to_eigen(A_), B = to_eigen(B_), Q = to_eigen(Q_), R = to_eigen(R_), S = to_eigen(S_);
    const Eigen::LLT<Eigen::MatrixXd> llt(R);
    if (llt.info() != Eigen::Success || !(R.norm() > 0))
        throw std::runtime_error("with a cross weight S, P: riccati needs R positive definite");
    const Eigen::MatrixXd K = llt.solve(S.transpose());
    const Eigen::MatrixXd Qs = Q - S * K, As = A - B * K;
    return solve_dare(from_eigen(As), B_, from_eigen(0.5 * (Qs + Qs.transpose())), R_);
}

Matrix solve_dare(const Matrix& A_, const Matrix& B_, const Matrix& Q_, const Matrix& R_) {
    const Eigen::MatrixXd A = to_eigen(A_), B = to_eigen(B_), Q = to_eigen(Q_), R = to_eigen(R_);
    // Stabilisability first (PBH test: every mode with |λ| ≥ 1 reachable from B): without it the iteration
    // below only stops at its cap, slowly for a marginal mode (a fuzzer's case: λ = 1 with a zero row of B).
    {
        const Eigen::Index n = A.rows();
        const Eigen::VectorXcd lambdas = A.eigenvalues();
        for (Eigen::Index i = 0; i < lambdas.size(); ++i) {
            const std::complex<double> l = lambdas[i];
            if (std::abs(l) < 1.0 - 1e-9) continue;
            Eigen::MatrixXcd pbh(n, n + B.cols());
            pbh << A.cast<std::complex<double>>() - l * Eigen::MatrixXcd::Identity(n, n), B.cast<std::complex<double>>();
            const Eigen::VectorXd sv = Eigen::JacobiSVD<Eigen::MatrixXcd>(pbh).singularValues();
            if (sv[n - 1] <= 1e-9 * std::max(1.0, sv[0]))
                throw std::runtime_error("(A, B) is not stabilisable: B cannot steer the mode at eigenvalue " +
                                         Reader::number_text(l.real()) +
                                         (std::abs(l.imag()) > 0 ? " ± " + Reader::number_text(std::abs(l.imag())) + "i" : std::string()));
        }
    }
    const Eigen::Index n = A.rows();
    const auto gain = [&](const Eigen::MatrixXd& P, Eigen::LDLT<Eigen::MatrixXd>& ldlt) {
        const Eigen::MatrixXd M = R + B.transpose() * P * B;
        ldlt.compute(M);
        // relative to M itself: weights in small units are small numbers, not a singular matrix
        if (ldlt.info() != Eigen::Success || !(M.norm() > 0.0) || !(ldlt.vectorD().minCoeff() > 1e-12 * M.norm()))
            throw std::runtime_error("R + BᵀPB is singular during the Riccati iteration (R = 0 needs B of full column rank)");
        return Eigen::MatrixXd(ldlt.solve(B.transpose() * P * A));
    };
    const auto radius_of = [](const Eigen::MatrixXd& M) { return M.eigenvalues().cwiseAbs().maxCoeff(); };
    const auto residual = [&](const Eigen::MatrixXd& P) {
        Eigen::LDLT<Eigen::MatrixXd> ldlt;
        const Eigen::MatrixXd K = gain(P, ldlt);
        return (Q + A.transpose() * P * (A - B * K) - P).norm() / std::max(P.norm(), std::numeric_limits<double>::min());
    };
    // Newton's method on the equation (Hewer): from a stabilising gain K, P solves the closed loop's Lyapunov
    // equation P = (A − BK)ᵀ P (A − BK) + Q + KᵀRK, and K is recomputed from P. Every gain stays stabilising
    // and P decreases to the stabilising solution quadratically — where the value iteration below converges
    // only linearly, at the square of the closed loop's spectral radius (with R = 0 that radius can sit near 1
    // for a perfectly regular problem). The Lyapunov equation is solved through its Kronecker form up to
    // kKroneckerDimension states (exact, n⁶ work), beyond by Smith's doubling (n³ per squaring; the closed loop is
    // stable, so Σ (Aᵀ)^i W A^i converges, the terms' norm squaring away).
    constexpr Eigen::Index kKroneckerDimension = 12;
    const auto lyapunov = [&](const Eigen::MatrixXd& closed, const Eigen::MatrixXd& W) {
        if (n <= kKroneckerDimension) {
            const Eigen::MatrixXd I = Eigen::MatrixXd::Identity(n * n, n * n);
            Eigen::MatrixXd kron(n * n, n * n);
            for (Eigen::Index i = 0; i < n; ++i)
                for (Eigen::Index j = 0; j < n; ++j) kron.block(i * n, j * n, n, n) = closed(j, i) * closed.transpose();
            const Eigen::VectorXd vec = (I - kron).partialPivLu().solve(Eigen::Map<const Eigen::VectorXd>(W.data(), n * n));
            return Eigen::MatrixXd(Eigen::Map<const Eigen::MatrixXd>(vec.data(), n, n));
        }
        Eigen::MatrixXd X = W, power = closed.transpose();
        for (int squaring = 0; squaring < 200; ++squaring) {
            const Eigen::MatrixXd term = power * X * power.transpose();
            X += term;
            power = power * power;
            if (!(term.norm() > 1e-17 * X.norm())) break;
        }
        return X;
    };
    const auto newton = [&](Eigen::MatrixXd K, Eigen::MatrixXd& P) {
        double best = std::numeric_limits<double>::infinity();
        for (int it = 0; it < 60; ++it) {
            const Eigen::MatrixXd closed = A - B * K;
            Eigen::MatrixXd W = Q + K.transpose() * R * K;
            Eigen::MatrixXd next = lyapunov(closed, W);
            next = 0.5 * (next + next.transpose());
            if (!next.allFinite()) return false;
            const double change = (next - P).norm();
            P = next;
            Eigen::LDLT<Eigen::MatrixXd> ldlt;
            K = gain(P, ldlt);
            if (change <= 1e-14 * P.norm()) break;
            if (it > 4 && change >= best) break;  // rounding floor reached
            best = std::min(best, change);
        }
        return residual(P) <= 1e-10;
    };
    const auto accept = [&](const Eigen::MatrixXd& P) {
        Eigen::LDLT<Eigen::MatrixXd> ldlt;
        const double radius = radius_of(A - B * gain(P, ldlt));
        if (!(radius < 1.0 - 1e-9))
            throw std::runtime_error("the Riccati solution does not stabilise (A, B): closed-loop spectral radius " +
                                     Reader::number_text(radius) + " (is (Q, A) detectable?)");
        return from_eigen(P);
    };
    Eigen::MatrixXd P = Q;
    // Value iteration until its gain stabilises (A, B), then Newton's method from that gain; the closed-loop
    // spectral radius is checked at the end, so a non-stabilising limit is never returned.
    for (int it = 0; it < 200000; ++it) {
        Eigen::LDLT<Eigen::MatrixXd> ldlt;
        const Eigen::MatrixXd K = gain(P, ldlt);
        if (it % 8 == 7 && radius_of(A - B * K) < 1.0 - 1e-9) {
            Eigen::MatrixXd refined = P;
            if (newton(K, refined)) return accept(refined);
        }
        Eigen::MatrixXd next = Q + A.transpose() * P * (A - B * K);
        next = 0.5 * (next + next.transpose());
        if (!next.allFinite() || next.norm() > 1e12)
            throw std::runtime_error("the Riccati iteration diverges: (A, B) is not stabilisable");
        const double change = (next - P).norm();
        P = next;
        if (change <= 1e-13 * P.norm()) return accept(P);
    }
    throw std::runtime_error("the Riccati iteration did not converge in 200000 steps");
}

void parse_linear(const Reader& r, const YAML::Node& root, bool time_varying, Precision precision, MpcSpec& s) {
    const YAML::Node m = root["model"];
    LinearModel lm;
    lm.time_varying = time_varying;
    if (!time_varying) {
        r.check_keys(m, "model", {"type", "A", "B", "c"});
        lm.A = matrix(r, r.required(m, "A", "model"), "model.A", 0, 0);
        if (lm.A[0].size() != lm.A.size()) r.fail(m["A"], "'model.A' must be square (nx×nx)");
        lm.B = matrix(r, r.required(m, "B", "model"), "model.B", lm.A.size(), 0);
        lm.nx = static_cast<int>(lm.A.size());
        lm.nu = static_cast<int>(lm.B[0].size());
        if (lm.nx > kMaxDimension) r.fail(m["A"], "the state dimension must be 1.." + std::to_string(kMaxDimension));
        if (lm.nu > kMaxDimension) r.fail(m["B"], "the input dimension must be 1.." + std::to_string(kMaxDimension));
    } else {
        r.check_keys(m, "model", {"type", "nx", "nu", "affine", "nominal"});
        lm.nx = r.integer(r.required(m, "nx", "model"), "model.nx", 1, kMaxDimension);
        lm.nu = r.integer(r.required(m, "nu", "model"), "model.nu", 1, kMaxDimension);
        if (m["affine"]) lm.affine = r.boolean(m["affine"], "model.affine");
        if (const YAML::Node nominal = m["nominal"]) {  // the dynamics P: riccati is computed for
            r.expect_map(nominal, "model.nominal");
            r.check_keys(nominal, "model.nominal", {"A", "B"});
            const auto nx = static_cast<std::size_t>(lm.nx), nu = static_cast<std::size_t>(lm.nu);
            lm.A = matrix(r, r.required(nominal, "A", "model.nominal"), "model.nominal.A", nx, nx);
            lm.B = matrix(r, r.required(nominal, "B", "model.nominal"), "model.nominal.B", nx, nu);
        }
    }
    if (!time_varying && m["c"]) {
        lm.c = r.numbers(m["c"], "model.c", static_cast<std::size_t>(lm.nx));
        lm.affine = std::any_of(lm.c.begin(), lm.c.end(), [](double v) { return v != 0.0; });
    }
    r.check_keys(root, "", {"name", "precision", "length_unit", "model", "horizon", "sample_time", "weights",
                            "constraints", "tracking", "solver"});
    if (root["tracking"]) lm.tracking = r.boolean(root["tracking"], "tracking");
    reject_unicycle_keys(r, root, root["constraints"]);

    parse_horizon(r, root, s);

    const YAML::Node w = r.required(root, "weights", "");
    r.check_keys(w, "weights", {"Q", "R", "P", "S", "rate", "run_time"});
    if (w["run_time"]) lm.runtime_weights = r.boolean(w["run_time"], "weights.run_time");
    s.Q = parse_weight(r, r.required(w, "Q", "weights"), "weights.Q", lm.nx, true);
    const auto nu = static_cast<std::size_t>(lm.nu);
    s.R = w["R"] ? parse_weight(r, w["R"], "weights.R", lm.nu, true) : Matrix(nu, std::vector<double>(nu, 0.0));
    if (w["S"]) lm.S = parse_cross_weight(r, w["S"], s.Q, s.R);
    if (w["P"] && w["P"].IsScalar() && w["P"].Scalar() == "riccati") {
        if (time_varying && lm.A.empty())
            r.fail(w["P"], "'weights.P: riccati' needs dynamics in the spec: an lti model, or an ltv one's 'model.nominal' A and B");
        try {
            s.P = lm.S.empty() ? solve_dare(lm.A, lm.B, s.Q, s.R) : solve_dare_cross(lm.A, lm.B, s.Q, s.R, lm.S);
        } catch (const std::runtime_error& e) {
            r.fail(w["P"], std::string("'weights.P: riccati': ") + e.what());
        }
        lm.P_from_riccati = true;
    } else {
        s.P = w["P"] ? parse_weight(r, w["P"], "weights.P", lm.nx, true) : s.Q;
    }

    s.S = Matrix(nu, std::vector<double>(nu, 0.0));
    if (const YAML::Node rate = w["rate"]) {  // a weight per input (the steps of two inputs are not coupled)
        const auto d = r.numbers(rate, "weights.rate", nu);
        for (std::size_t i = 0; i < nu; ++i) {
            if (d[i] < 0) r.fail(rate[i], "'weights.rate' must not be negative");
            s.S[i][i] = d[i];
        }
        lm.rate = true;
    }

    const YAML::Node c = root["constraints"];
    if (c) r.check_keys(c, "constraints", {"input", "input_rate", "state", "rows", "terminal"});
    if (c && c["rows"]) lm.groups = parse_row_groups(r, c["rows"], lm.nx, lm.nu, s.horizon, "constraints.rows");
    // No constraints at all is allowed: an undefined node (a default YAML::Node is a defined null).
    const YAML::Node none(YAML::NodeType::Undefined);
    bounds(r, c ? c["input"] : none, "constraints.input", nu, lm.u_lo, lm.u_hi);
    bounds(r, c ? c["state"] : none, "constraints.state", static_cast<std::size_t>(lm.nx), lm.x_lo, lm.x_hi);
    if (c && c["input_rate"]) {  // per second: the box on a step is T·[lower, upper]; hard
        const YAML::Node rate = c["input_rate"];
        if (rate.IsMap() && rate["soft"]) r.fail(rate["soft"], "'constraints.input_rate' is hard (no 'soft')");
        bounds(r, rate, "constraints.input_rate", nu, lm.rate_lo, lm.rate_hi);
        if (!rate["lower"] && !rate["upper"])
            r.fail(rate, "'constraints.input_rate' bounds the inputs' steps: give 'lower' and/or 'upper' (per second)");
        for (std::size_t i = 0; i < nu; ++i)
            if (lm.rate_lo[i] > 0 || lm.rate_hi[i] < 0)
                r.fail(rate, "'constraints.input_rate' entry " + std::to_string(i) +
                                 " must contain 0 (holding the input in force is always allowed)");
        lm.rate = true;
    } else {
        lm.rate_lo.assign(nu, -kInf);
        lm.rate_hi.assign(nu, kInf);
    }
    // In float32 an input whose steps have no bound loses the interior point's Newton pivots: the barrier weight of
    // its bound (a state row on the input in force) cancels in the Riccati recursion (docs/solver.md).
    if (lm.rate && precision == Precision::kFloat32)
        for (std::size_t i = 0; i < nu; ++i)
            if (std::isinf(lm.rate_lo[i]) && std::isinf(lm.rate_hi[i]))
                r.fail(c && c["input_rate"] ? c["input_rate"] : w["rate"],
                       "a float32 spec with input-rate terms bounds every input's steps: input " + std::to_string(i) +
                           " has no bound in 'constraints.input_rate' (float64 does not need it)");
    if (c && c["input"]) lm.soft_input = parse_soft(r, c["input"], "constraints.input");
    if (c && c["state"]) lm.soft_state = parse_soft(r, c["state"], "constraints.state");
    if (c) parse_terminal(r, c, lm.nx, s);
    const Terminal& t = s.terminal;
    if (t.kind == TerminalKind::kBox && t.soft != lm.soft_state)
        r.fail(c["terminal"]["soft"] ? c["terminal"]["soft"] : c["terminal"],
               "a linear model's terminal box is intersected with the last stage's state bounds and shares their "
               "'soft' setting: give 'soft' on 'constraints.state' only");
    if (t.kind == TerminalKind::kBox)
        for (std::size_t i = 0; i < t.half_widths.size(); ++i)
            if (t.half_widths[i] < lm.x_lo[i] || -t.half_widths[i] > lm.x_hi[i])
                r.fail(c["terminal"]["half_widths"], "'constraints.terminal.half_widths' entry " + std::to_string(i) +
                                                         " leaves no terminal state inside 'constraints.state'");
    if (lm.affine && t.kind == TerminalKind::kEllipsoid)
        r.fail(c["terminal"], "an ellipsoidal terminal set together with an affine term in the dynamics is not supported "
                              "(the solver shifts the states by the affine term's response): give a terminal box instead");
    s.model = std::move(lm);
    // Linear models are preconditioned on the board by default: their state scales are the user's.
    s.solver.scaling_iterations = 2;
    parse_solver(r, root, precision, s.terminal.kind, s.solver);
    check_method(r, root, s);
    if (w["S"]) {
        const LinearModel& model = std::get<LinearModel>(s.model);
        if (model.rate) r.fail(w["S"], "'weights.S' together with input-rate terms is not supported yet (the cross weight on the input in force)");
    }
}

}  // namespace magmpc::gen::detail
