#include "calibration.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "spec_types.h"

namespace magmpc::gen {

namespace {

std::vector<std::string> tokens(const std::string& line) {
    std::istringstream in(line);
    std::vector<std::string> out;
    std::string t;
    while (in >> t) out.push_back(t);
    return out;
}

class GridParser {
public:
    GridParser(std::string file, const std::string& text) : file_(std::move(file)), in_(text) {}

    CalibrationGrid parse() {
        CalibrationGrid g;
        g.file = file_;
        const long count = integers(1)[0];
        const auto n = integers(3);
        for (int a = 0; a < 3; ++a) {
            if (n[static_cast<std::size_t>(a)] < 2) fail("each axis needs at least 2 points, found " + std::to_string(n[static_cast<std::size_t>(a)]));
            g.n[static_cast<std::size_t>(a)] = static_cast<int>(n[static_cast<std::size_t>(a)]);
        }
        if (static_cast<long>(g.n[0]) * g.n[1] * g.n[2] != count)
            fail(std::to_string(g.n[0]) + " x " + std::to_string(g.n[1]) + " x " + std::to_string(g.n[2]) + " points, but line 1 says " +
                 std::to_string(count));
        static const char* axis_name[3] = {"x", "y", "z"};
        for (std::size_t a = 0; a < 3; ++a) {
            const auto v = reals(2);
            if (!(v[0] < v[1])) fail(std::string("axis ") + axis_name[a] + " is not increasing (min " + text(v[0]) + ", max " + text(v[1]) + ")");
            g.lo[a] = v[0];
            g.hi[a] = v[1];
        }
        g.field.assign(static_cast<std::size_t>(count), {0, 0, 0});
        std::vector<char> seen(static_cast<std::size_t>(count), 0);
        for (long i = 0; i < count; ++i) {
            if (!next_line())
                fail("expected " + std::to_string(count) + " grid points, found " + std::to_string(i) + " (file ends here)");
            const auto v = reals(6, false);
            std::array<int, 3> idx{};
            for (std::size_t a = 0; a < 3; ++a) {
                const double pitch = (g.hi[a] - g.lo[a]) / (g.n[a] - 1);
                const double f = (v[a] - g.lo[a]) / pitch;
                const long k = std::lround(f);
                if (k < 0 || k >= g.n[a] || std::abs(f - static_cast<double>(k)) > 1e-3)
                    fail(std::string("point ") + axis_name[a] + " = " + text(v[a]) + " is not on the grid of lines 2-5");
                idx[a] = static_cast<int>(k);
            }
            const std::size_t slot = static_cast<std::size_t>((idx[0] * g.n[1] + idx[1]) * g.n[2] + idx[2]);
            if (seen[slot]) fail("grid point (" + text(v[0]) + ", " + text(v[1]) + ", " + text(v[2]) + ") appears twice");
            seen[slot] = 1;
            g.field[slot] = {v[3], v[4], v[5]};
        }
        while (next_line())
            if (!tokens(line_).empty()) fail("more grid points than the " + std::to_string(count) + " of line 1");
        return g;
    }

private:
    [[noreturn]] void fail(const std::string& message) const { throw SpecError(file_, line_no_, 1, message); }

    static std::string text(double v) {
        std::ostringstream s;
        s << v;
        return s.str();
    }

    bool next_line() {
        if (!std::getline(in_, line_)) return false;
        ++line_no_;
        return true;
    }

    std::vector<double> reals(std::size_t count, bool read_line = true) {
        if (read_line && !next_line()) fail("the file ends inside its header");
        const auto t = tokens(line_);
        if (t.size() != count) fail("expected " + std::to_string(count) + " numbers, found " + std::to_string(t.size()));
        std::vector<double> out;
        for (const auto& s : t) {
            char* end = nullptr;
            const double v = std::strtod(s.c_str(), &end);
            if (end == s.c_str() || *end != '\0') fail("'" + s + "' is not a number");
            if (!std::isfinite(v)) fail("'" + s + "' is not finite");
            out.push_back(v);
        }
        return out;
    }

    std::vector<long> integers(std::size_t count) {
        const auto v = reals(count);
        std::vector<long> out;
        for (double x : v) {
            if (x != std::floor(x) || std::abs(x) > 1e8) fail("expected whole numbers");
            out.push_back(static_cast<long>(x));
        }
        return out;
    }

