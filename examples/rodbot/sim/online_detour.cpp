#include "online_detour.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <future>

namespace rodbot {

namespace {

// How far ahead of now the planner looks for passes of the reference through a predicted boundary [s], beyond
// the window's lead: a pass further ahead is planned when it comes into view.
constexpr double kLookahead = 10.0;
// The side hint's point: this far outside every boundary, across the path from the deepest point of the pass
// [mm]; its weight against the tracking error's (1 per step and mm²) is what makes the cold plan choose that side.
constexpr double kHintClearance = 0.05, kHintWeight = 10.0;
constexpr double kHintReach = 4.0, kHintStepOut = 0.02;  // mm: how far across the path it looks, in steps of
// A plan kept (warm-started) is tried again round both sides this often [s]: what the tracker knows of an
// obstacle improves, and the side chosen on its first, uncertain prediction may no longer be the better one.
constexpr double kSideRecheck = 2.0;
// What the penalty's last weight leaves inside a disc when the iterations run out [mm] (beyond detour.cpp's pad).
constexpr double kPenaltyResidual = 0.005;
// The relative decrease that ends a penalty weight's iterations online (the plan made once per scenario: 1e-9).
constexpr double kTolerance = 1e-6;

/// The discs the planner keeps out of: the obstacles as predicted at t (with their margin of now: it plans again
/// as the prediction changes; the margin's growth over the horizon is the board's, its half-spaces every solve),
/// or, given, their known futures.
std::vector<MovingDisc> planner_discs(const std::vector<ObstacleDisc>& obstacles, const std::vector<std::vector<std::array<double, 2>>>& futures,
                                      double t, double robot_radius, const DetourSpec& spec) {
    std::vector<MovingDisc> discs;
    for (std::size_t j = 0; j < obstacles.size(); ++j) {
        const ObstacleDisc& o = obstacles[j];
        MovingDisc d = boundary_disc(o.x, o.y, o.radius, robot_radius, spec);
        d.vx = o.vx, d.vy = o.vy, d.t0 = t;
        if (j < futures.size()) d.track = std::make_shared<const std::vector<std::array<double, 2>>>(futures[j]);
        discs.push_back(d);
    }
    return discs;
}

/// The next pass of the path through a predicted boundary from table index `from`: its first and last samples
/// inside and its deepest one. Passes closer than `merge` samples are one; a pass seen before `scan_end` goes on
/// to its end.
struct Pass {
    bool found = false;
    std::size_t first_in = 0, last_in = 0, deepest = 0;
};

Pass next_pass(const std::vector<PathSample>& table, const std::vector<MovingDisc>& discs, std::size_t from, std::size_t scan_end,
               std::size_t merge) {
    Pass p;
    double depth = 0;
    for (std::size_t i = from; i < table.size() - 1; ++i) {
        if (p.found && i > p.last_in + merge) break;
        if (i > scan_end && (!p.found || i > p.last_in + 1)) break;
        for (const MovingDisc& d : discs) {
            const auto c = d.centre_at(table[i].t);
            const double inside = d.radius_at(table[i].t) - std::hypot(table[i].x - c[0], table[i].y - c[1]);
            if (inside <= 0) continue;
            if (!p.found) p.first_in = i;
            p.found = true;
            p.last_in = i;
            if (inside > depth) depth = inside, p.deepest = i;
        }
    }
    return p;
}

/// A plan's least clearance from every disc over its samples (negative: inside).
double plan_clearance(const WindowPlan& w, const std::vector<MovingDisc>& discs) {
    double worst = INFINITY;
    for (const PathSample& q : w.samples)
        for (const MovingDisc& d : discs) {
            const auto c = d.centre_at(q.t);
            worst = std::min(worst, std::hypot(q.x - c[0], q.y - c[1]) - d.radius_at(q.t));
        }
    return worst;
}

/// The pull toward one side (+1 the path's left, −1 its right) at the window's step: the point across the path
/// from q that is outside every disc.
SideHint side_hint(const PathSample& q, const std::vector<MovingDisc>& discs, double side, int step) {
    const double nx = -std::sin(q.theta), ny = std::cos(q.theta);
    double offset = 0;
    for (bool outside = false; !outside && offset < kHintReach; offset += kHintStepOut) {
        outside = true;
        for (const MovingDisc& d : discs) {
            const auto c = d.centre_at(q.t);
            outside = outside && std::hypot(q.x + side * offset * nx - c[0], q.y + side * offset * ny - c[1]) > d.radius_at(q.t) + kHintClearance;
        }
    }
    SideHint h;
    h.step = step;
    h.x = q.x + side * offset * nx;
    h.y = q.y + side * offset * ny;
    h.weight = kHintWeight;
    return h;
}

}  // namespace

OnlineDetour::OnlineDetour(const ReferencePath& path, double robot_radius, const DetourSpec& spec, double tolerance)
    : path_(path), tracked_(path), plan_(path.table()), robot_radius_(robot_radius), spec_(spec), tolerance_(tolerance) {}

bool OnlineDetour::changed(double t, const std::vector<ObstacleDisc>& obstacles) const {
    if (obstacles.size() != planned_for_.size()) return true;
    const double until = std::max(t, window_end_t_);
    for (std::size_t j = 0; j < obstacles.size(); ++j) {
        const ObstacleDisc &a = obstacles[j], &b = planned_for_[j];
        if (std::abs(a.radius - b.radius) > tolerance_) return true;
        for (double u : {t, until}) {  // the centres' difference is linear in time: its ends bound it
            const double dx = (a.x + a.vx * (u - t)) - (b.x + b.vx * (u - planned_at_));
            const double dy = (a.y + a.vy * (u - t)) - (b.y + b.vy * (u - planned_at_));
            if (std::hypot(dx, dy) > tolerance_) return true;
        }
    }
    return false;
}

bool OnlineDetour::update(double t, const std::vector<ObstacleDisc>& obstacles) { return update(t, obstacles, {}); }

bool OnlineDetour::update(double t, const std::vector<ObstacleDisc>& obstacles,
                          const std::vector<std::vector<std::array<double, 2>>>& futures) {
    ++stats_.checks;
    const auto start_clock = std::chrono::steady_clock::now();
    const std::vector<PathSample>& table = path_.table();
    const double dt = table[1].t - table[0].t;
    const auto m = static_cast<std::size_t>(std::llround(spec_.step / dt));
    const auto is = static_cast<std::size_t>(std::ceil(t / dt - 1e-9));
    if (is + 2 * m >= table.size()) return false;
    const std::vector<MovingDisc> discs = planner_discs(obstacles, futures, t, robot_radius_, spec_);
    const auto lead = static_cast<std::size_t>(std::llround(spec_.lead / dt)), lag = static_cast<std::size_t>(std::llround(spec_.lag / dt));
    const std::size_t scan_end = std::min(table.size() - 1, is + lead + static_cast<std::size_t>(std::llround(kLookahead / dt)));
    const Pass next = next_pass(table, discs, is, scan_end, lead + lag);
    const bool pass = next.found;
    const std::size_t first_in = next.first_in, last_in = next.last_in, deepest = next.deepest;
    const bool deviates = std::hypot(plan_[is].x - table[is].x, plan_[is].y - table[is].y) > 1e-6;
    // a pass the plan does not cover yet (a second of slack: the predicted discs' extent wanders)
    const bool uncovered = pass && last_in + lag > window_end_ + static_cast<std::size_t>(std::llround(1.0 / dt));
    if (!changed(t, obstacles) && !uncovered) return false;
    planned_for_ = obstacles;
    planned_at_ = t;
    if (!pass && !deviates && side_ == 0) return false;  // nothing ahead and on the path: nothing to plan
    if (!pass && !deviates) {  // the pass is behind: the path from here on
        std::copy(table.begin() + static_cast<std::ptrdiff_t>(is), table.end(), plan_.begin() + static_cast<std::ptrdiff_t>(is));
        tracked_ = path_.with_table(plan_);
        window_end_ = is;
        window_end_t_ = table[is].t;
        side_ = 0;
        return true;
    }
    const std::size_t a = pass && !deviates ? std::max(is, first_in > lead ? first_in - lead : 0) : is;
    const std::size_t b = std::min(table.size() - 2, pass ? last_in + lag : is + lag);
    const int n = std::max(2, static_cast<int>((b - a) / m));
    if (a + static_cast<std::size_t>(n) * m >= table.size()) return false;
    // candidates: the current plan (warm), and for a pass not planned before both sides from the path's inputs
    bool warm = false;
    for (std::size_t i = a; i < a + static_cast<std::size_t>(n) * m && !warm; ++i)
        warm = std::hypot(plan_[i].x - table[i].x, plan_[i].y - table[i].y) > 1e-6;
    const bool fresh = side_ == 0 || !warm || (pass && first_in > window_end_);
    const PlanEffort effort{40, kTolerance, 2};
    auto clearance_of = [&](const WindowPlan& w) { return plan_clearance(w, discs); };
    std::vector<WindowPlan> plans;
    if (warm) {
        std::vector<double> z;
        for (int j = 0; j < n; ++j) {
            const PathSample& q = plan_[a + static_cast<std::size_t>(j) * m + m / 2];
            z.push_back(q.v);
            z.push_back(q.omega);
        }
        plans.push_back(plan_window(table, a, n, plan_[a], discs, spec_, z, nullptr, effort));
    }
    // A pass not planned before, or a warm plan that could not leave the discs (they moved across it): both
    // sides from the path's inputs, each pulled at first toward the point beside the deepest one of the pass
    // that is outside every disc (two discs can close the gap between them: the pull goes round both).
    const bool cold = pass && (fresh || t >= sides_tried_at_ + kSideRecheck || clearance_of(plans.front()) < -kPenaltyResidual);
    if (cold) {
        sides_tried_at_ = t;
        const int step = std::clamp(static_cast<int>((deepest - a) / m), 1, n);
        const std::vector<SideHint> hints{side_hint(table[deepest], discs, 1.0, step), side_hint(table[deepest], discs, -1.0, step)};
        // the two sides at once, one a core (the vision PC's two)
        auto right = std::async(std::launch::async, [&] { return plan_window(table, a, n, plan_[a], discs, spec_, {}, &hints[1], effort); });
        plans.push_back(plan_window(table, a, n, plan_[a], discs, spec_, {}, &hints[0], effort));
        plans.push_back(right.get());
    } else if (!warm) {
        plans.push_back(plan_window(table, a, n, plan_[a], discs, spec_, {}, nullptr, effort));
    }
    std::size_t best = 0;
    for (std::size_t k = 0; k < plans.size(); ++k) {
        stats_.iterations += plans[k].iterations;
        const bool ok_k = clearance_of(plans[k]) >= -kPenaltyResidual, ok_b = clearance_of(plans[best]) >= -kPenaltyResidual;
        if ((ok_k && !ok_b) || (ok_k == ok_b && plans[k].cost < plans[best].cost)) best = k;
    }
    const WindowPlan& w = plans[best];
    std::copy(w.samples.begin(), w.samples.end(), plan_.begin() + static_cast<std::ptrdiff_t>(a));
    const std::size_t end = a + w.samples.size();
    std::copy(table.begin() + static_cast<std::ptrdiff_t>(end), table.end(), plan_.begin() + static_cast<std::ptrdiff_t>(end));
    tracked_ = path_.with_table(plan_);
    window_end_ = end;
    window_end_t_ = table[end].t;
    if (pass) {  // which side of the path the plan passes the deepest point on
        const PathSample &q = table[deepest], &p = plan_[deepest];
        const int side = (std::cos(q.theta) * (p.y - q.y) - std::sin(q.theta) * (p.x - q.x)) >= 0 ? 1 : -1;
        if (side_ != 0 && side != side_) ++stats_.side_changes;
        side_ = side;
    }
    ++stats_.replans;
    if (cold) ++stats_.cold;
    stats_.wall_ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start_clock).count());
    return true;
}

