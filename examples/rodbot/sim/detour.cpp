#include "detour.h"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace rodbot {

namespace {

using Eigen::MatrixXd;
using Eigen::VectorXd;

// The boundary is kept at the plan's own samples; between two of them the robot could cut a chord of length
// speed_max · step, which dips ρ − √(ρ² − (chord / 2)²) into a disc of radius ρ: the plan keeps that much more,
// and kPad for the violation the penalty's last weight leaves (of the order of 1 µm).
constexpr double kPad = 0.002;
// The penalty weights of the constraints, raised in turn (each stage starts from the last one's plan).
constexpr double kPenalties[] = {1e2, 1e4, 1e6, 1e8};
constexpr double kTerminalPosition = 10.0, kTerminalHeading = 1.0;  // the window's end joins the path

/// sin(x) / x and its derivative, by their series near 0.
double sinc(double x) { return std::abs(x) < 1e-4 ? 1 - x * x / 6 : std::sin(x) / x; }
double sinc_derivative(double x) { return std::abs(x) < 1e-4 ? -x / 3 : (x * std::cos(x) - std::sin(x)) / (x * x); }

/// The unicycle over a window, its inputs z = (v_0, ω_0, v_1, ω_1, …) constant over steps of h, exactly: an arc,
/// θ_{k+1} = θ_k + ω_k h, p_{k+1} = p_k + v_k h sinc(ω_k h / 2) (cos, sin)(θ_k + ω_k h / 2).
struct Rollout {
    std::vector<double> x, y, th;
    MatrixXd jx, jy, jth;  // ∂(x, y, θ)_k / ∂z, rows k = 0 … n

    void run(double x0, double y0, double th0, const VectorXd& z, double h, bool jacobian) {
        const Eigen::Index n = z.size() / 2;
        x.assign(static_cast<std::size_t>(n + 1), x0);
        y.assign(x.size(), y0);
        th.assign(x.size(), th0);
        std::vector<double> mid(static_cast<std::size_t>(n)), chord(mid.size()), dchord(mid.size());
        for (Eigen::Index j = 0; j < n; ++j) {
            const auto i = static_cast<std::size_t>(j);
            const double half = 0.5 * h * z(2 * j + 1);
            mid[i] = th[i] + half;
            chord[i] = h * sinc(half);                     // the step's chord per unit of v
            dchord[i] = 0.5 * h * h * sinc_derivative(half);  // its derivative with respect to ω
            x[i + 1] = x[i] + z(2 * j) * chord[i] * std::cos(mid[i]);
            y[i + 1] = y[i] + z(2 * j) * chord[i] * std::sin(mid[i]);
            th[i + 1] = th[i] + h * z(2 * j + 1);
        }
        if (!jacobian) return;
        jx.setZero(n + 1, 2 * n);
        jy.setZero(n + 1, 2 * n);
        jth.setZero(n + 1, 2 * n);
        // a_i = ∂p_{i+1}/∂θ_i = v_i chord_i (−sin, cos)(mid_i); prefix sums A_m = Σ_{i<m} a_i
        std::vector<double> ax(static_cast<std::size_t>(n + 1), 0.0), ay(ax.size(), 0.0);
        for (Eigen::Index j = 0; j < n; ++j) {
            const auto i = static_cast<std::size_t>(j);
            ax[i + 1] = ax[i] - z(2 * j) * chord[i] * std::sin(mid[i]);
            ay[i + 1] = ay[i] + z(2 * j) * chord[i] * std::cos(mid[i]);
        }
        for (Eigen::Index k = 1; k <= n; ++k) {
            const auto kk = static_cast<std::size_t>(k);
            for (Eigen::Index j = 0; j < k; ++j) {
                const auto i = static_cast<std::size_t>(j);
                const double c = std::cos(mid[i]), sn = std::sin(mid[i]), v = z(2 * j);
                jx(k, 2 * j) = chord[i] * c;
                jy(k, 2 * j) = chord[i] * sn;
                // ω_j turns step j by h/2 at its middle and shortens its chord, and turns every later step by h
                jx(k, 2 * j + 1) = 0.5 * h * (ax[i + 1] - ax[i]) + v * dchord[i] * c + h * (ax[kk] - ax[i + 1]);
                jy(k, 2 * j + 1) = 0.5 * h * (ay[i + 1] - ay[i]) + v * dchord[i] * sn + h * (ay[kk] - ay[i + 1]);
                jth(k, 2 * j + 1) = h;
            }
        }
    }
};

struct Disc {
    double x, y, rho;  // centre and the radius the plan keeps out of
};

/// The least-squares problem of one window: residuals r(z) (tracking error, the window's end, the inputs'
/// steps, and at penalty weight μ the boundaries and the input bounds, each a hinge), its Jacobian.
class WindowProblem {
public:
    WindowProblem(const std::vector<PathSample>& table, std::size_t i0, std::size_t m, Eigen::Index n,
                  std::vector<Disc> discs, const DetourSpec& spec)
        : table_(table), i0_(i0), m_(m), n_(n), discs_(std::move(discs)), spec_(spec) {}

