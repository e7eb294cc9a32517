#include "spec.h"

#include <yaml-cpp/yaml.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <cctype>
#include <sstream>

namespace magmpc::gen {

namespace {

/// Edit distance, for "did you mean" suggestions.
std::size_t edit_distance(const std::string& a, const std::string& b) {
    std::vector<std::size_t> prev(b.size() + 1), cur(b.size() + 1);
    for (std::size_t j = 0; j <= b.size(); ++j) prev[j] = j;
    for (std::size_t i = 1; i <= a.size(); ++i) {
        cur[0] = i;
        for (std::size_t j = 1; j <= b.size(); ++j)
            cur[j] = std::min({prev[j] + 1, cur[j - 1] + 1, prev[j - 1] + (a[i - 1] == b[j - 1] ? 0 : 1)});
        std::swap(prev, cur);
    }
    return prev[b.size()];
}

/// A plain decimal number: [+-] digits [. digits] [e [+-] digits], as YAML and C both read it (no .inf,
/// no hex, no spaces).
bool is_decimal_number(const std::string& t) {
    std::size_t i = 0;
    auto digits = [&] {
        const std::size_t start = i;
        while (i < t.size() && std::isdigit(static_cast<unsigned char>(t[i]))) ++i;
        return i - start;
    };
    if (i < t.size() && (t[i] == '+' || t[i] == '-')) ++i;
    std::size_t mantissa = digits();
    if (i < t.size() && t[i] == '.') {
        ++i;
        mantissa += digits();
    }
    if (mantissa == 0) return false;
    if (i < t.size() && (t[i] == 'e' || t[i] == 'E')) {
        ++i;
        if (i < t.size() && (t[i] == '+' || t[i] == '-')) ++i;
        if (digits() == 0) return false;
    }
    return i == t.size();
}

/// A C identifier prefix: a lower-case letter, then up to 30 of [a-z0-9_].
bool is_prefix_name(const std::string& t) {
    if (t.empty() || t.size() > 31 || !(t[0] >= 'a' && t[0] <= 'z')) return false;
    for (char c : t)
        if (!((c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_')) return false;
    return true;
}

/// Reads typed values out of YAML nodes; every failure is a SpecError at the node's position.
class Reader {
public:
    explicit Reader(std::string file) : file_(std::move(file)) {}

    [[noreturn]] void fail(const YAML::Node& node, const std::string& message) const {
        const YAML::Mark mark = node.Mark();
        throw SpecError(file_, mark.line + 1, mark.column + 1, message);
    }

    void expect_map(const YAML::Node& node, const std::string& path) const {
        if (!node.IsMap()) fail(node, "'" + path + "' must be a mapping");
    }

    /// Rejects keys not in `allowed`, suggesting the closest allowed key.
    void check_keys(const YAML::Node& map, const std::string& path, const std::vector<std::string>& allowed) const {
        expect_map(map, path);
        for (auto it = map.begin(); it != map.end(); ++it) {
            const std::string key = it->first.as<std::string>();
            if (std::find(allowed.begin(), allowed.end(), key) != allowed.end()) continue;
            std::string best;
            std::size_t best_distance = 3;  // suggest only close matches
            for (const auto& candidate : allowed) {
                const std::size_t dist = edit_distance(key, candidate);
                if (dist < best_distance) {
                    best_distance = dist;
                    best = candidate;
                }
            }
            const std::string where = path.empty() ? "" : " in '" + path + "'";
            fail(it->first, "unknown key '" + key + "'" + where + (best.empty() ? "" : " (did you mean '" + best + "'?)"));
        }
    }

    YAML::Node required(const YAML::Node& map, const std::string& key, const std::string& path) const {
        const YAML::Node node = map[key];
        if (!node) fail(map, "missing required key '" + join(path, key) + "'");
        return node;
    }

    double number(const YAML::Node& node, const std::string& path) const {
        if (!node.IsScalar()) fail(node, "'" + path + "' must be a number");
        const std::string text = node.Scalar();
        if (!is_decimal_number(text)) {
            if (text == ".inf" || text == "-.inf" || text == ".nan") fail(node, "'" + path + "' must be finite, not " + text);
            fail(node, "'" + path + "' must be a number, not '" + text + "'");
        }
        return std::stod(text);
    }

    int integer(const YAML::Node& node, const std::string& path) const {
        const double v = number(node, path);
        if (v != std::floor(v) || std::abs(v) > 1e9) fail(node, "'" + path + "' must be an integer");
        return static_cast<int>(v);
    }

    bool boolean(const YAML::Node& node, const std::string& path) const {
        if (node.IsScalar()) {
            const std::string t = node.Scalar();
            if (t == "true" || t == "on" || t == "yes") return true;
            if (t == "false" || t == "off" || t == "no") return false;
        }
        fail(node, "'" + path + "' must be true or false");
    }

    std::string choice(const YAML::Node& node, const std::string& path, const std::vector<std::string>& options) const {
        if (!node.IsScalar()) fail(node, "'" + path + "' must be one of " + list(options));
        const std::string t = node.Scalar();
        if (std::find(options.begin(), options.end(), t) == options.end())
            fail(node, "'" + path + "' is '" + t + "'; expected one of " + list(options));
        return t;
    }

    std::vector<double> numbers(const YAML::Node& node, const std::string& path, std::size_t count) const {
        if (!node.IsSequence() || node.size() != count)
            fail(node, "'" + path + "' must be a list of " + std::to_string(count) + " numbers");
        std::vector<double> out;
        for (std::size_t i = 0; i < count; ++i) out.push_back(number(node[i], path + "[" + std::to_string(i) + "]"));
        return out;
    }

    Interval interval(const YAML::Node& node, const std::string& path) const {
        const auto v = numbers(node, path, 2);
        if (v[0] > v[1]) fail(node, "'" + path + "' is [" + fmt(v[0]) + ", " + fmt(v[1]) + "]: the lower bound exceeds the upper");
        return {v[0], v[1]};
    }

    /// A weight matrix: a list of n numbers (the diagonal) or n lists of n numbers; symmetric, PSD.
    Matrix weight(const YAML::Node& node, const std::string& path, int n, bool allow_zero) const {
        Matrix m(static_cast<std::size_t>(n), std::vector<double>(static_cast<std::size_t>(n), 0.0));
        if (!node.IsSequence() || node.size() != static_cast<std::size_t>(n))
            fail(node, "'" + path + "' must be " + std::to_string(n) + " diagonal entries or a " + std::to_string(n) + "x" +
                           std::to_string(n) + " matrix");
        const bool full = node[0].IsSequence();
        for (int i = 0; i < n; ++i) {
            const auto row = static_cast<std::size_t>(i);
            if (full) {
                const auto values = numbers(node[row], path + "[" + std::to_string(i) + "]", static_cast<std::size_t>(n));
                for (int j = 0; j < n; ++j) m[row][static_cast<std::size_t>(j)] = values[static_cast<std::size_t>(j)];
            } else {
                m[row][row] = number(node[row], path + "[" + std::to_string(i) + "]");
                if (m[row][row] < 0) fail(node[row], "'" + path + "' has a negative weight " + fmt(m[row][row]));
            }
        }
        Eigen::MatrixXd e(n, n);
        for (int i = 0; i < n; ++i)
            for (int j = 0; j < n; ++j) e(i, j) = m[static_cast<std::size_t>(i)][static_cast<std::size_t>(j)];
        const double scale = std::max(1.0, e.cwiseAbs().maxCoeff());
        if ((e - e.transpose()).cwiseAbs().maxCoeff() > 1e-12 * scale) fail(node, "'" + path + "' is not symmetric");
        const double min_eig = Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(e).eigenvalues().minCoeff();
        if (min_eig < -1e-12 * scale)
            fail(node, "'" + path + "' is not positive semidefinite (smallest eigenvalue " + fmt(min_eig) + ")");
        if (!allow_zero && min_eig <= 0) fail(node, "'" + path + "' must be positive definite");
        return m;
    }

    /// Optional `soft: {weight: w}` of a constraint group; 0 when absent.
    double soft(const YAML::Node& group, const std::string& path) const {
        const YAML::Node soft = group["soft"];
        if (!soft) return 0.0;
        check_keys(soft, path + ".soft", {"weight"});
        const double w = number(required(soft, "weight", path + ".soft"), path + ".soft.weight");
        if (!(w > 0)) fail(soft["weight"], "'" + path + ".soft.weight' must be positive");
        return w;
    }

    static std::string join(const std::string& path, const std::string& key) { return path.empty() ? key : path + "." + key; }

private:
    static std::string list(const std::vector<std::string>& options) {
        std::string out;
        for (const auto& o : options) out += (out.empty() ? "" : ", ") + o;
        return out;
    }
    static std::string fmt(double v) {
        std::ostringstream s;
        s << v;
        return s.str();
    }
    std::string file_;
};

void parse_constraints(const Reader& r, const YAML::Node& c, Spec& s) {
    r.check_keys(c, "constraints", {"input", "turning", "workspace", "obstacles", "terminal"});
    const YAML::Node input = r.required(c, "input", "constraints");
    r.check_keys(input, "constraints.input", {"v", "omega", "soft"});
    s.v = r.interval(r.required(input, "v", "constraints.input"), "constraints.input.v");
    s.omega = r.interval(r.required(input, "omega", "constraints.input"), "constraints.input.omega");
    if (s.v.lo < 0) r.fail(input["v"], "'constraints.input.v' must not go below 0: the RodBot rolls forward only");
    if (!(s.omega.lo <= 0 && s.omega.hi >= 0)) r.fail(input["omega"], "'constraints.input.omega' must contain 0");
    s.soft_input = r.soft(input, "constraints.input");

    if (const YAML::Node t = c["turning"]) {
        r.check_keys(t, "constraints.turning", {"kappa"});
        const double kappa = r.number(r.required(t, "kappa", "constraints.turning"), "constraints.turning.kappa");
        if (!(kappa > 0)) r.fail(t["kappa"], "'constraints.turning.kappa' must be positive (1 / minimum turning radius)");
        s.kappa = kappa;
    }
    if (const YAML::Node w = c["workspace"]) {
        r.check_keys(w, "constraints.workspace", {"x", "y", "soft"});
        s.workspace_x = r.interval(r.required(w, "x", "constraints.workspace"), "constraints.workspace.x");
        s.workspace_y = r.interval(r.required(w, "y", "constraints.workspace"), "constraints.workspace.y");
        if (s.workspace_x->lo == s.workspace_x->hi) r.fail(w["x"], "'constraints.workspace.x' is empty");
        if (s.workspace_y->lo == s.workspace_y->hi) r.fail(w["y"], "'constraints.workspace.y' is empty");
        s.soft_workspace = r.soft(w, "constraints.workspace");
    }
    if (const YAML::Node o = c["obstacles"]) {
        r.check_keys(o, "constraints.obstacles", {"max", "robot_radius", "safety_margin", "soft"});
        s.max_obstacles = r.integer(r.required(o, "max", "constraints.obstacles"), "constraints.obstacles.max");
        if (s.max_obstacles < 0 || s.max_obstacles > 64) r.fail(o["max"], "'constraints.obstacles.max' must be 0..64");
        if (o["robot_radius"]) s.robot_radius = r.number(o["robot_radius"], "constraints.obstacles.robot_radius");
        if (o["safety_margin"]) s.safety_margin = r.number(o["safety_margin"], "constraints.obstacles.safety_margin");
        if (s.robot_radius < 0) r.fail(o["robot_radius"], "'constraints.obstacles.robot_radius' must not be negative");
        if (s.safety_margin < 0) r.fail(o["safety_margin"], "'constraints.obstacles.safety_margin' must not be negative");
        s.soft_obstacles = r.soft(o, "constraints.obstacles");
    }
    if (const YAML::Node t = c["terminal"]) {
        r.check_keys(t, "constraints.terminal", {"type", "half_widths", "soft"});
        const std::string type = r.choice(r.required(t, "type", "constraints.terminal"), "constraints.terminal.type",
                                          {"none", "box", "ellipsoid"});
        if (type == "ellipsoid")
            r.fail(t["type"], "'constraints.terminal.type: ellipsoid' is not supported by this version of magmpc "
                              "(the reference QP solver cannot check it); use box or none");
        if (type == "box") {
            s.terminal = TerminalSet::kBox;
            const auto hw = r.numbers(r.required(t, "half_widths", "constraints.terminal"), "constraints.terminal.half_widths", 3);
            for (int i = 0; i < 3; ++i) {
                if (!(hw[static_cast<std::size_t>(i)] > 0))
                    r.fail(t["half_widths"], "'constraints.terminal.half_widths' must be positive");
                s.terminal_half_widths[static_cast<std::size_t>(i)] = hw[static_cast<std::size_t>(i)];
            }
        }
        s.soft_terminal = r.soft(t, "constraints.terminal");
    }
}

void parse_solver(const Reader& r, const YAML::Node& n, Spec& s) {
    r.check_keys(n, "solver", {"method", "max_iterations", "eps_abs", "eps_rel", "rho", "sigma", "alpha", "warm_start",
                               "adaptive_rho", "polish", "check_every"});
    if (n["method"]) s.method = r.choice(n["method"], "solver.method", {"admm_riccati"});
    if (n["max_iterations"]) s.max_iterations = r.integer(n["max_iterations"], "solver.max_iterations");
    if (s.max_iterations < 1) r.fail(n["max_iterations"], "'solver.max_iterations' must be at least 1");
    auto positive = [&](const char* key, double& out) {
        if (!n[key]) return;
        out = r.number(n[key], std::string("solver.") + key);
        if (!(out > 0)) r.fail(n[key], std::string("'solver.") + key + "' must be positive");
    };
    positive("eps_abs", s.eps_abs);
    positive("eps_rel", s.eps_rel);
    positive("rho", s.rho);
    positive("sigma", s.sigma);
    positive("alpha", s.alpha);
    if (s.alpha >= 2) r.fail(n["alpha"], "'solver.alpha' must be in (0, 2)");
    if (s.precision == Precision::kFloat32 && s.eps_abs < 1e-6 && s.eps_rel < 1e-6)
        r.fail(n["eps_abs"] ? n["eps_abs"] : n, "'solver.eps_abs' and 'solver.eps_rel' below 1e-6 cannot be met in float32 "
                                               "(about 1e-7 relative resolution); use float64 or a larger tolerance");
    if (n["warm_start"]) s.warm_start = r.boolean(n["warm_start"], "solver.warm_start");
    if (n["adaptive_rho"]) s.adaptive_rho = r.boolean(n["adaptive_rho"], "solver.adaptive_rho");
    if (n["polish"]) s.polish = r.boolean(n["polish"], "solver.polish");
    if (n["check_every"]) s.check_every = r.integer(n["check_every"], "solver.check_every");
    if (s.check_every < 1) r.fail(n["check_every"], "'solver.check_every' must be at least 1");
}

}  // namespace

Spec parse_spec(const std::string& text, const std::string& file) {
    const Reader r(file);
    YAML::Node root;
    try {
        root = YAML::Load(text);
    } catch (const YAML::ParserException& e) {
        throw SpecError(file, e.mark.line + 1, e.mark.column + 1, "YAML syntax: " + e.msg);
    }
    if (!root.IsMap()) throw SpecError(file, 1, 1, "the spec must be a YAML mapping");
    r.check_keys(root, "", {"name", "precision", "length_unit", "model", "horizon", "sample_time", "weights",
                            "constraints", "solver"});
    Spec s;
    s.file = file;
    s.text = text;
    const YAML::Node name = r.required(root, "name", "");
    if (!name.IsScalar() || !is_prefix_name(name.Scalar()))
        r.fail(name, "'name' must be a C identifier prefix: lower case letter, then up to 30 of [a-z0-9_]");
    s.name = name.Scalar();
    if (root["precision"])
        s.precision = r.choice(root["precision"], "precision", {"float32", "float64"}) == "float32" ? Precision::kFloat32
                                                                                                 : Precision::kFloat64;
    if (root["length_unit"]) s.length_unit = r.choice(root["length_unit"], "length_unit", {"m", "mm"});

    const YAML::Node model = r.required(root, "model", "");
    r.check_keys(model, "model", {"type"});
    const std::string type = r.choice(r.required(model, "type", "model"), "model.type", {"unicycle", "ltv", "lti"});
    if (type != "unicycle")
        r.fail(model["type"], "'model.type: " + type + "' is not supported by this version of magmpc (only unicycle)");
    s.model = ModelType::kUnicycle;

    s.horizon = r.integer(r.required(root, "horizon", ""), "horizon");
    if (s.horizon < 1 || s.horizon > 500) r.fail(root["horizon"], "'horizon' must be 1..500");
    s.sample_time = r.number(r.required(root, "sample_time", ""), "sample_time");
    if (!(s.sample_time > 0)) r.fail(root["sample_time"], "'sample_time' must be positive");

    const YAML::Node w = r.required(root, "weights", "");
    r.check_keys(w, "weights", {"Q", "R", "P"});
    s.Q = r.weight(r.required(w, "Q", "weights"), "weights.Q", 3, true);
    s.R = w["R"] ? r.weight(w["R"], "weights.R", 2, true) : Matrix(2, std::vector<double>(2, 0.0));
    s.P = w["P"] ? r.weight(w["P"], "weights.P", 3, true) : s.Q;

    parse_constraints(r, r.required(root, "constraints", ""), s);
    if (root["solver"]) parse_solver(r, root["solver"], s);
    return s;
}

Spec load_spec(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw SpecError(path, 0, 0, "cannot open file");
    std::ostringstream text;
    text << in.rdbuf();
    return parse_spec(text.str(), path);
}

}  // namespace magmpc::gen
