#include "detour.h"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace rodbot {

namespace {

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

using Z = Eigen::Matrix<double, 5, 1>;   // a stage's state: the pose (x, y, θ) and the input before (v, ω)
using U = Eigen::Vector2d;                // its input (v, ω), constant over the step
using W = Eigen::Matrix<double, 1, 7>;    // a residual's row over (z, u)
using H7 = Eigen::Matrix<double, 7, 7>;
using G7 = Eigen::Matrix<double, 7, 1>;

/// One step of the unicycle, exactly: an arc, θ⁺ = θ + ω h, p⁺ = p + v h sinc(ω h / 2) (cos, sin)(θ + ω h / 2);
/// the input becomes the state's input before. With A, B: its derivatives.
Z arc(const Z& z, const U& u, double h, Eigen::Matrix<double, 5, 5>* A = nullptr, Eigen::Matrix<double, 5, 2>* B = nullptr) {
    const double half = 0.5 * h * u(1), mid = z(2) + half, chord = h * sinc(half);
    const double c = std::cos(mid), s = std::sin(mid);
    Z next;
    next << z(0) + u(0) * chord * c, z(1) + u(0) * chord * s, z(2) + h * u(1), u(0), u(1);
    if (A && B) {
        const double dchord = 0.5 * h * h * sinc_derivative(half);  // ∂chord/∂ω
        A->setZero();
        A->topLeftCorner<3, 3>().setIdentity();
        (*A)(0, 2) = -u(0) * chord * s;
        (*A)(1, 2) = u(0) * chord * c;
        B->setZero();
        (*B)(0, 0) = chord * c;
        (*B)(1, 0) = chord * s;
        // ω turns the step by h/2 at its middle and shortens its chord
        (*B)(0, 1) = u(0) * (dchord * c - 0.5 * h * chord * s);
        (*B)(1, 1) = u(0) * (dchord * s + 0.5 * h * chord * c);
        (*B)(2, 1) = h;
        (*B)(3, 0) = 1;
        (*B)(4, 1) = 1;
    }
    return next;
}

/// Sums ½ Σ r² of the residuals added, and with `derivatives` their Gauss–Newton Hessian JᵀJ and gradient Jᵀr.
struct Terms {
    bool derivatives = false;
    double cost = 0;
    H7 H = H7::Zero();
    G7 g = G7::Zero();
    void add(double r, const W& j) {
        cost += 0.5 * r * r;
        if (!derivatives) return;
        H.noalias() += j.transpose() * j;
        g.noalias() += j.transpose() * r;
    }
};

/// The least-squares problem of one window, stage by stage: the tracking error at each step's end, the window's
/// end on the path, the inputs' steps (from the input before the window to the path's after it), and at penalty
/// weight μ the boundaries and the input bounds, each a hinge. Stage j < n holds z_j's terms (j ≥ 1) and u_j's;
/// stage n the terminal's.
class WindowProblem {
public:
    WindowProblem(const std::vector<PathSample>& table, std::size_t i0, std::size_t m, int n, const PathSample& start,
                  std::vector<MovingDisc> discs, const DetourSpec& spec, const SideHint* hint)
        : table_(table), i0_(i0), m_(m), n_(n), start_(start), discs_(std::move(discs)), spec_(spec) {
        if (hint) hint_ = *hint;
    }
    /// The side hint pulls the plan toward a point beside an obstacle at the first penalty weight only, the
    /// boundaries off (their hinges would hold a plan that starts between two of them there): it picks the side,
    /// the constraints and the tracking error decide the rest.
    void use_hint(bool on) { hint_on_ = on && hint_.weight > 0; }
    int steps() const { return n_; }
    double step() const { return spec_.step; }
    Z initial() const {
        Z z;
        z << start_.x, start_.y, start_.theta, start_.v, start_.omega;
        return z;
    }
    const PathSample& ref(int k) const { return table_[i0_ + static_cast<std::size_t>(k) * m_]; }

