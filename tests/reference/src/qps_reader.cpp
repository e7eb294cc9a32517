#include "magmpc/reference/qps_reader.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <map>
#include <optional>
#include <sstream>
#include <unordered_map>
#include <vector>

namespace magmpc::reference {

QpsError::QpsError(const std::string& file, int line, const std::string& message)
    : std::runtime_error(file + ":" + std::to_string(line) + ": error: " + message),
      file_(file),
      line_(line),
      message_(message) {}

namespace {

enum class Section { kNone, kName, kRows, kColumns, kRhs, kRanges, kBounds, kQuadLower, kQuadFull, kEnd };
enum class RowType { kObjective, kFree, kEqual, kLess, kGreater };

/// Values of magnitude ≥ this are infinite (the MPS convention of 1e30 for "no bound").
constexpr double kMpsInfinity = 1e30;

struct Triplet {
    int row;
    int col;
    double value;
};

std::vector<std::string> split_whitespace(const std::string& line) {
    std::vector<std::string> tokens;
    std::istringstream in(line);
    std::string token;
    while (in >> token) tokens.push_back(token);
    return tokens;
}

std::string trim(const std::string& s) {
    const auto begin = s.find_first_not_of(" \t\r");
    if (begin == std::string::npos) return "";
    const auto end = s.find_last_not_of(" \t\r");
    return s.substr(begin, end - begin + 1);
}

/// Field k (1-based) of a fixed-format MPS line, trimmed.
std::string fixed_field(const std::string& line, int k) {
    static constexpr int kStart[] = {0, 1, 4, 14, 24, 39, 49};
    static constexpr int kLength[] = {0, 2, 8, 8, 12, 8, 12};
    const auto start = static_cast<std::size_t>(kStart[k]);
    if (line.size() <= start) return "";
    return trim(line.substr(start, static_cast<std::size_t>(kLength[k])));
}

class QpsParser {
public:
    explicit QpsParser(std::string source) : source_(std::move(source)) {}

    QpProblem parse(std::istream& in) {
        std::string raw;
        while (std::getline(in, raw)) {
            ++line_number_;
            if (!raw.empty() && raw.back() == '\r') raw.pop_back();
            if (raw.empty() || raw[0] == '*') continue;
            if (trim(raw).empty()) continue;
            if (raw[0] != ' ' && raw[0] != '\t') {
                start_section(raw);
                if (section_ == Section::kEnd) break;
                continue;
            }
            parse_data_line(raw);
        }
        if (section_ != Section::kEnd) fail("unexpected end of file: missing ENDATA (truncated file?)");
        if (!has_objective_) fail("no objective (N) row in ROWS");
        return build();
    }

private:
    [[noreturn]] void fail(const std::string& message) const { throw QpsError(source_, line_number_, message); }

    void start_section(const std::string& raw) {
        const auto tokens = split_whitespace(raw);
        const std::string& keyword = tokens[0];
        static const std::map<std::string, Section> kSections = {
            {"NAME", Section::kName},         {"ROWS", Section::kRows},
            {"COLUMNS", Section::kColumns},   {"RHS", Section::kRhs},
            {"RANGES", Section::kRanges},     {"BOUNDS", Section::kBounds},
            {"QUADOBJ", Section::kQuadLower}, {"QSECTION", Section::kQuadLower},
            {"QMATRIX", Section::kQuadFull},  {"ENDATA", Section::kEnd},
        };
        const auto it = kSections.find(keyword);
        if (it == kSections.end()) {
            if (keyword == "OBJSENSE" || keyword == "OBJSENSE MAX")
                fail("OBJSENSE is not supported (the reference solver minimises)");
            fail("unknown section '" + keyword + "'");
        }
        if (it->second == Section::kName) {
            if (seen_name_) fail("second NAME section");
            seen_name_ = true;
            name_ = tokens.size() > 1 ? tokens[1] : "";
        } else if (!seen_name_ && it->second != Section::kEnd) {
            // Some writers omit NAME; accept, but keep sections in order.
            seen_name_ = true;
        }
        if (it->second == Section::kColumns && rows_.empty() && !has_objective_)
            fail("COLUMNS before any ROWS");
        section_ = it->second;
    }

    void parse_data_line(const std::string& raw) {
        switch (section_) {
            case Section::kRows: parse_row(raw); break;
            case Section::kColumns: parse_column(raw); break;
            case Section::kRhs: parse_rhs_or_range(raw, /*is_range=*/false); break;
            case Section::kRanges: parse_rhs_or_range(raw, /*is_range=*/true); break;
            case Section::kBounds: parse_bound(raw); break;
            case Section::kQuadLower:
            case Section::kQuadFull: parse_quadratic(raw); break;
            case Section::kNone:
            case Section::kName: fail("data line outside of any section");
            case Section::kEnd: break;
        }
    }

