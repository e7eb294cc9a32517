#include "magmpc/yaml.h"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <sstream>

namespace magmpc::yaml {

Error::Error(const std::string& file, int line, int column, const std::string& message)
    : std::runtime_error(file + ":" + std::to_string(line) + ":" + std::to_string(column) + ": error: " + message),
      file_(file),
      line_(line),
      column_(column) {}

Document parse(const std::string& text, const std::string& file) {
    Document d{file, text, {}};
    try {
        d.root = YAML::Load(text);
    } catch (const YAML::ParserException& e) {
        throw Error(file, e.mark.line + 1, e.mark.column + 1, "YAML syntax: " + e.msg);
    }
    if (!d.root.IsMap()) throw Error(file, 1, 1, "the file must be a YAML mapping");
    return d;
}

std::string read_text(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw Error(path, 0, 0, "cannot open file");
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
}

Document load(const std::string& path) { return parse(read_text(path), path); }

void Reader::fail(const YAML::Node& node, const std::string& message) const {
    const YAML::Mark mark = node.Mark();
    throw Error(file_, mark.line + 1, mark.column + 1, message);
}

void Reader::set_number_range(double largest, double smallest) {
    largest_ = largest;
    smallest_ = smallest;
}

void Reader::expect_map(const YAML::Node& node, const std::string& path) const {
    if (!node.IsMap()) fail(node, "'" + path + "' must be a mapping");
}

void Reader::check_keys(const YAML::Node& map, const std::string& path, const std::vector<std::string>& allowed) const {
    expect_map(map, path.empty() ? "the file" : path);
    for (auto it = map.begin(); it != map.end(); ++it) {
        if (!it->first.IsScalar()) fail(it->first, "a key" + (path.empty() ? "" : " in '" + path + "'") + " must be a plain name");
        const std::string key = it->first.Scalar();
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

YAML::Node Reader::required(const YAML::Node& map, const std::string& key, const std::string& path) const {
    const YAML::Node node = map[key];
    if (!node) fail(map, "missing required key '" + join(path, key) + "'");
    return node;
}

double Reader::number(const YAML::Node& node, const std::string& path) const {
    if (!node.IsScalar()) fail(node, "'" + path + "' must be a number");
    const std::string t = node.Scalar();
    if (!is_decimal_number(t)) {
        if (t == ".inf" || t == "-.inf" || t == "+.inf" || t == ".nan") fail(node, "'" + path + "' must be finite, not " + t);
        fail(node, "'" + path + "' must be a number, not '" + t + "'");
    }
    errno = 0;
    const double v = std::strtod(t.c_str(), nullptr);
    const double magnitude = std::fabs(v);
    if (std::isinf(v) || magnitude > largest_)
        fail(node, "'" + path + "' = " + t + " is out of range (the largest magnitude is " + number_text(largest_) + ")");
    bool zero_literal = true;  // only zeros among the mantissa's digits
    for (char c : t) {
        if (c == 'e' || c == 'E') break;
        if (c >= '1' && c <= '9') zero_literal = false;
    }
    if (!zero_literal && (magnitude < smallest_ || (errno == ERANGE && magnitude < std::numeric_limits<double>::min())))
        fail(node, "'" + path + "' = " + t + " underflows (the smallest magnitude is " + number_text(smallest_) +
                       "): write 0 if zero is meant");
    return v;
}

int Reader::integer(const YAML::Node& node, const std::string& path, int lo, int hi) const {
    if (!node.IsScalar()) fail(node, "'" + path + "' must be an integer");
    const std::string t = node.Scalar();
    if (!is_decimal_number(t)) fail(node, "'" + path + "' must be a number, not '" + t + "'");
    const double v = number(node, path);  // 4, 4.0 and 4e0 are the same integer; 1e-999 is no integer at all
    if (!(v >= lo && v <= hi))
        fail(node, "'" + path + "' must be " + std::to_string(lo) + ".." + std::to_string(hi) + " (is " + t + ")");
    if (v != std::floor(v)) fail(node, "'" + path + "' must be an integer, not " + t);
    return static_cast<int>(v);
}

bool Reader::boolean(const YAML::Node& node, const std::string& path) const {
    if (node.IsScalar()) {
        const std::string t = node.Scalar();
        if (t == "true" || t == "on" || t == "yes") return true;
        if (t == "false" || t == "off" || t == "no") return false;
    }
    fail(node, "'" + path + "' must be true or false");
}

std::string Reader::choice(const YAML::Node& node, const std::string& path, const std::vector<std::string>& options) const {
    if (!node.IsScalar()) fail(node, "'" + path + "' must be one of " + list(options));
    const std::string t = node.Scalar();
    if (std::find(options.begin(), options.end(), t) == options.end())
        fail(node, "'" + path + "' is '" + t + "'; expected one of " + list(options));
    return t;
}

std::string Reader::text(const YAML::Node& node, const std::string& path) const {
    if (!node.IsScalar()) fail(node, "'" + path + "' must be a string");
    return node.Scalar();
}

std::vector<double> Reader::numbers(const YAML::Node& node, const std::string& path, std::size_t count) const {
    if (!node.IsSequence() || node.size() != count)
        fail(node, "'" + path + "' must be a list of " + std::to_string(count) + " numbers");
    std::vector<double> out;
    for (std::size_t i = 0; i < count; ++i) out.push_back(number(node[i], path + "[" + std::to_string(i) + "]"));
    return out;
}

Interval Reader::interval(const YAML::Node& node, const std::string& path) const {
    const auto v = numbers(node, path, 2);
    if (v[0] > v[1])
        fail(node, "'" + path + "' is [" + number_text(v[0]) + ", " + number_text(v[1]) + "]: the lower bound exceeds the upper");
    return {v[0], v[1]};
}

double Reader::positive(const YAML::Node& map, const std::string& key, const std::string& path, double fallback) const {
    const YAML::Node node = map[key];
    if (!node) return fallback;
    const double v = number(node, join(path, key));
    if (!(v > 0)) fail(node, "'" + join(path, key) + "' must be positive");
    return v;
}

double Reader::non_negative(const YAML::Node& map, const std::string& key, const std::string& path, double fallback) const {
    const YAML::Node node = map[key];
    if (!node) return fallback;
    const double v = number(node, join(path, key));
    if (v < 0) fail(node, "'" + join(path, key) + "' must not be negative");
    return v;
}

std::string Reader::join(const std::string& path, const std::string& key) { return path.empty() ? key : path + "." + key; }

std::string Reader::list(const std::vector<std::string>& options) {
    std::string out;
    for (const auto& o : options) out += (out.empty() ? "" : ", ") + o;
    return out;
}

std::string Reader::number_text(double v) {
    std::ostringstream s;
    s << v;
    return s.str();
}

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

bool is_prefix_name(const std::string& t) {
    if (t.empty() || t.size() > 31 || !(t[0] >= 'a' && t[0] <= 'z')) return false;
    for (char c : t)
        if (!((c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_')) return false;
    return true;
}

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

}  // namespace magmpc::yaml