    /// Stage j's residuals at (z, u) (u unused at j = n).
    void stage(int j, const Z& z, const U& u, double mu, Terms& t) const {
        const double wt = std::sqrt(spec_.step), ws = std::sqrt(spec_.smoothing), wm = std::sqrt(mu);
        auto unit = [](int i, double w) {
            W row = W::Zero();
            row(i) = w;
            return row;
        };
        if (j >= 1) {
            const PathSample& q = ref(j);
            t.add(wt * (z(0) - q.x), unit(0, wt));
            t.add(wt * (z(1) - q.y), unit(1, wt));
            static const std::vector<MovingDisc> none;
            for (const MovingDisc& d : hint_on_ ? none : discs_) {
                const auto c = d.centre_at(q.t);
                const double rho = d.radius_at(q.t), dx = z(0) - c[0], dy = z(1) - c[1], dist = std::hypot(dx, dy);
                if (dist >= rho || dist == 0) continue;
                W row = W::Zero();
                row(0) = -wm * dx / dist;
                row(1) = -wm * dy / dist;
                t.add(wm * (rho - dist), row);
            }
            if (hint_on_ && hint_.step == j) {
                const double wh = std::sqrt(hint_.weight);
                t.add(wh * (z(0) - hint_.x), unit(0, wh));
                t.add(wh * (z(1) - hint_.y), unit(1, wh));
            }
        }
        if (j == n_) {
            const PathSample& e = ref(n_);
            t.add(kTerminalPosition * (z(0) - e.x), unit(0, kTerminalPosition));
            t.add(kTerminalPosition * (z(1) - e.y), unit(1, kTerminalPosition));
            t.add(kTerminalHeading * (z(2) - e.theta), unit(2, kTerminalHeading));
            t.add(ws * (e.v - z(3)), unit(3, -ws));  // the step to the path's inputs after the window
            t.add(ws * (e.omega - z(4)), unit(4, -ws));
            return;
        }
        for (int c = 0; c < 2; ++c) {
            W row = W::Zero();
            row(5 + c) = ws;
            row(3 + c) = -ws;
            t.add(ws * (u(c) - z(3 + c)), row);
        }
        if (u(0) > spec_.speed_max) t.add(wm * (u(0) - spec_.speed_max), unit(5, wm));
        if (u(0) < 0) t.add(-wm * u(0), unit(5, -wm));
        if (u(1) > spec_.omega_max) t.add(wm * (u(1) - spec_.omega_max), unit(6, wm));
        if (u(1) < spec_.omega_min) t.add(wm * (spec_.omega_min - u(1)), unit(6, -wm));
    }