    double parse_number(const std::string& text, const char* what) const {
        if (text.empty()) fail(std::string("missing ") + what);
        errno = 0;
        char* end = nullptr;
        const double value = std::strtod(text.c_str(), &end);
        if (end == text.c_str() || *end != '\0' || errno == ERANGE || std::isnan(value))
            fail(std::string("bad number '") + text + "' for " + what);
        return value;
    }

    static bool is_number(const std::string& text) {
        if (text.empty()) return false;
        char* end = nullptr;
        std::strtod(text.c_str(), &end);
        return end != text.c_str() && *end == '\0';
    }

    // ---- ROWS ----
    void parse_row(const std::string& raw) {
        auto tokens = split_whitespace(raw);
        std::string type;
        std::string name;
        if (tokens.size() == 2) {
            type = tokens[0];
            name = tokens[1];
        } else {
            type = fixed_field(raw, 1);
            name = fixed_field(raw, 2);
            if (type.empty() || name.empty()) fail("ROWS line needs a type and a name");
        }
        RowType row_type;
        if (type == "N") {
            row_type = has_objective_ ? RowType::kFree : RowType::kObjective;
        } else if (type == "E") {
            row_type = RowType::kEqual;
        } else if (type == "L") {
            row_type = RowType::kLess;
        } else if (type == "G") {
            row_type = RowType::kGreater;
        } else {
            fail("unknown row type '" + type + "' (expected N, E, L or G)");
        }
        if (row_index_.count(name) != 0 || name == objective_name_) fail("duplicate row name '" + name + "'");
        if (row_type == RowType::kObjective) {
            has_objective_ = true;
            objective_name_ = name;
            return;
        }
        row_index_[name] = static_cast<int>(rows_.size());
        rows_.push_back(row_type);
        rhs_.push_back(0.0);
        range_.push_back(std::nullopt);
    }

    // Row lookup: -1 = objective, -2 = free row (ignored); fails on unknown names.
    int lookup_row(const std::string& name) const {
        if (name == objective_name_) return -1;
        const auto it = row_index_.find(name);
        if (it == row_index_.end()) fail("unknown row name '" + name + "'");
        if (rows_[static_cast<std::size_t>(it->second)] == RowType::kFree) return -2;
        return it->second;
    }

    bool is_row_name(const std::string& name) const {
        return name == objective_name_ || row_index_.count(name) != 0;
    }

    int lookup_column(const std::string& name) const {
        const auto it = column_index_.find(name);
        if (it == column_index_.end()) fail("unknown column name '" + name + "'");
        return it->second;
    }

    // Splits a "NAME1 ROW value [ROW value]" line either by whitespace or, if that does not fit, by the
    // fixed MPS columns. `leading` is the number of name fields before the first (row, value) pair.
    std::vector<std::string> entry_fields(const std::string& raw, bool blank_set_allowed) {
        auto tokens = split_whitespace(raw);
        auto fits = [&](const std::vector<std::string>& t, std::size_t first_pair) {
            const std::size_t rest = t.size() - first_pair;
            if (t.size() <= first_pair || (rest != 2 && rest != 4)) return false;
            for (std::size_t k = first_pair; k < t.size(); k += 2) {
                if (!is_row_name(t[k]) || !is_number(t[k + 1])) return false;
            }
            return true;
        };
        if (fits(tokens, 1)) return tokens;
        if (blank_set_allowed && fits(tokens, 0)) {
            tokens.insert(tokens.begin(), "");
            return tokens;
        }
        // Fixed-column fallback (names with spaces).
        std::vector<std::string> fixed = {fixed_field(raw, 2), fixed_field(raw, 3), fixed_field(raw, 4)};
        const std::string f5 = fixed_field(raw, 5);
        const std::string f6 = fixed_field(raw, 6);
        if (!f5.empty() || !f6.empty()) {
            fixed.push_back(f5);
            fixed.push_back(f6);
        }
        return fixed;
    }

    // ---- COLUMNS ----
    void parse_column(const std::string& raw) {
        const auto tokens = split_whitespace(raw);
        if (std::find(tokens.begin(), tokens.end(), "'MARKER'") != tokens.end())
            fail("integer MARKER lines are not supported (the reference solver is for continuous QPs)");
        const auto fields = entry_fields(raw, /*blank_set_allowed=*/false);
        const std::string& column = fields[0];
        if (column.empty()) fail("COLUMNS line without a column name");
        int j;
        const auto it = column_index_.find(column);
        if (it == column_index_.end()) {
            j = static_cast<int>(column_names_.size());
            column_index_[column] = j;
            column_names_.push_back(column);
            objective_.push_back(0.0);
        } else {
            j = it->second;
            if (j != static_cast<int>(column_names_.size()) - 1)
                fail("entries of column '" + column + "' are not contiguous");
        }
        for (std::size_t k = 1; k + 1 < fields.size(); k += 2) {
            const int i = lookup_row(fields[k]);
            const double value = parse_number(fields[k + 1], "a matrix coefficient");
            if (i == -1) {
                objective_[static_cast<std::size_t>(j)] += value;
            } else if (i >= 0 && value != 0.0) {
                a_entries_.push_back({i, j, value});
            }
        }
    }