    std::string file_;
    std::istringstream in_;
    std::string line_;
    int line_no_ = 0;
};

/// Monomials of total degree ≤ D (i outermost, then j, then k: the runtime's order) at normalised s.
Eigen::RowVectorXd monomials(const std::array<double, 3>& s, int degree) {
    Eigen::RowVectorXd row(polynomial_terms(degree));
    int t = 0;
    for (int i = 0; i <= degree; ++i)
        for (int j = 0; i + j <= degree; ++j)
            for (int k = 0; i + j + k <= degree; ++k)
                row(t++) = std::pow(s[0], i) * std::pow(s[1], j) * std::pow(s[2], k);
    return row;
}

std::array<double, 3> normalised(const FieldFit& fit, const std::array<double, 3>& p) {
    return {(p[0] - fit.center[0]) / fit.half[0], (p[1] - fit.center[1]) / fit.half[1], (p[2] - fit.center[2]) / fit.half[2]};
}

double centre_field(const std::vector<CalibrationGrid>& grids) {
    double best = 0;
    for (const auto& g : grids) {
        const auto& b = g.at(g.n[0] / 2, g.n[1] / 2, g.n[2] / 2);
        best = std::max(best, std::sqrt(b[0] * b[0] + b[1] * b[1] + b[2] * b[2]));
    }
    return best;
}

bool held_out(const CalibrationGrid& g, int ix, int iy, int iz) {
    const bool interior = ix > 0 && iy > 0 && iz > 0 && ix + 1 < g.n[0] && iy + 1 < g.n[1] && iz + 1 < g.n[2];
    return interior && (ix + iy + iz) % 2 == 1;
}

/// Least-squares fit of every coil and component on the points `use` accepts.
template <class Use>
void solve_fit(const std::vector<CalibrationGrid>& grids, FieldFit& fit, Use use) {
    const CalibrationGrid& g0 = grids.front();
    std::vector<std::array<int, 3>> points;
    for (int ix = 0; ix < g0.n[0]; ++ix)
        for (int iy = 0; iy < g0.n[1]; ++iy)
            for (int iz = 0; iz < g0.n[2]; ++iz)
                if (use(ix, iy, iz)) points.push_back({ix, iy, iz});
    Eigen::MatrixXd V(static_cast<Eigen::Index>(points.size()), fit.terms);
    for (std::size_t r = 0; r < points.size(); ++r)
        V.row(static_cast<Eigen::Index>(r)) = monomials(normalised(fit, g0.point(points[r][0], points[r][1], points[r][2])), fit.degree);
    const Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(V);
    fit.coef.assign(grids.size(), {});
    for (std::size_t c = 0; c < grids.size(); ++c) {
        Eigen::MatrixXd rhs(static_cast<Eigen::Index>(points.size()), 3);
        for (std::size_t r = 0; r < points.size(); ++r)
            for (int k = 0; k < 3; ++k)
                rhs(static_cast<Eigen::Index>(r), k) = grids[c].at(points[r][0], points[r][1], points[r][2])[static_cast<std::size_t>(k)];
        const Eigen::MatrixXd sol = qr.solve(rhs);
        for (int k = 0; k < 3; ++k) fit.coef[c][static_cast<std::size_t>(k)].assign(sol.col(k).data(), sol.col(k).data() + fit.terms);
    }
}

/// RMS and max error of the fit on the points `use` accepts, relative to the centre field.
template <class Use>
std::pair<double, double> fit_error(const std::vector<CalibrationGrid>& grids, const FieldFit& fit, Use use) {
    const double scale = centre_field(grids);
    double sum = 0, worst = 0;
    long count = 0;
    const CalibrationGrid& g0 = grids.front();
    for (std::size_t c = 0; c < grids.size(); ++c)
        for (int ix = 0; ix < g0.n[0]; ++ix)
            for (int iy = 0; iy < g0.n[1]; ++iy)
                for (int iz = 0; iz < g0.n[2]; ++iz) {
                    if (!use(ix, iy, iz)) continue;
                    std::array<double, 3> b{};
                    evaluate_fit(fit, static_cast<int>(c), g0.point(ix, iy, iz), b);
                    const auto& m = grids[c].at(ix, iy, iz);
                    const double e2 = (b[0] - m[0]) * (b[0] - m[0]) + (b[1] - m[1]) * (b[1] - m[1]) + (b[2] - m[2]) * (b[2] - m[2]);
                    sum += e2;
                    worst = std::max(worst, std::sqrt(e2));
                    ++count;
                }
    return {std::sqrt(sum / static_cast<double>(std::max(count, 1L))) / scale, worst / scale};
}

FieldFit fit_degree(const std::vector<CalibrationGrid>& grids, int degree, bool holdout) {
    const CalibrationGrid& g = grids.front();
    FieldFit fit;
    fit.degree = degree;
    fit.terms = polynomial_terms(degree);
    for (std::size_t a = 0; a < 3; ++a) {
        fit.center[a] = 0.5 * (g.lo[a] + g.hi[a]);
        fit.half[a] = 0.5 * (g.hi[a] - g.lo[a]);
    }
    if (holdout) solve_fit(grids, fit, [&](int x, int y, int z) { return !held_out(g, x, y, z); });
    else solve_fit(grids, fit, [](int, int, int) { return true; });
    return fit;
}

}  // namespace

std::array<double, 3> CalibrationGrid::point(int ix, int iy, int iz) const {
    const int idx[3] = {ix, iy, iz};
    std::array<double, 3> p{};
    for (std::size_t a = 0; a < 3; ++a) p[a] = lo[a] + (hi[a] - lo[a]) * idx[a] / (n[a] - 1);
    return p;
}

CalibrationGrid read_calibration(const std::string& path, std::string* text) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw SpecError(path, 0, 0, "cannot open calibration file");
    std::ostringstream bytes;
    bytes << in.rdbuf();
    if (text) *text = bytes.str();
    return GridParser(path, bytes.str()).parse();
}

