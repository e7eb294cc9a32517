#include "mpem.h"

#include <algorithm>
#include <cmath>
#include <set>

#include "magmpc/yaml.h"

namespace magmpc::gen {

namespace {

using yaml::Reader;

bool is_offset(const std::string& name) { return name.find("Offset") != std::string::npos; }

/// A coefficient list: `~` (none) or a list of numbers.
std::vector<double> coefficients(const Reader& r, const YAML::Node& n, const std::string& path) {
    if (!n || n.IsNull()) return {};
    if (!n.IsSequence() || n.size() == 0) r.fail(n, "'" + path + "' must be a list of coefficients (n = 1, 2, …) or ~");
    if (n.size() > 8) r.fail(n, "'" + path + "' has " + std::to_string(n.size()) + " orders; at most 8 are supported");
    return r.numbers(n, path, n.size());
}

MultipoleSource read_source(const Reader& r, const YAML::Node& node, const std::string& path) {
    r.expect_map(node, path);
    r.check_keys(node, path, {"Source_Position", "Source_Direction", "A_Coeff", "B_Coeff"});
    MultipoleSource s;
    s.name = path;
    const YAML::Node pos = r.required(node, "Source_Position", path);
    const auto p = r.numbers(pos, path + ".Source_Position", 3);
    s.position = {p[0], p[1], p[2]};
    s.line = pos.Mark().line + 1;
    s.column = pos.Mark().column + 1;
    const YAML::Node dir = r.required(node, "Source_Direction", path);
    const auto d = r.numbers(dir, path + ".Source_Direction", 3);
    const double norm = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
    if (!(norm > 1e-12)) r.fail(dir, "'" + path + ".Source_Direction' is zero: a source needs an axis");
    s.direction = {d[0] / norm, d[1] / norm, d[2] / norm};
    const YAML::Node a = node["A_Coeff"], b = node["B_Coeff"];
    s.a = coefficients(r, a, path + ".A_Coeff");
    s.b = coefficients(r, b, path + ".B_Coeff");
    if (s.a.empty() == s.b.empty())
        r.fail(node, "'" + path + "' must have exactly one of A_Coeff and B_Coeff (the other ~ or absent), it has " +
                         (s.a.empty() ? "neither" : "both"));
    for (double v : s.a.empty() ? s.b : s.a)
        if (!std::isfinite(v)) r.fail(a && !a.IsNull() ? a : b, "'" + path + "': a coefficient is not finite");
    return s;
}

}  // namespace

double box_distance(const std::array<double, 3>& p, const std::array<double, 3>& lo, const std::array<double, 3>& hi) {
    double d2 = 0;
    for (std::size_t a = 0; a < 3; ++a) {
        const double d = std::max({lo[a] - p[a], 0.0, p[a] - hi[a]});
        d2 += d * d;
    }
    return std::sqrt(d2);
}

MpemCalibration read_mpem(const std::string& path) {
    const yaml::Document doc = yaml::load(path);
    const Reader r(path);
    MpemCalibration cal;
    cal.file = path;
    cal.text = doc.text;
    const YAML::Node& root = doc.root;
    if (root["System_Name"]) cal.system = r.text(root["System_Name"], "System_Name");

    const YAML::Node ws = r.required(root, "Workspace_Dimensions", "");
    if (!ws.IsSequence() || ws.size() != 3)
        r.fail(ws, "'Workspace_Dimensions' must be a box: three [min, max] pairs (x, y, z) in metres");
    for (std::size_t a = 0; a < 3; ++a) {
        const std::string p = "Workspace_Dimensions[" + std::to_string(a) + "]";
        if (!ws[a].IsSequence() || ws[a].size() != 2) r.fail(ws[a], "'" + p + "' must be a [min, max] pair in metres");
        const auto v = r.numbers(ws[a], p, 2);
        if (!(v[0] < v[1])) r.fail(ws[a], "'" + p + "' is empty: min " + Reader::number_text(v[0]) + " is not below max " + Reader::number_text(v[1]));
        cal.ws_min[a] = v[0];
        cal.ws_max[a] = v[1];
    }

    const YAML::Node list = r.required(root, "Coil_List", "");
    if (!list.IsSequence() || list.size() == 0) r.fail(list, "'Coil_List' must list the coils in current order");
    std::vector<std::string> allowed = {"System_Name", "Workspace_Dimensions", "Coil_List"};
    std::set<std::string> seen;
    for (std::size_t i = 0; i < list.size(); ++i) {
        const std::string name = r.text(list[i], "Coil_List[" + std::to_string(i) + "]");
        if (!seen.insert(name).second) r.fail(list[i], "coil '" + name + "' is listed twice in 'Coil_List'");
        if (!root[name]) r.fail(list[i], "coil '" + name + "' is in 'Coil_List' but has no entry in the file");
        if (is_offset(name)) {
            if (cal.has_offset) r.fail(list[i], "'Coil_List' has a second offset entry '" + name + "'");
            cal.has_offset = true;
        } else {
            cal.coils.push_back(name);
        }
        allowed.push_back(name);
    }
    // An entry that is neither a listed coil nor a known key: a coil missing from Coil_List (its currents would
    // have no place in the current vector) or a misspelt key.
    for (const auto& kv : root) {
        const std::string key = kv.first.as<std::string>();
        if (std::find(allowed.begin(), allowed.end(), key) != allowed.end()) continue;
        if (kv.second.IsMap() && kv.second["Source_List"])
            r.fail(kv.first, "coil '" + key + "' is not in 'Coil_List' (its place in the current vector is unknown)");
    }
    r.check_keys(root, "", allowed);

    const int count = static_cast<int>(cal.coils.size());
    int coil = 0;
    for (std::size_t i = 0; i < list.size(); ++i) {
        const std::string name = list[i].Scalar();
        const YAML::Node entry = root[name];
        r.expect_map(entry, name);
        const YAML::Node sources = r.required(entry, "Source_List", name);
        if (!sources.IsSequence() || sources.size() == 0) r.fail(sources, "'" + name + ".Source_List' must list the coil's sources");
        std::vector<std::string> keys = {"Source_List"};
        for (std::size_t k = 0; k < sources.size(); ++k) {
            const std::string src = r.text(sources[k], name + ".Source_List[" + std::to_string(k) + "]");
            if (std::find(keys.begin(), keys.end(), src) != keys.end())
                r.fail(sources[k], "source '" + src + "' is listed twice in '" + name + ".Source_List'");
            keys.push_back(src);
            if (!entry[src]) r.fail(sources[k], "source '" + src + "' of '" + name + "' has no entry");
            MultipoleSource s = read_source(r, entry[src], name + "." + src);
            s.name = name + "/" + src;
            s.coil = is_offset(name) ? count : coil;
            cal.order = std::max(cal.order, static_cast<int>(std::max(s.a.size(), s.b.size())));
            cal.has_a = cal.has_a || !s.a.empty();
            cal.sources.push_back(std::move(s));
        }
        r.check_keys(entry, name, keys);
        if (!is_offset(name)) ++coil;
    }
    for (auto& s : cal.sources) {
        s.a.resize(static_cast<std::size_t>(cal.order), 0.0);
        s.b.resize(static_cast<std::size_t>(cal.order), 0.0);
    }
    return cal;
}

void multipole_field(const MultipoleSource& s, const std::array<double, 3>& p, std::array<double, 3>& b,
                     std::array<std::array<double, 3>, 3>& g) {
    // ψ = g(r, t) with t = d·(p − p_s); see magmpc/coils/model.h for the derivation (same formulas, double).
    std::array<double, 3> u{};
    double r2 = 0;
    for (std::size_t i = 0; i < 3; ++i) {
        u[i] = p[i] - s.position[i];
        r2 += u[i] * u[i];
    }
    const double r = std::sqrt(r2);
    double c = 0;
    for (std::size_t i = 0; i < 3; ++i) {
        u[i] /= r;
        c += s.direction[i] * u[i];
    }
    const std::size_t order = std::max(s.a.size(), s.b.size());
    std::vector<double> P(order + 2, 0.0), dP(order + 2, 0.0), ddP(order + 2, 0.0);
    P[0] = 1;
    P[1] = c;
    dP[1] = 1;
    for (std::size_t n = 1; n < order; ++n) {
        const double k = static_cast<double>(2 * n + 1);
        P[n + 1] = (k * c * P[n] - static_cast<double>(n) * P[n - 1]) / static_cast<double>(n + 1);
        dP[n + 1] = dP[n - 1] + k * P[n];
        ddP[n + 1] = ddP[n - 1] + k * dP[n];
    }
    double g_r = 0, g_t = 0, g_rr = 0, g_rt = 0, g_tt = 0;
    for (std::size_t n = 1; n <= order; ++n) {
        const double fn = static_cast<double>(n);
        const double bn = n <= s.b.size() ? s.b[n - 1] : 0.0, an = n <= s.a.size() ? s.a[n - 1] : 0.0;
        const double R = bn * std::pow(r, -(fn + 1)) + an * std::pow(r, fn);
        const double R1 = -(fn + 1) * bn * std::pow(r, -(fn + 2)) + fn * an * std::pow(r, fn - 1);
        const double R2 = (fn + 1) * (fn + 2) * bn * std::pow(r, -(fn + 3)) + (n > 1 ? fn * (fn - 1) * an * std::pow(r, fn - 2) : 0.0);
        g_t += R * dP[n] / r;
        g_tt += R * ddP[n] / r2;
        g_r += R1 * P[n] - R * dP[n] * c / r;
        g_rt += (R1 / r - R / r2) * dP[n] - R * c * ddP[n] / r2;
        g_rr += R2 * P[n] - 2 * R1 * dP[n] * c / r + R * (ddP[n] * c * c + 2 * dP[n] * c) / r2;
    }
    for (std::size_t i = 0; i < 3; ++i) {
        b[i] = -(g_r * u[i] + g_t * s.direction[i]);
        for (std::size_t j = 0; j < 3; ++j)
            g[i][j] = -(g_rr * u[i] * u[j] + g_rt * (u[i] * s.direction[j] + s.direction[i] * u[j]) +
                        g_tt * s.direction[i] * s.direction[j] + g_r * ((i == j ? 1.0 : 0.0) - u[i] * u[j]) / r);
    }
}

void select_sources(MpemCalibration& cal, const std::array<double, 3>& ws_min, const std::array<double, 3>& ws_max) {
    std::array<double, 3> centre{};
    for (std::size_t a = 0; a < 3; ++a) centre[a] = 0.5 * (ws_min[a] + ws_max[a]);
    const int coils = static_cast<int>(cal.coils.size());
    std::vector<std::array<double, 3>> centre_field(static_cast<std::size_t>(coils + 1), {0, 0, 0});
    for (const auto& s : cal.sources) {
        const double dist = box_distance(s.position, ws_min, ws_max);
        if (dist == 0)
            throw yaml::Error(cal.file, s.line, s.column,
                              "source '" + s.name + "' lies inside the workspace: its field is singular there");
        std::array<double, 3> b{};
        std::array<std::array<double, 3>, 3> g{};
        multipole_field(s, centre, b, g);
        for (std::size_t i = 0; i < 3; ++i) centre_field[static_cast<std::size_t>(s.coil)][i] += b[i];
    }
    std::vector<MultipoleSource> kept;
    for (auto& s : cal.sources) {
        const double dist = box_distance(s.position, ws_min, ws_max);
        double r_far = 0;  // the farthest a workspace point is from the source: bounds its A terms
        for (int corner = 0; corner < 8; ++corner) {
            double d2 = 0;
            for (std::size_t a = 0; a < 3; ++a) {
                const double q = (corner >> a) & 1 ? ws_max[a] : ws_min[a];
                d2 += (q - s.position[a]) * (q - s.position[a]);
            }
            r_far = std::max(r_far, std::sqrt(d2));
        }
        // |∇(R P_n(c))| ≤ |R'| + |R| |P_n'| / r with |P_n| ≤ 1, |P_n'| ≤ n(n+1)/2
        const double r = std::max(kMpemKeepOut, dist);
        double bound = 0;
        for (std::size_t k = 0; k < s.b.size(); ++k) {
            const double n = static_cast<double>(k + 1);
            bound += std::abs(s.b[k]) * ((n + 1) + n * (n + 1) / 2) * std::pow(r, -(n + 2));
            bound += std::abs(s.a[k]) * (n + n * (n + 1) / 2) * std::pow(r_far, n - 1);
        }
        const auto& f = centre_field[static_cast<std::size_t>(s.coil)];
        const double threshold = kMpemNegligible * std::sqrt(f[0] * f[0] + f[1] * f[1] + f[2] * f[2]);
        if (dist < kMpemKeepOut) cal.keep_out.push_back(s.position);
        if (bound < threshold) cal.dropped.push_back({s, dist, bound, threshold});
        else kept.push_back(s);
    }
    cal.sources = std::move(kept);
}

}  // namespace magmpc::gen