    // ---- RHS / RANGES ----
    void parse_rhs_or_range(const std::string& raw, bool is_range) {
        const auto fields = entry_fields(raw, /*blank_set_allowed=*/true);
        std::string& first_set = is_range ? range_set_ : rhs_set_;
        bool& seen = is_range ? seen_range_set_ : seen_rhs_set_;
        if (!seen) {
            first_set = fields[0];
            seen = true;
        } else if (fields[0] != first_set) {
            return;  // only the first set is used
        }
        for (std::size_t k = 1; k + 1 < fields.size(); k += 2) {
            const int i = lookup_row(fields[k]);
            const double value = parse_number(fields[k + 1], is_range ? "a range" : "a right-hand side");
            if (i == -2) continue;
            if (is_range) {
                if (i == -1) fail("RANGES entry on the objective row");
                range_[static_cast<std::size_t>(i)] = value;
            } else if (i == -1) {
                constant_ = -value;
            } else {
                rhs_[static_cast<std::size_t>(i)] = value;
            }
        }
    }

    // ---- BOUNDS ----
    void parse_bound(const std::string& raw) {
        if (lower_.size() != column_names_.size()) {
            lower_.assign(column_names_.size(), 0.0);
            upper_.assign(column_names_.size(), kInfinity);
            lower_given_.assign(column_names_.size(), false);
        }
        auto tokens = split_whitespace(raw);
        if (tokens.empty()) return;
        const std::string type = tokens[0];
        static const std::vector<std::string> kWithValue = {"UP", "LO", "FX", "MI", "PL", "FR"};
        static const std::vector<std::string> kRejected = {"BV", "LI", "UI", "SC"};
        if (std::find(kRejected.begin(), kRejected.end(), type) != kRejected.end())
            fail("bound type " + type + " (integer or semicontinuous) is not supported in a convex QP");
        if (std::find(kWithValue.begin(), kWithValue.end(), type) == kWithValue.end())
            fail("unknown bound type '" + type + "'");
        const bool needs_value = type == "UP" || type == "LO" || type == "FX";

        // Possible layouts: TYPE SET COL [VALUE], TYPE COL [VALUE] (blank set), or fixed columns.
        std::string set;
        std::string column;
        std::string value_text;
        auto try_layout = [&](std::size_t col_pos) {
            if (tokens.size() <= col_pos || column_index_.count(tokens[col_pos]) == 0) return false;
            const std::size_t values = tokens.size() - col_pos - 1;
            if (needs_value ? values != 1 : values > 1) return false;
            if (values == 1 && !is_number(tokens[col_pos + 1])) return false;
            set = col_pos == 2 ? tokens[1] : "";
            column = tokens[col_pos];
            value_text = values == 1 ? tokens[col_pos + 1] : "";
            return true;
        };
        if (!try_layout(2) && !try_layout(1)) {
            set = fixed_field(raw, 2);
            column = fixed_field(raw, 3);
            value_text = fixed_field(raw, 4);
            if (column.empty()) fail("BOUNDS line without a column name");
        }
        if (!seen_bound_set_) {
            bound_set_ = set;
            seen_bound_set_ = true;
        } else if (set != bound_set_) {
            return;
        }
        const auto j = static_cast<std::size_t>(lookup_column(column));
        double value = 0.0;
        if (needs_value) value = parse_number(value_text, "a bound value");
        if (type == "UP") {
            upper_[j] = value;
            if (value < 0.0 && !lower_given_[j] && lower_[j] == 0.0) lower_[j] = -kInfinity;
        } else if (type == "LO") {
            lower_[j] = value;
            lower_given_[j] = true;
        } else if (type == "FX") {
            lower_[j] = value;
            upper_[j] = value;
            lower_given_[j] = true;
        } else if (type == "FR") {
            lower_[j] = -kInfinity;
            upper_[j] = kInfinity;
            lower_given_[j] = true;
        } else if (type == "MI") {
            lower_[j] = -kInfinity;
            lower_given_[j] = true;
        } else if (type == "PL") {
            upper_[j] = kInfinity;
        }
    }

