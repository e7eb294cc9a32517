#include "problem_spec.h"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <limits>
#include <stdexcept>

namespace magmpc::crosscheck {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

[[noreturn]] void fail(const std::string& file, const std::string& what) {
    throw std::runtime_error(file + ": the cross-check cannot read " + what);
}

double number(const YAML::Node& n) {
    const std::string t = n.as<std::string>();
    if (t == ".inf" || t == "+.inf") return kInf;
    if (t == "-.inf") return -kInf;
    return std::stod(t);
}

std::vector<double> numbers(const YAML::Node& n) {
    std::vector<double> out;
    for (const auto& v : n) out.push_back(number(v));
    return out;
}

/// A weight: a diagonal list, or a list of rows.
Matrix weight(const YAML::Node& n, int size) {
    Matrix m(static_cast<std::size_t>(size), std::vector<double>(static_cast<std::size_t>(size), 0.0));
    for (int i = 0; i < size; ++i) {
        const auto row = static_cast<std::size_t>(i);
        if (n[row].IsSequence()) m[row] = numbers(n[row]);
        else m[row][row] = number(n[row]);
    }
    return m;
}

Matrix rows_of(const YAML::Node& n) {
    Matrix m;
    for (const auto& row : n) m.push_back(numbers(row));
    return m;
}

double soft_weight(const YAML::Node& group) { return group && group["soft"] ? number(group["soft"]["weight"]) : 0.0; }

void read_terminal(const YAML::Node& c, ProblemSpec& s) {
    const YAML::Node t = c ? c["terminal"] : YAML::Node();
    if (!t) return;
    const std::string type = t["type"].as<std::string>();
    if (type == "box") {
        s.terminal = TerminalSet::kBox;
        s.terminal_half_widths = numbers(t["half_widths"]);
    } else if (type == "ellipsoid") {
        s.terminal = TerminalSet::kEllipsoid;
        s.terminal_alpha = number(t["alpha"]);
    }
    s.soft_terminal = soft_weight(t);
}

Interval interval(const YAML::Node& n) { return {number(n[0]), number(n[1])}; }

}  // namespace

Eigen::MatrixXd to_eigen(const Matrix& m) {
    Eigen::MatrixXd e(static_cast<Eigen::Index>(m.size()), static_cast<Eigen::Index>(m.empty() ? 0 : m[0].size()));
    for (Eigen::Index i = 0; i < e.rows(); ++i)
        for (Eigen::Index j = 0; j < e.cols(); ++j) e(i, j) = m[static_cast<std::size_t>(i)][static_cast<std::size_t>(j)];
    return e;
}