    const PathSample& ref(Eigen::Index k) const { return table_[i0_ + static_cast<std::size_t>(k) * m_]; }

    /// ½ ‖r‖²; with J, also fills r and J.
    double evaluate(const VectorXd& z, double mu, VectorXd* r, MatrixXd* J) {
        const bool jac = J != nullptr;
        const PathSample& s0 = ref(0);
        roll_.run(s0.x, s0.y, s0.theta, z, spec_.step, jac);
        const double h = spec_.step, wt = std::sqrt(h), ws = std::sqrt(spec_.smoothing), wm = std::sqrt(mu);
        Eigen::Index row = 0;
        const Eigen::Index rows_max = 2 * n_ + 3 + 2 * (n_ + 1) + n_ * static_cast<Eigen::Index>(discs_.size()) + 4 * n_;
        if (jac) {
            r->setZero(rows_max);
            J->setZero(rows_max, 2 * n_);
        }
        double cost = 0;
        auto add = [&](double value, auto&& fill) {
            cost += 0.5 * value * value;
            if (jac) {
                (*r)(row) = value;
                fill(J->row(row));
                ++row;
            }
        };
        for (Eigen::Index k = 1; k <= n_; ++k) {
            const PathSample& q = ref(k);
            const auto kk = static_cast<std::size_t>(k);
            add(wt * (roll_.x[kk] - q.x), [&](auto&& jr) { jr = wt * roll_.jx.row(k); });
            add(wt * (roll_.y[kk] - q.y), [&](auto&& jr) { jr = wt * roll_.jy.row(k); });
        }
        const PathSample& e = ref(n_);
        const auto nn = static_cast<std::size_t>(n_);
        add(kTerminalPosition * (roll_.x[nn] - e.x), [&](auto&& jr) { jr = kTerminalPosition * roll_.jx.row(n_); });
        add(kTerminalPosition * (roll_.y[nn] - e.y), [&](auto&& jr) { jr = kTerminalPosition * roll_.jy.row(n_); });
        add(kTerminalHeading * (roll_.th[nn] - e.theta), [&](auto&& jr) { jr = kTerminalHeading * roll_.jth.row(n_); });
        // the inputs' steps, from the path's inputs before the window to the path's after it
        for (Eigen::Index j = 0; j <= n_; ++j) {
            for (int c = 0; c < 2; ++c) {
                const double before = j == 0 ? (c == 0 ? s0.v : s0.omega) : z(2 * (j - 1) + c);
                const double after = j == n_ ? (c == 0 ? e.v : e.omega) : z(2 * j + c);
                add(ws * (after - before), [&](auto&& jr) {
                    if (j < n_) jr(2 * j + c) = ws;
                    if (j > 0) jr(2 * (j - 1) + c) = -ws;
                });
            }
        }
        for (Eigen::Index k = 1; k <= n_; ++k) {
            const auto kk = static_cast<std::size_t>(k);
            for (const Disc& d : discs_) {
                const double dx = roll_.x[kk] - d.x, dy = roll_.y[kk] - d.y, dist = std::hypot(dx, dy);
                if (dist >= d.rho || dist == 0) continue;
                add(wm * (d.rho - dist), [&](auto&& jr) { jr = -wm / dist * (dx * roll_.jx.row(k) + dy * roll_.jy.row(k)); });
            }
        }
        for (Eigen::Index j = 0; j < n_; ++j) {
            const double v = z(2 * j), w = z(2 * j + 1);
            if (v > spec_.speed_max) add(wm * (v - spec_.speed_max), [&](auto&& jr) { jr(2 * j) = wm; });
            if (v < 0) add(-wm * v, [&](auto&& jr) { jr(2 * j) = -wm; });
            if (w > spec_.omega_max) add(wm * (w - spec_.omega_max), [&](auto&& jr) { jr(2 * j + 1) = wm; });
            if (w < spec_.omega_min) add(wm * (spec_.omega_min - w), [&](auto&& jr) { jr(2 * j + 1) = -wm; });
        }
        if (jac) {
            r->conservativeResize(row);
            J->conservativeResize(row, 2 * n_);
        }
        return cost;
    }