double planner_best_rms(const Scenario& s, const ReferencePath& path, const ObstacleTruth& truth, double margin) {
    DetourSpec spec = s.detour;
    spec.enabled = true;
    spec.margin = margin;
    spec.speed_max = kRodbotVMax;
    spec.omega_max = kRodbotOmegaMax;
    spec.omega_min = -kRodbotOmegaMax;
    OnlineDetour planner(path, s.robot_radius, spec);
    constexpr double kEvery = 0.5, kFuture = 40.0;  // s: the replans, and how far ahead the truth is given
    double sum2 = 0;
    long count = 0;
    for (double t0 = 0; t0 < s.duration; t0 += kEvery) {
        std::vector<ObstacleDisc> now;
        std::vector<std::vector<std::array<double, 2>>> futures;
        for (std::size_t j = 0; j < truth.size(); ++j) {
            if (!truth.present(j, t0)) continue;
            const auto a = truth.at(j, t0);
            now.push_back({a[0], a[1], truth.spec(j).radius});
            std::vector<std::array<double, 2>> future;
            for (double u = 0; u <= kFuture; u += 0.01) future.push_back(truth.at(j, t0 + u));
            futures.push_back(std::move(future));
        }
        planner.update(t0, now, futures);
        for (double t = t0; t < std::min(t0 + kEvery, s.duration) - 1e-9; t += 0.01) {
            if (t < s.transient) continue;
            const PathSample p = path.at(t), q = planner.tracked().at(t);
            sum2 += (p.x - q.x) * (p.x - q.x) + (p.y - q.y) * (p.y - q.y);
            ++count;
        }
    }
    return count > 0 ? std::sqrt(sum2 / static_cast<double>(count)) : 0.0;
}

}  // namespace rodbot