    // ---- QUADOBJ / QMATRIX ----
    void parse_quadratic(const std::string& raw) {
        auto tokens = split_whitespace(raw);
        std::string c1;
        std::string c2;
        std::string v;
        if (tokens.size() == 3 && column_index_.count(tokens[0]) && column_index_.count(tokens[1])) {
            c1 = tokens[0];
            c2 = tokens[1];
            v = tokens[2];
        } else {
            c1 = fixed_field(raw, 2);
            c2 = fixed_field(raw, 3);
            v = fixed_field(raw, 4);
        }
        const int i = lookup_column(c1);
        const int j = lookup_column(c2);
        const double value = parse_number(v, "a quadratic coefficient");
        if (value == 0.0) return;
        p_entries_.push_back({i, j, value});
        if (section_ == Section::kQuadLower && i != j) p_entries_.push_back({j, i, value});
    }

    static double finite_or_inf(double v) {
        if (v >= kMpsInfinity) return kInfinity;
        if (v <= -kMpsInfinity) return -kInfinity;
        return v;
    }

    QpProblem build() {
        const int n = static_cast<int>(column_names_.size());
        if (lower_.size() != column_names_.size()) {
            lower_.assign(column_names_.size(), 0.0);
            upper_.assign(column_names_.size(), kInfinity);
        }
        // Keep only constraint rows that are not free.
        std::vector<int> new_index(rows_.size(), -1);
        int m = 0;
        for (std::size_t i = 0; i < rows_.size(); ++i) {
            if (rows_[i] != RowType::kFree) new_index[i] = m++;
        }
        QpProblem qp;
        qp.name = name_;
        qp.c = constant_;
        qp.q = Eigen::Map<const Vector>(objective_.data(), n);
        qp.l.resize(m);
        qp.u.resize(m);
        for (std::size_t i = 0; i < rows_.size(); ++i) {
            const int k = new_index[i];
            if (k < 0) continue;
            const double b = rhs_[i];
            double lo = -kInfinity;
            double hi = kInfinity;
            switch (rows_[i]) {
                case RowType::kEqual: lo = hi = b; break;
                case RowType::kLess: hi = b; break;
                case RowType::kGreater: lo = b; break;
                default: break;
            }
            if (range_[i]) {
                const double r = *range_[i];
                switch (rows_[i]) {
                    case RowType::kEqual:
                        if (r > 0) hi = b + std::abs(r);
                        else lo = b - std::abs(r);
                        break;
                    case RowType::kLess: lo = b - std::abs(r); break;
                    case RowType::kGreater: hi = b + std::abs(r); break;
                    default: break;
                }
            }
            qp.l[k] = finite_or_inf(lo);
            qp.u[k] = finite_or_inf(hi);
        }
        qp.lb.resize(n);
        qp.ub.resize(n);
        for (int j = 0; j < n; ++j) {
            qp.lb[j] = finite_or_inf(lower_[static_cast<std::size_t>(j)]);
            qp.ub[j] = finite_or_inf(upper_[static_cast<std::size_t>(j)]);
        }
        std::vector<Eigen::Triplet<double>> a;
        a.reserve(a_entries_.size());
        for (const auto& t : a_entries_) {
            const int k = new_index[static_cast<std::size_t>(t.row)];
            if (k >= 0) a.emplace_back(k, t.col, t.value);
        }
        qp.A.resize(m, n);
        qp.A.setFromTriplets(a.begin(), a.end());
        std::vector<Eigen::Triplet<double>> p;
        p.reserve(p_entries_.size());
        for (const auto& t : p_entries_) p.emplace_back(t.row, t.col, t.value);
        qp.P.resize(n, n);
        // Duplicates are summed; a file listing an entry twice means the sum.
        qp.P.setFromTriplets(p.begin(), p.end());
        qp.P.makeCompressed();
        qp.A.makeCompressed();
        return qp;
    }

    std::string source_;
    int line_number_ = 0;
    Section section_ = Section::kNone;
    bool seen_name_ = false;
    std::string name_;
    bool has_objective_ = false;
    std::string objective_name_;
    std::vector<RowType> rows_;
    std::unordered_map<std::string, int> row_index_;
    std::vector<double> rhs_;
    std::vector<std::optional<double>> range_;
    std::unordered_map<std::string, int> column_index_;
    std::vector<std::string> column_names_;
    std::vector<double> objective_;
    std::vector<Triplet> a_entries_;
    std::vector<Triplet> p_entries_;
    double constant_ = 0.0;
    std::vector<double> lower_;
    std::vector<double> upper_;
    std::vector<bool> lower_given_;
    std::string rhs_set_, range_set_, bound_set_;
    bool seen_rhs_set_ = false, seen_range_set_ = false, seen_bound_set_ = false;
};

}  // namespace

QpProblem read_qps_string(const std::string& text, const std::string& source_name) {
    std::istringstream in(text);
    return QpsParser(source_name).parse(in);
}

QpProblem read_qps_file(const std::string& path) {
    std::ifstream in(path);
    if (!in) throw QpsError(path, 0, "cannot open file");
    return QpsParser(path).parse(in);
}

}  // namespace magmpc::reference
