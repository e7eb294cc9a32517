#include "moving_obstacles.h"

#include <algorithm>
#include <cmath>

namespace rodbot {

ObstacleTruth::ObstacleTruth(const Scenario& s, std::uint64_t seed, double duration) : obstacles_(s.obstacles) {
    std::mt19937_64 rng(seed ^ 0x6f62737461636c65ull);
    std::normal_distribution<double> gauss(0.0, 1.0);
    const auto samples = static_cast<std::size_t>(std::ceil(duration / dt_)) + 2;
    for (const Obstacle& o : obstacles_) {
        std::vector<std::array<double, 2>> w;
        if (o.walk > 0) {
            w.resize(samples);
            w[0] = {0, 0};
            const double step = o.walk * std::sqrt(dt_);
            for (std::size_t i = 1; i < samples; ++i) w[i] = {w[i - 1][0] + step * gauss(rng), w[i - 1][1] + step * gauss(rng)};
        }
        walk_.push_back(std::move(w));
    }
}

std::array<double, 2> ObstacleTruth::at(std::size_t j, double t) const {
    const Obstacle& o = obstacles_[j];
    const double since = std::max(0.0, t - o.appear_at), moved = std::min(since, o.stop_at - o.appear_at);
    std::array<double, 2> p{o.x + o.vx * moved, o.y + o.vy * moved};
    const auto& w = walk_[j];
    if (!w.empty()) {
        const double g = std::clamp(since / dt_, 0.0, static_cast<double>(w.size() - 1) - 1e-9);
        const auto i = static_cast<std::size_t>(g);
        const double f = g - static_cast<double>(i);
        for (int a = 0; a < 2; ++a) p[static_cast<std::size_t>(a)] += (1 - f) * w[i][static_cast<std::size_t>(a)] + f * w[i + 1][static_cast<std::size_t>(a)];
    }
    return p;
}

double ObstacleTruth::clearance(double t, double x, double y, double robot_radius) const {
    double best = INFINITY;
    for (std::size_t j = 0; j < obstacles_.size(); ++j)
        if (present(j, t)) {
            const auto c = at(j, t);
            best = std::min(best, std::hypot(x - c[0], y - c[1]) - obstacles_[j].radius - robot_radius);
        }
    return best;
}

bool ObstacleTruth::near(double t, double x, double y, double robot_radius) const {
    for (std::size_t j = 0; j < obstacles_.size(); ++j)
        if (present(j, t)) {
            const auto c = at(j, t);
            if (std::hypot(x - c[0], y - c[1]) < 2 * (obstacles_[j].radius + robot_radius)) return true;
        }
    return false;
}

// ---- the tracker ----

namespace {
// Before the first detections tell it, an obstacle may move at up to this speed (1 σ of the velocity's prior).
constexpr double kVelocityPrior = 0.5;  // mm/s
}  // namespace

double ObstacleTracker::variance_at(double tau) const {
    const double qp = spec_.position_walk * spec_.position_walk, qv = spec_.velocity_walk * spec_.velocity_walk;
    return P_[0][0] + 2 * tau * P_[0][1] + tau * tau * P_[1][1] + qp * tau + qv * tau * tau * tau / 3;
}

void ObstacleTracker::observe(double t, double x, double y) {
    const double r = std::max(spec_.position_noise * spec_.position_noise, 1e-12);
    if (!started_) {
        started_ = true;
        t_ = t;
        px_[0] = x, px_[1] = 0;
        py_[0] = y, py_[1] = 0;
        P_[0][0] = r, P_[0][1] = P_[1][0] = 0, P_[1][1] = kVelocityPrior * kVelocityPrior;
        return;
    }
    const double dt = std::max(0.0, t - t_);
    t_ = t;
    // predict: F = [1 dt; 0 1], Q from the two walks
    const double qp = spec_.position_walk * spec_.position_walk, qv = spec_.velocity_walk * spec_.velocity_walk;
    for (double* s : {px_, py_}) s[0] += dt * s[1];
    const double p00 = P_[0][0] + 2 * dt * P_[0][1] + dt * dt * P_[1][1] + qp * dt + qv * dt * dt * dt / 3;
    const double p01 = P_[0][1] + dt * P_[1][1] + qv * dt * dt / 2;
    const double p11 = P_[1][1] + qv * dt;
    // update with the detection (H = [1 0])
    const double sk = p00 + r, k0 = p00 / sk, k1 = p01 / sk;
    const double ex = x - px_[0], ey = y - py_[0];
    px_[0] += k0 * ex, px_[1] += k1 * ex;
    py_[0] += k0 * ey, py_[1] += k1 * ey;
    P_[0][0] = (1 - k0) * p00;
    P_[0][1] = P_[1][0] = (1 - k0) * p01;
    P_[1][1] = p11 - k1 * p01;
}

ObstaclePrediction ObstacleTracker::predict(double t, double horizon) const {
    const double tau = std::max(0.0, t - t_);
    const double s0 = std::sqrt(variance_at(tau)), s1 = std::sqrt(variance_at(tau + horizon));
    const double growth = horizon > 0 ? std::min(spec_.growth_max, spec_.sigmas * (s1 - s0) / horizon) : 0.0;
    return {px_[0] + tau * px_[1], py_[0] + tau * py_[1], px_[1], py_[1], spec_.sigmas * s0, growth};
}

// ---- the camera's view ----

ObstacleVision::ObstacleVision(const Scenario& s, std::uint64_t seed)
    : s_(s), trackers_(s.obstacles.size(), ObstacleTracker(s.tracker)), rng_(seed ^ 0x747261636b6572ull) {}

void ObstacleVision::frame(double t, const ObstacleTruth& truth) {
    std::normal_distribution<double> gauss(0.0, 1.0);
    std::uniform_real_distribution<double> uniform(0.0, 1.0);
    for (std::size_t j = 0; j < truth.size(); ++j) {
        if (!truth.spec(j).moving() || !truth.present(j, t)) continue;
        if (s_.tracker.drop_rate > 0 && uniform(rng_) < s_.tracker.drop_rate) {
            ++dropped;
            continue;
        }
        const auto c = truth.at(j, t);
        in_flight_.push_back({t, j, c[0] + s_.tracker.position_noise * gauss(rng_), c[1] + s_.tracker.position_noise * gauss(rng_)});
        ++detections;
    }
}

void ObstacleVision::deliver(double t) {
    while (!in_flight_.empty() && in_flight_.front().t + s_.vision.latency <= t + 1e-9) {
        const Detection& d = in_flight_.front();
        trackers_[d.j].observe(d.t, d.x, d.y);
        in_flight_.pop_front();
    }
}

std::vector<ObstacleDisc> ObstacleVision::known(double t, double horizon, const ObstacleTruth& truth) const {
    std::vector<ObstacleDisc> out;
    for (std::size_t j = 0; j < truth.size(); ++j) {
        const Obstacle& o = truth.spec(j);
        if (!o.moving()) {
            if (truth.present(j, t)) out.push_back({o.x, o.y, o.radius});
            continue;
        }
        if (!trackers_[j].tracking()) continue;
        const ObstaclePrediction p = trackers_[j].predict(t, horizon);
        out.push_back({p.x, p.y, o.radius + p.margin, p.vx, p.vy, p.growth});
    }
    return out;
}

}  // namespace rodbot