    /// ½ ‖r‖² of the inputs rolled out from the start; fills the states z_0 … z_n.
    double cost(const std::vector<U>& u, double mu, std::vector<Z>& z) const {
        z.resize(static_cast<std::size_t>(n_) + 1);
        z[0] = initial();
        Terms t;
        for (int j = 0; j < n_; ++j) {
            const auto i = static_cast<std::size_t>(j);
            stage(j, z[i], u[i], mu, t);
            z[i + 1] = arc(z[i], u[i], spec_.step);
        }
        stage(n_, z.back(), U::Zero(), mu, t);
        return t.cost;
    }

private:
    const std::vector<PathSample>& table_;
    std::size_t i0_, m_;
    int n_;
    PathSample start_;
    std::vector<MovingDisc> discs_;
    const DetourSpec& spec_;
    SideHint hint_{};
    bool hint_on_ = false;
};

/// Gauss–Newton on the window's least squares, stage-wise: each iteration solves the linearised problem by the
/// Riccati recursion of its LQR (O(n) per iteration, where the dense normal equations were O(n³)), damped on the
/// inputs in the Levenberg–Marquardt way, and rolls the result out with its feedback gains. The penalty is raised
/// stage by stage (a warm start from a plan that met the constraints begins at the last weights).
std::vector<U> solve_window(WindowProblem& p, std::vector<U> u, bool warm, const PlanEffort& effort, int& iterations) {
    using M5 = Eigen::Matrix<double, 5, 5>;
    using M52 = Eigen::Matrix<double, 5, 2>;
    const int n = p.steps();
    const auto nn = static_cast<std::size_t>(n);
    std::vector<Z> z, trial_z;
    std::vector<U> trial(nn), d(nn);
    std::vector<Eigen::Matrix<double, 2, 5>> K(nn);
    std::vector<M5> A(nn);
    std::vector<M52> B(nn);
    std::vector<H7> Hs(nn + 1);
    std::vector<G7> gs(nn + 1);
    const std::size_t first = warm ? std::size(kPenalties) - static_cast<std::size_t>(effort.warm_stages) : 0;
    for (std::size_t stage = first; stage < std::size(kPenalties); ++stage) {
        const double mu = kPenalties[stage];
        p.use_hint(stage == first && !warm);
        double lambda = 1e-3;
        double f = p.cost(u, mu, z);
        for (int it = 0; it < effort.iterations_per_stage; ++it) {
            ++iterations;
            for (std::size_t j = 0; j <= nn; ++j) {  // linearise about the rollout
                Terms t;
                t.derivatives = true;
                p.stage(static_cast<int>(j), z[j], j < nn ? u[j] : U::Zero(), mu, t);
                Hs[j] = t.H;
                gs[j] = t.g;
                if (j < nn) arc(z[j], u[j], p.step(), &A[j], &B[j]);
            }
            bool accepted = false;
            while (lambda < 1e10) {
                // backward: V(z) ≈ ½ zᵀ Vzz z + Vzᵀ z from the terminal stage on
                M5 Vzz = Hs[nn].topLeftCorner<5, 5>();
                Z Vz = gs[nn].head<5>();
                bool ok = true;
                for (std::size_t jj = nn; jj-- > 0;) {
                    const H7& H = Hs[jj];
                    const M5 Qzz = H.topLeftCorner<5, 5>() + A[jj].transpose() * Vzz * A[jj];
                    const Eigen::Matrix<double, 2, 5> Quz = H.bottomLeftCorner<2, 5>() + B[jj].transpose() * Vzz * A[jj];
                    Eigen::Matrix2d Quu = H.bottomRightCorner<2, 2>() + B[jj].transpose() * Vzz * B[jj];
                    const Z Qz = gs[jj].head<5>() + A[jj].transpose() * Vz;
                    const U Qu = gs[jj].tail<2>() + B[jj].transpose() * Vz;
                    Quu.diagonal() += lambda * (Quu.diagonal().array() + 1e-9).matrix();
                    const Eigen::LLT<Eigen::Matrix2d> llt(Quu);
                    if (llt.info() != Eigen::Success) {
                        ok = false;
                        break;
                    }
                    K[jj] = -llt.solve(Quz);
                    d[jj] = -llt.solve(Qu);
                    Vz = Qz + K[jj].transpose() * Quu * d[jj] + K[jj].transpose() * Qu + Quz.transpose() * d[jj];
                    Vzz = Qzz + K[jj].transpose() * Quu * K[jj] + K[jj].transpose() * Quz + Quz.transpose() * K[jj];
                    Vzz = 0.5 * (Vzz + Vzz.transpose()).eval();
                }
                if (ok) {  // forward: the new inputs with the feedback on the new rollout's deviation
                    trial_z.resize(nn + 1);
                    trial_z[0] = z[0];
                    for (std::size_t j = 0; j < nn; ++j) {
                        trial[j] = u[j] + d[j] + K[j] * (trial_z[j] - z[j]);
                        trial_z[j + 1] = arc(trial_z[j], trial[j], p.step());
                    }
                    std::vector<Z> rolled;
                    const double ft = p.cost(trial, mu, rolled);
                    if (ft < f) {
                        accepted = f - ft > effort.tolerance * (1 + f);
                        u.swap(trial);
                        z.swap(rolled);
                        f = ft;
                        lambda = std::max(lambda / 3, 1e-12);
                        break;
                    }
                }
                lambda *= 4;
            }
            if (!accepted) break;
        }
    }
    return u;
}

std::size_t table_steps(const std::vector<PathSample>& table, const DetourSpec& spec) {
    const double dt = table[1].t - table[0].t;
    const auto m = static_cast<std::size_t>(std::llround(spec.step / dt));
    if (m < 1 || std::abs(static_cast<double>(m) * dt - spec.step) > 1e-9)
        throw std::invalid_argument("detour: the step must be a multiple of the reference's table step");
    if (!(spec.speed_max > 0) || !(spec.omega_max > spec.omega_min)) throw std::invalid_argument("detour: empty input bounds");
    return m;
}

}  // namespace

MovingDisc boundary_disc(double x, double y, double radius, double robot_radius, const DetourSpec& spec) {
    const double rho = radius + robot_radius + spec.margin, half_chord = 0.5 * spec.speed_max * spec.step;
    const double dip = half_chord < rho ? rho - std::sqrt(rho * rho - half_chord * half_chord) : rho;
    MovingDisc d{x, y, 0, 0, rho + dip + kPad, 0, 0, 0, nullptr, 0.01};
    return d;
}