    const Rollout& rollout() const { return roll_; }

private:
    Rollout roll_;
    const std::vector<PathSample>& table_;
    std::size_t i0_, m_;
    Eigen::Index n_;
    std::vector<Disc> discs_;
    const DetourSpec& spec_;
};

/// Levenberg–Marquardt on the window's least squares, the penalty raised stage by stage.
VectorXd solve_window(WindowProblem& p, VectorXd z, int& iterations) {
    VectorXd r;
    MatrixXd J;
    for (double mu : kPenalties) {
        double lambda = 1e-3;
        for (int it = 0; it < 40; ++it) {
            const double f = p.evaluate(z, mu, &r, &J);
            ++iterations;
            MatrixXd H = MatrixXd::Zero(J.cols(), J.cols());
            H.selfadjointView<Eigen::Lower>().rankUpdate(J.transpose());
            H = H.selfadjointView<Eigen::Lower>();
            const VectorXd g = J.transpose() * r;
            bool accepted = false;
            while (lambda < 1e10) {
                MatrixXd A = H;
                A.diagonal() += lambda * (H.diagonal().array() + 1e-9).matrix();
                const VectorXd step = A.ldlt().solve(-g);
                const VectorXd trial = z + step;
                const double ft = p.evaluate(trial, mu, nullptr, nullptr);
                if (ft < f) {
                    z = trial;
                    lambda = std::max(lambda / 3, 1e-12);
                    accepted = f - ft > 1e-9 * (1 + f);
                    break;
                }
                lambda *= 4;
            }
            if (!accepted) break;
        }
    }
    return z;
}

}  // namespace