int polynomial_terms(int degree) { return (degree + 1) * (degree + 2) * (degree + 3) / 6; }

void evaluate_fit(const FieldFit& fit, int coil, const std::array<double, 3>& p, std::array<double, 3>& b,
                  std::array<std::array<double, 3>, 3>* jacobian) {
    const auto s = normalised(fit, p);
    const Eigen::RowVectorXd m = monomials(s, fit.degree);
    const auto& coef = fit.coef[static_cast<std::size_t>(coil)];
    for (std::size_t c = 0; c < 3; ++c) b[c] = m.dot(Eigen::Map<const Eigen::VectorXd>(coef[c].data(), fit.terms));
    if (!jacobian) return;
    for (std::size_t c = 0; c < 3; ++c) {
        std::array<double, 3> d{0, 0, 0};
        int t = 0;
        for (int i = 0; i <= fit.degree; ++i)
            for (int j = 0; i + j <= fit.degree; ++j)
                for (int k = 0; i + j + k <= fit.degree; ++k, ++t) {
                    const double w = coef[c][static_cast<std::size_t>(t)];
                    if (i > 0) d[0] += w * i * std::pow(s[0], i - 1) * std::pow(s[1], j) * std::pow(s[2], k) / fit.half[0];
                    if (j > 0) d[1] += w * j * std::pow(s[0], i) * std::pow(s[1], j - 1) * std::pow(s[2], k) / fit.half[1];
                    if (k > 0) d[2] += w * k * std::pow(s[0], i) * std::pow(s[1], j) * std::pow(s[2], k - 1) / fit.half[2];
                }
        (*jacobian)[c] = d;
    }
}

FieldFit fit_field(const std::vector<CalibrationGrid>& grids, int degree) {
    std::vector<DegreeError> errors;
    const CalibrationGrid& g = grids.front();
    for (int d = 2; d <= 8; ++d) {
        const FieldFit trial = fit_degree(grids, d, true);
        const auto [rms, worst] = fit_error(grids, trial, [&](int x, int y, int z) { return held_out(g, x, y, z); });
        errors.push_back({d, rms, worst});
    }
    int chosen = degree;
    if (chosen == 0) {
        double best = errors.front().max_rel;
        for (const auto& e : errors) best = std::min(best, e.max_rel);
        for (const auto& e : errors)
            if (e.max_rel <= 1.1 * best) {
                chosen = e.degree;
                break;
            }
    }
    FieldFit fit = fit_degree(grids, chosen, false);
    fit.heldout = errors;
    const auto [rms, worst] = fit_error(grids, fit, [](int, int, int) { return true; });
    fit.fit_rms_rel = rms;
    fit.fit_max_rel = worst;
    return fit;
}

}  // namespace magmpc::gen