ProblemSpec read_problem_spec(const std::string& path) {
    YAML::Node root;
    try {
        root = YAML::LoadFile(path);
    } catch (const YAML::Exception& e) {
        fail(path, std::string("the YAML: ") + e.what());
    }
    ProblemSpec s;
    s.file = path;
    s.name = root["name"].as<std::string>();
    s.float32 = !root["precision"] || root["precision"].as<std::string>() == "float32";
    const std::string type = root["model"]["type"].as<std::string>();
    s.model = type == "unicycle" ? ModelType::kUnicycle : type == "ltv" ? ModelType::kLtv : ModelType::kLti;
    s.horizon = root["horizon"].as<int>();
    s.sample_time = number(root["sample_time"]);
    const YAML::Node c = root["constraints"];
    if (s.model == ModelType::kLti) {
        s.A = rows_of(root["model"]["A"]);
        s.B = rows_of(root["model"]["B"]);
        s.nx = static_cast<int>(s.A.size());
        s.nu = static_cast<int>(s.B[0].size());
    } else if (s.model == ModelType::kLtv) {
        s.nx = root["model"]["nx"].as<int>();
        s.nu = root["model"]["nu"].as<int>();
        if (const YAML::Node nominal = root["model"]["nominal"]) {  // the dynamics of P: riccati
            s.A = rows_of(nominal["A"]);
            s.B = rows_of(nominal["B"]);
        }
    }
    const YAML::Node w = root["weights"];
    s.Q = weight(w["Q"], s.nx);
    s.R = w["R"] ? weight(w["R"], s.nu) : Matrix(static_cast<std::size_t>(s.nu), std::vector<double>(static_cast<std::size_t>(s.nu), 0.0));
    if (w["S"]) s.cross = rows_of(w["S"]);
    if (w["P"] && w["P"].IsScalar() && w["P"].as<std::string>() == "riccati") {
        // with a cross weight: u = v − R⁻¹Sᵀx takes it out (Q − SR⁻¹Sᵀ on A − BR⁻¹Sᵀ), the same P
        Eigen::MatrixXd A = to_eigen(s.A), Q = to_eigen(s.Q);
        const Eigen::MatrixXd B = to_eigen(s.B), R = to_eigen(s.R);
        if (!s.cross.empty()) {
            const Eigen::MatrixXd S = to_eigen(s.cross), K = R.ldlt().solve(S.transpose());
            A -= B * K;
            Q -= S * K;
            Q = 0.5 * (Q + Q.transpose()).eval();
        }
        const Eigen::MatrixXd P = solve_dare_doubling(A, B, Q, R);
        s.P.assign(static_cast<std::size_t>(s.nx), std::vector<double>(static_cast<std::size_t>(s.nx)));
        for (int i = 0; i < s.nx; ++i)
            for (int j = 0; j < s.nx; ++j) s.P[static_cast<std::size_t>(i)][static_cast<std::size_t>(j)] = P(i, j);
        s.P_from_riccati = true;
    } else {
        s.P = w["P"] ? weight(w["P"], s.nx) : s.Q;
    }
    read_terminal(c, s);
    if (const YAML::Node solver = root["solver"]) {
        if (solver["eps_abs"]) s.eps_abs = number(solver["eps_abs"]);
        if (solver["eps_rel"]) s.eps_rel = number(solver["eps_rel"]);
    }
    if (s.model == ModelType::kUnicycle) {
        const YAML::Node in = c["input"];
        s.v = interval(in["v"]);
        s.omega = interval(in["omega"]);
        s.soft_input = soft_weight(in);
        if (c["turning"]) s.kappa = number(c["turning"]["kappa"]);
        s.S = w["rate"] ? weight(w["rate"], 2) : Matrix(2, std::vector<double>(2, 0.0));
        if (const YAML::Node rate = c["input_rate"]) {
            if (rate["v"]) s.rate_v = interval(rate["v"]);
            if (rate["omega"]) s.rate_omega = interval(rate["omega"]);
        }
        s.rate = w["rate"] || c["input_rate"];
        if (const YAML::Node ws = c["workspace"]) {
            s.workspace_x = interval(ws["x"]);
            s.workspace_y = interval(ws["y"]);
            s.soft_workspace = soft_weight(ws);
        }
        if (const YAML::Node o = c["obstacles"]) {
            s.max_obstacles = o["max"].as<int>();
            if (o["robot_radius"]) s.robot_radius = number(o["robot_radius"]);
            if (o["safety_margin"]) s.safety_margin = number(o["safety_margin"]);
            s.soft_obstacles = soft_weight(o);
        }
        return s;
    }
    auto bounds = [&](const char* group, int n, std::vector<double>& lo, std::vector<double>& hi, double& soft) {
        lo.assign(static_cast<std::size_t>(n), -kInf);
        hi.assign(static_cast<std::size_t>(n), kInf);
        const YAML::Node g = c ? c[group] : YAML::Node();
        if (!g) return;
        if (g["lower"]) lo = numbers(g["lower"]);
        if (g["upper"]) hi = numbers(g["upper"]);
        soft = soft_weight(g);
    };
    bounds("input", s.nu, s.u_lo, s.u_hi, s.soft_input);
    bounds("state", s.nx, s.x_lo, s.x_hi, s.soft_state);
    double hard = 0;
    bounds("input_rate", s.nu, s.rate_lo, s.rate_hi, hard);
    s.S = w["rate"] ? weight(w["rate"], s.nu) : Matrix(static_cast<std::size_t>(s.nu), std::vector<double>(static_cast<std::size_t>(s.nu), 0.0));
    s.rate = w["rate"] || (c && c["input_rate"]);
    s.tracking = root["tracking"] && root["tracking"].as<bool>();
    if (s.model == ModelType::kLti && root["model"]["c"]) {
        s.c = numbers(root["model"]["c"]);
        for (const double v : s.c) s.affine = s.affine || v != 0.0;
    }
    if (s.model == ModelType::kLtv && root["model"]["affine"]) s.affine = root["model"]["affine"].as<bool>();
    if (c && c["rows"])
        for (const auto& g : c["rows"]) {
            RowGroupSpec group;
            group.name = g["name"].as<std::string>();
            group.coupled = g["C"] && g["D"];
            group.on_state = g["C"] && !g["D"];
            group.coefficients = rows_of(g["C"] ? g["C"] : g["D"]);
            if (group.coupled) group.input_coefficients = rows_of(g["D"]);
            const auto n = group.coefficients.size();
            group.lo = g["lower"] ? numbers(g["lower"]) : std::vector<double>(n, -kInf);
            group.hi = g["upper"] ? numbers(g["upper"]) : std::vector<double>(n, kInf);
            group.soft = soft_weight(g);
            group.first = group.on_state ? 1 : 0;
            group.last = group.on_state ? s.horizon : s.horizon - 1;
            if (const YAML::Node st = g["stages"]) {
                if (st.IsScalar() && st.as<std::string>() == "terminal") group.first = s.horizon;
                else if (st.IsSequence()) {
                    group.first = st[0].as<int>();
                    group.last = st[1].as<int>();
                }
            }
            s.groups.push_back(group);
        }
    return s;
}