std::vector<PathSample> plan_detour(const std::vector<PathSample>& table, const std::vector<Obstacle>& obstacles,
                                    double robot_radius, const DetourSpec& spec, DetourInfo* info) {
    DetourInfo local;
    DetourInfo& out = info ? *info : local;
    out = DetourInfo{};
    std::vector<PathSample> plan = table;
    if (!spec.enabled || table.size() < 2) return plan;
    const double dt = table[1].t - table[0].t;
    const auto m = static_cast<std::size_t>(std::llround(spec.step / dt));
    if (m < 1 || std::abs(static_cast<double>(m) * dt - spec.step) > 1e-9)
        throw std::invalid_argument("detour: the step must be a multiple of the reference's table step");
    if (!(spec.speed_max > 0) || !(spec.omega_max > spec.omega_min)) throw std::invalid_argument("detour: empty input bounds");
    std::vector<Disc> discs;
    for (const Obstacle& o : obstacles)
        if (o.appear_at <= 0) {
            const double rho = o.radius + robot_radius + spec.margin, half_chord = 0.5 * spec.speed_max * spec.step;
            const double dip = half_chord < rho ? rho - std::sqrt(rho * rho - half_chord * half_chord) : rho;
            discs.push_back({o.x, o.y, rho + dip + kPad});
        }
    if (discs.empty()) return plan;
    auto inside = [&](const PathSample& q) {
        for (const Disc& d : discs)
            if (std::hypot(q.x - d.x, q.y - d.y) < d.rho) return true;
        return false;
    };
    // the windows: each pass of the reference through a boundary, widened by the lead and the lag, merged
    std::vector<std::pair<std::size_t, std::size_t>> windows;
    const auto lead = static_cast<std::size_t>(std::llround(spec.lead / dt));
    const auto lag = static_cast<std::size_t>(std::llround(spec.lag / dt));
    for (std::size_t i = 0; i < table.size();) {
        if (!inside(table[i])) {
            ++i;
            continue;
        }
        std::size_t j = i;
        while (j + 1 < table.size() && inside(table[j + 1])) ++j;
        const std::size_t a = i > lead ? i - lead : 0;
        const std::size_t b = std::min(table.size() - 1, j + lag);
        if (!windows.empty() && a <= windows.back().second) windows.back().second = b;
        else windows.push_back({a, b});
        i = j + 1;
    }
    double offset2 = 0;
    std::size_t offset_samples = 0;
    for (auto [a, b] : windows) {
        const auto n = static_cast<Eigen::Index>((b - a) / m);
        if (n < 2) continue;
        const std::size_t end = a + static_cast<std::size_t>(n) * m;
        WindowProblem p(table, a, m, n, discs, spec);
        VectorXd z(2 * n);
        for (Eigen::Index j = 0; j < n; ++j) {  // from the path's own inputs
            const PathSample& q = table[a + static_cast<std::size_t>(j) * m + m / 2];
            z(2 * j) = std::clamp(q.v, 0.0, spec.speed_max);
            z(2 * j + 1) = std::clamp(q.omega, spec.omega_min, spec.omega_max);
        }
        z = solve_window(p, z, out.iterations);
        for (Eigen::Index j = 0; j < n; ++j) {  // the penalty leaves the input bounds met to its residual: clamp exactly
            z(2 * j) = std::clamp(z(2 * j), 0.0, spec.speed_max);
            z(2 * j + 1) = std::clamp(z(2 * j + 1), spec.omega_min, spec.omega_max);
        }
        p.evaluate(z, 0, nullptr, nullptr);
        const Rollout& roll = p.rollout();
        for (std::size_t i = a; i < end; ++i) {
            const std::size_t k = (i - a) / m;
            const double tau = static_cast<double>(i - a - k * m) * dt;
            const double v = z(static_cast<Eigen::Index>(2 * k)), w = z(static_cast<Eigen::Index>(2 * k + 1));
            PathSample& q = plan[i];
            q.theta = roll.th[k] + w * tau;
            const double chord = v * tau * sinc(0.5 * w * tau);
            q.x = roll.x[k] + chord * std::cos(roll.th[k] + 0.5 * w * tau);
            q.y = roll.y[k] + chord * std::sin(roll.th[k] + 0.5 * w * tau);
            q.v = v;
            q.omega = w;
            offset2 += std::pow(q.x - table[i].x, 2) + std::pow(q.y - table[i].y, 2);
            ++offset_samples;
        }
        const auto nn = static_cast<std::size_t>(n);
        out.max_splice = std::max(out.max_splice, std::hypot(roll.x[nn] - table[end].x, roll.y[nn] - table[end].y));
        ++out.windows;
    }
    for (const PathSample& q : plan)
        for (const Obstacle& o : obstacles)
            if (o.appear_at <= 0) out.min_clearance = std::min(out.min_clearance, std::hypot(q.x - o.x, q.y - o.y) - o.radius - robot_radius);
    out.rms_offset = offset_samples > 0 ? std::sqrt(offset2 / static_cast<double>(offset_samples)) : 0;
    return plan;
}

}  // namespace rodbot
