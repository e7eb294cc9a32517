#include "spec.h"

#include "coil_spec.h"
#include "spec_parts.h"
#include "yaml_reader.h"

#include <yaml-cpp/yaml.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <cctype>
#include <sstream>

namespace magmpc::gen {

namespace {

using detail::Reader;
using detail::is_prefix_name;
using detail::parse_horizon;
using detail::parse_linear;
using detail::parse_solver;
using detail::parse_terminal;

}  // namespace

namespace detail {

void parse_horizon(const Reader& r, const YAML::Node& root, Spec& s) {
    s.horizon = r.integer(r.required(root, "horizon", ""), "horizon");
    if (s.horizon < 1 || s.horizon > 500) r.fail(root["horizon"], "'horizon' must be 1..500");
    s.sample_time = r.number(r.required(root, "sample_time", ""), "sample_time");
    if (!(s.sample_time > 0)) r.fail(root["sample_time"], "'sample_time' must be positive");
}

void parse_terminal(const Reader& r, const YAML::Node& constraints, int nx, Spec& s) {
    const YAML::Node t = constraints["terminal"];
    if (!t) return;
    r.check_keys(t, "constraints.terminal", {"type", "half_widths", "alpha", "soft"});
    const std::string type = r.choice(r.required(t, "type", "constraints.terminal"), "constraints.terminal.type",
                                      {"none", "box", "ellipsoid"});
    auto refuse = [&](const char* key, const char* why) {
        if (t[key]) r.fail(t[key], std::string("'constraints.terminal.") + key + "' " + why);
    };
    if (type == "box") {
        s.terminal = TerminalSet::kBox;
        refuse("alpha", "belongs to an ellipsoid terminal set");
        const auto hw = r.numbers(r.required(t, "half_widths", "constraints.terminal"), "constraints.terminal.half_widths",
                                  static_cast<std::size_t>(nx));
        for (double h : hw)
            if (!(h > 0)) r.fail(t["half_widths"], "'constraints.terminal.half_widths' must be positive");
        s.terminal_half_widths = hw;
    } else if (type == "ellipsoid") {
        s.terminal = TerminalSet::kEllipsoid;
        refuse("half_widths", "belongs to a box terminal set");
        s.terminal_alpha = r.number(r.required(t, "alpha", "constraints.terminal"), "constraints.terminal.alpha");
        if (!(s.terminal_alpha > 0))
            r.fail(t["alpha"], "'constraints.terminal.alpha' must be positive: the set is x̃ᵀ P x̃ ≤ alpha");
    } else {
        refuse("half_widths", "needs 'type: box'");
        refuse("alpha", "needs 'type: ellipsoid'");
    }
    s.soft_terminal = r.soft(t, "constraints.terminal");
    if (s.terminal == TerminalSet::kEllipsoid && s.soft_terminal > 0)
        r.fail(t["soft"], "'constraints.terminal.soft' is not available for an ellipsoid (only hard ellipsoids are "
                          "verified against the reference solver): use a box, or a hard ellipsoid");
}

}  // namespace detail

namespace {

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
    parse_terminal(r, c, 3, s);
}

}  // namespace

void detail::parse_solver(const Reader& r, const YAML::Node& n, Spec& s) {
    r.check_keys(n, "solver", {"method", "max_iterations", "eps_abs", "eps_rel", "rho", "sigma", "alpha", "warm_start",
                               "adaptive_rho", "polish", "polish_after", "check_every", "scaling_iterations"});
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
    if (n["polish_after"]) s.polish_after = r.integer(n["polish_after"], "solver.polish_after");
    if (s.polish_after < 0 || s.polish_after > s.max_iterations)
        r.fail(n["polish_after"], "'solver.polish_after' must be 0..max_iterations (0: no early try)");
    if (n["check_every"]) s.check_every = r.integer(n["check_every"], "solver.check_every");
    if (s.check_every < 1) r.fail(n["check_every"], "'solver.check_every' must be at least 1");
    if (n["scaling_iterations"]) s.scaling_iterations = r.integer(n["scaling_iterations"], "solver.scaling_iterations");
    if (s.scaling_iterations < 0 || s.scaling_iterations > 50)
        r.fail(n["scaling_iterations"], "'solver.scaling_iterations' must be 0..50");
}


Spec parse_spec(const std::string& text, const std::string& file, const std::string& data_dir) {
    const Reader r(file);
    YAML::Node root;
    try {
        root = YAML::Load(text);
    } catch (const YAML::ParserException& e) {
        throw SpecError(file, e.mark.line + 1, e.mark.column + 1, "YAML syntax: " + e.msg);
    }
    if (!root.IsMap()) throw SpecError(file, 1, 1, "the spec must be a YAML mapping");
    Spec s;
    s.file = file;
    s.text = text;
    s.kind = root["coils"] ? SpecKind::kCoils : SpecKind::kMpc;
    if (s.kind == SpecKind::kCoils) {
        if (root["model"])
            r.fail(root["model"], "a spec describes an MPC problem ('model', …) or a coil system ('coils'), not both: "
                                  "put the coil system in its own spec");
        r.check_keys(root, "", {"name", "precision", "coils"});
    } else {
        r.check_keys(root, "", {"name", "precision", "length_unit", "model", "horizon", "sample_time", "weights",
                                "constraints", "solver"});
    }
    const YAML::Node name = r.required(root, "name", "");
    if (!name.IsScalar() || !is_prefix_name(name.Scalar()))
        r.fail(name, "'name' must be a C identifier prefix: lower case letter, then up to 30 of [a-z0-9_]");
    s.name = name.Scalar();
    if (root["precision"])
        s.precision = r.choice(root["precision"], "precision", {"float32", "float64"}) == "float32" ? Precision::kFloat32
                                                                                                 : Precision::kFloat64;
    if (s.kind == SpecKind::kCoils) {
        const std::string dir = !data_dir.empty() ? data_dir : std::filesystem::path(file).parent_path().string();
        parse_coils(r, root["coils"], dir, s.coils);
        return s;
    }
    if (root["length_unit"]) s.length_unit = r.choice(root["length_unit"], "length_unit", {"m", "mm"});

    const YAML::Node model = r.required(root, "model", "");
    r.expect_map(model, "model");
    const std::string type = r.choice(r.required(model, "type", "model"), "model.type", {"unicycle", "ltv", "lti"});
    if (type != "unicycle") {
        parse_linear(r, root, type == "ltv" ? ModelType::kLtv : ModelType::kLti, s);
        return s;
    }
    r.check_keys(model, "model", {"type"});
    s.model = ModelType::kUnicycle;

    parse_horizon(r, root, s);

    const YAML::Node w = r.required(root, "weights", "");
    r.check_keys(w, "weights", {"Q", "R", "P"});
    s.Q = r.weight(r.required(w, "Q", "weights"), "weights.Q", 3, true);
    s.R = w["R"] ? r.weight(w["R"], "weights.R", 2, true) : Matrix(2, std::vector<double>(2, 0.0));
    s.P = w["P"] ? r.weight(w["P"], "weights.P", 3, true) : s.Q;

    parse_constraints(r, r.required(root, "constraints", ""), s);
    if (root["solver"]) parse_solver(r, root["solver"], s);
    return s;
}

Spec load_spec(const std::string& path, const std::string& data_dir) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw SpecError(path, 0, 0, "cannot open file");
    std::ostringstream text;
    text << in.rdbuf();
    return parse_spec(text.str(), path, data_dir);
}

}  // namespace magmpc::gen
