// magmpc::yaml — typed, position-aware reading of YAML files (yaml-cpp underneath), shared by the generator's
// spec parser and the simulation's scenario parser. Every failure is a yaml::Error naming the file, line and
// column of the offending node ("FILE:LINE:COL: error: MESSAGE"); numbers are range-checked as they are read.
#pragma once

#include <yaml-cpp/yaml.h>

#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

namespace magmpc::yaml {

/// A positioned error: "FILE:LINE:COL: error: MESSAGE" (line and column 1-based; 0 when there is no position).
class Error : public std::runtime_error {
public:
    Error(const std::string& file, int line, int column, const std::string& message);
    const std::string& file() const { return file_; }
    int line() const { return line_; }
    int column() const { return column_; }

private:
    std::string file_;
    int line_, column_;
};

/// A parsed YAML file: its name as given, its bytes and its root node.
struct Document {
    std::string file;
    std::string text;
    YAML::Node root;
};

/// Parses text named `file` in errors; a syntax error is an Error at its position, a root that is not a mapping
/// an Error at 1:1.
Document parse(const std::string& text, const std::string& file);

/// The bytes of a file; Error "cannot open file" when it cannot be read.
std::string read_text(const std::string& path);

/// Reads and parses a file.
Document load(const std::string& path);

/// A closed interval [lo, hi].
struct Interval {
    double lo;
    double hi;
};

/// Reads typed values out of the nodes of one file; every failure is an Error at the node's position.
/// Paths are the dotted key paths of the values ("constraints.input.v"), used in the messages.
class Reader {
public:
    explicit Reader(std::string file) : file_(std::move(file)) {}

    [[noreturn]] void fail(const YAML::Node& node, const std::string& message) const;

    /// The largest magnitude a number may have (default: the largest double). A float32 spec sets FLT_MAX, so
    /// that nothing read overflows in the generated code; a non-zero number below `smallest` is refused as an
    /// underflow.
    void set_number_range(double largest, double smallest);

    void expect_map(const YAML::Node& node, const std::string& path) const;

    /// Rejects keys not in `allowed` (suggesting the closest allowed key) and keys that are not plain names.
    void check_keys(const YAML::Node& map, const std::string& path, const std::vector<std::string>& allowed) const;

    /// map[key], or an Error at the map: "missing required key 'path.key'".
    YAML::Node required(const YAML::Node& map, const std::string& key, const std::string& path) const;

    /// A plain decimal number within the number range (no .inf, .nan, hex or text).
    double number(const YAML::Node& node, const std::string& path) const;

    /// An integer in [lo, hi].
    int integer(const YAML::Node& node, const std::string& path, int lo, int hi) const;

    bool boolean(const YAML::Node& node, const std::string& path) const;

    /// One of `options`.
    std::string choice(const YAML::Node& node, const std::string& path, const std::vector<std::string>& options) const;

    /// A scalar string.
    std::string text(const YAML::Node& node, const std::string& path) const;

    /// A list of exactly `count` numbers.
    std::vector<double> numbers(const YAML::Node& node, const std::string& path, std::size_t count) const;

    /// [lo, hi] with lo ≤ hi.
    Interval interval(const YAML::Node& node, const std::string& path) const;

    /// map[key] when present (> 0 required), otherwise `fallback`.
    double positive(const YAML::Node& map, const std::string& key, const std::string& path, double fallback) const;

    /// map[key] when present (≥ 0 required), otherwise `fallback`.
    double non_negative(const YAML::Node& map, const std::string& key, const std::string& path, double fallback) const;

    const std::string& file() const { return file_; }

    /// "path.key", or "key" at the root.
    static std::string join(const std::string& path, const std::string& key);
    /// "a, b, c".
    static std::string list(const std::vector<std::string>& options);
    /// A number as the messages print it.
    static std::string number_text(double v);

private:
    std::string file_;
    double largest_ = std::numeric_limits<double>::max();
    double smallest_ = std::numeric_limits<double>::min();
};

/// A plain decimal number: [+-] digits [. digits] [e [+-] digits], as YAML and C both read it.
bool is_decimal_number(const std::string& text);

/// A C identifier prefix: a lower-case letter, then up to 30 of [a-z0-9_].
bool is_prefix_name(const std::string& text);

/// Edit distance, for "did you mean" suggestions.
std::size_t edit_distance(const std::string& a, const std::string& b);

}  // namespace magmpc::yaml