WindowPlan plan_window(const std::vector<PathSample>& table, std::size_t i0, int steps, const PathSample& start,
                       const std::vector<MovingDisc>& discs, const DetourSpec& spec, const std::vector<double>& guess,
                       const SideHint* hint, const PlanEffort& effort) {
    const std::size_t m = table_steps(table, spec);
    const int n = steps;
    const auto nn = static_cast<std::size_t>(n);
    if (n < 1 || i0 + nn * m >= table.size()) throw std::invalid_argument("detour: the window leaves the table");
    WindowProblem p(table, i0, m, n, start, discs, spec, hint);
    const bool warm = guess.size() == 2 * nn;
    std::vector<U> u(nn);
    for (std::size_t j = 0; j < nn; ++j) {  // from the guess, else the path's own inputs
        const PathSample& q = table[i0 + j * m + m / 2];
        u[j] = U(std::clamp(warm ? guess[2 * j] : q.v, 0.0, spec.speed_max),
                 std::clamp(warm ? guess[2 * j + 1] : q.omega, spec.omega_min, spec.omega_max));
    }
    WindowPlan out;
    u = solve_window(p, u, warm, effort, out.iterations);
    for (U& v : u) {  // the penalty leaves the input bounds met to its residual: clamp exactly
        v(0) = std::clamp(v(0), 0.0, spec.speed_max);
        v(1) = std::clamp(v(1), spec.omega_min, spec.omega_max);
    }
    std::vector<Z> z;
    p.use_hint(false);
    out.cost = p.cost(u, kPenalties[std::size(kPenalties) - 1], z);
    for (const U& v : u) {
        out.inputs.push_back(v(0));
        out.inputs.push_back(v(1));
    }
    out.samples.reserve(nn * m);
    const double dt = table[1].t - table[0].t;
    for (std::size_t i = i0; i < i0 + nn * m; ++i) {
        const std::size_t k = (i - i0) / m;
        const double tau = static_cast<double>(i - i0 - k * m) * dt;
        const double v = u[k](0), w = u[k](1);
        PathSample q = table[i];
        q.theta = z[k](2) + w * tau;
        const double chord = v * tau * sinc(0.5 * w * tau);
        q.x = z[k](0) + chord * std::cos(z[k](2) + 0.5 * w * tau);
        q.y = z[k](1) + chord * std::sin(z[k](2) + 0.5 * w * tau);
        q.v = v;
        q.omega = w;
        out.samples.push_back(q);
    }
    const PathSample& e = table[i0 + nn * m];
    out.splice = std::hypot(z[nn](0) - e.x, z[nn](1) - e.y);
    return out;
}

std::vector<PathSample> plan_detour(const std::vector<PathSample>& table, const std::vector<Obstacle>& obstacles,
                                    double robot_radius, const DetourSpec& spec, DetourInfo* info) {
    DetourInfo local;
    DetourInfo& out = info ? *info : local;
    out = DetourInfo{};
    std::vector<PathSample> plan = table;
    if (!spec.enabled || table.size() < 2) return plan;
    const std::size_t m = table_steps(table, spec);
    const double dt = table[1].t - table[0].t;
    std::vector<MovingDisc> discs;
    for (const Obstacle& o : obstacles)
        if (o.appear_at <= 0) discs.push_back(boundary_disc(o.x, o.y, o.radius, robot_radius, spec));
    if (discs.empty()) return plan;
    auto inside = [&](const PathSample& q) {
        for (const MovingDisc& d : discs)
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
        const auto n = static_cast<int>((b - a) / m);
        if (n < 2) continue;
        const WindowPlan w = plan_window(table, a, n, table[a], discs, spec, {}, nullptr, PlanEffort{});
        out.iterations += w.iterations;
        for (std::size_t i = 0; i < w.samples.size(); ++i) {
            plan[a + i] = w.samples[i];
            offset2 += std::pow(w.samples[i].x - table[a + i].x, 2) + std::pow(w.samples[i].y - table[a + i].y, 2);
            ++offset_samples;
        }
        out.max_splice = std::max(out.max_splice, w.splice);
        ++out.windows;
    }
    for (const PathSample& q : plan)
        for (const Obstacle& o : obstacles)
            if (o.appear_at <= 0) out.min_clearance = std::min(out.min_clearance, std::hypot(q.x - o.x, q.y - o.y) - o.radius - robot_radius);
    out.rms_offset = offset_samples > 0 ? std::sqrt(offset2 / static_cast<double>(offset_samples)) : 0;
    return plan;
}

}  // namespace rodbot