Eigen::MatrixXd solve_dare_doubling(const Eigen::MatrixXd& A0, const Eigen::MatrixXd& B, const Eigen::MatrixXd& Q,
                                    const Eigen::MatrixXd& R) {
    const Eigen::LLT<Eigen::MatrixXd> r(R);
    if (r.info() != Eigen::Success) throw std::runtime_error("the doubling algorithm for P: riccati needs R ≻ 0");
    const auto n = A0.rows();
    Eigen::MatrixXd A = A0, G = B * r.solve(B.transpose()), H = Q;
    const Eigen::MatrixXd I = Eigen::MatrixXd::Identity(n, n);
    for (int it = 0; it < 100; ++it) {
        const Eigen::PartialPivLU<Eigen::MatrixXd> W(I + G * H);
        const Eigen::MatrixXd WA = W.solve(A), WG = W.solve(G);
        const Eigen::MatrixXd H_next = H + A.transpose() * H * WA;
        G = G + A * WG * A.transpose();
        A = A * WA;
        const double change = (H_next - H).lpNorm<Eigen::Infinity>();
        H = 0.5 * (H_next + H_next.transpose());
        G = 0.5 * (G + G.transpose());
        if (!H.allFinite()) break;
        if (change <= 1e-15 * std::max(1.0, H.lpNorm<Eigen::Infinity>())) return H;
    }
    throw std::runtime_error("the doubling algorithm for P: riccati did not converge");
}

double dare_residual(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, const Eigen::MatrixXd& Q, const Eigen::MatrixXd& R,
                     const Eigen::MatrixXd& P) {
    const Eigen::MatrixXd BtPA = B.transpose() * P * A;
    const Eigen::MatrixXd rhs = Q + A.transpose() * P * A - BtPA.transpose() * (R + B.transpose() * P * B).ldlt().solve(BtPA);
    return (rhs - P).lpNorm<Eigen::Infinity>() / std::max(1.0, P.lpNorm<Eigen::Infinity>());
}

}  // namespace magmpc::crosscheck
