// Typed, position-aware reading of YAML nodes for the spec parsers: every failure is a SpecError naming the
// file, line and column of the offending node.
#pragma once

#include <yaml-cpp/yaml.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cctype>
#include <cmath>
#include <sstream>
#include <string>
#include <vector>

#include "spec_types.h"

namespace magmpc::gen::detail {

/// Edit distance, for "did you mean" suggestions.
inline std::size_t edit_distance(const std::string& a, const std::string& b) {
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
inline bool is_decimal_number(const std::string& t) {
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
inline bool is_prefix_name(const std::string& t) {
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
        if (v[0] > v[1]) fail(node, "'" + path + "' is [" + number_text(v[0]) + ", " + number_text(v[1]) + "]: the lower bound exceeds the upper");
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
                if (m[row][row] < 0) fail(node[row], "'" + path + "' has a negative weight " + number_text(m[row][row]));
            }
        }
        Eigen::MatrixXd e(n, n);
        for (int i = 0; i < n; ++i)
            for (int j = 0; j < n; ++j) e(i, j) = m[static_cast<std::size_t>(i)][static_cast<std::size_t>(j)];
        const double scale = std::max(1.0, e.cwiseAbs().maxCoeff());
        if ((e - e.transpose()).cwiseAbs().maxCoeff() > 1e-12 * scale) fail(node, "'" + path + "' is not symmetric");
        const double min_eig = Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(e).eigenvalues().minCoeff();
        if (min_eig < -1e-12 * scale)
            fail(node, "'" + path + "' is not positive semidefinite (smallest eigenvalue " + number_text(min_eig) + ")");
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

    static std::string list(const std::vector<std::string>& options) {
        std::string out;
        for (const auto& o : options) out += (out.empty() ? "" : ", ") + o;
        return out;
    }
    static std::string number_text(double v) {
        std::ostringstream s;
        s << v;
        return s.str();
    }
    const std::string& file() const { return file_; }

private:
    std::string file_;
};

}  // namespace magmpc::gen::detail
