#include "reference_path.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace rodbot {

namespace {

struct Point {
    double x, y, dx, dy, ddx, ddy;  // position and derivatives with respect to the parameter φ
};

Point curve(const PathSpec& s, double phi) {
    if (s.type == "circle") {
        const double r = s.radius;
        // counter-clockwise from the bottom: p = c + r (sin φ, −cos φ), heading φ
        return {s.center[0] + r * std::sin(phi), s.center[1] - r * std::cos(phi), r * std::cos(phi), r * std::sin(phi),
                -r * std::sin(phi), r * std::cos(phi)};
    }
    const double c = std::cos(phi), sn = std::sin(phi);
    const double r = s.b + s.a * c, dr = -s.a * sn, ddr = -s.a * c;
    // (x, y) = r (cos φ, sin φ), shifted by a/2 along x so that the loop sits about `center`
    return {s.center[0] + r * c - 0.5 * s.a, s.center[1] + r * sn, dr * c - r * sn, dr * sn + r * c,
            ddr * c - 2 * dr * sn - r * c, ddr * sn + 2 * dr * c - r * sn};
}

double curvature(const Point& p) {
    const double speed2 = p.dx * p.dx + p.dy * p.dy;
    return (p.dx * p.ddy - p.dy * p.ddx) / std::pow(speed2, 1.5);
}

/// Speed along the path at φ: nominal, slowed where the curvature would ask for too much turning rate.
double speed_at(const PathSpec& s, double phi) {
    const double k = std::abs(curvature(curve(s, phi)));
    const double limit = k > 0 ? s.omega_fraction * s.omega_max / k : s.speed;
    return std::min(s.speed, limit);
}

/// dφ/dt at φ.
double phi_rate(const PathSpec& s, double phi) {
    const Point p = curve(s, phi);
    return speed_at(s, phi) / std::hypot(p.dx, p.dy);
}

}  // namespace

ReferencePath::ReferencePath(const PathSpec& spec, double duration) {
    if (spec.type != "limacon" && spec.type != "circle") throw std::invalid_argument("unknown path type " + spec.type);
    double phi = 0.0;
    double theta_prev = 0;
    bool first = true;
    const int steps = static_cast<int>(std::ceil(duration / dt_)) + 1;
    for (int i = 0; i < steps; ++i) {
        const Point p = curve(spec, phi);
        double theta = std::atan2(p.dy, p.dx);
        if (!first) theta = theta_prev + std::remainder(theta - theta_prev, 2 * M_PI);
        first = false;
        theta_prev = theta;
        const double v = speed_at(spec, phi);
        table_.push_back({i * dt_, p.x, p.y, theta, v, v * curvature(p)});
        // RK4 on dφ/dt
        const double k1 = phi_rate(spec, phi), k2 = phi_rate(spec, phi + 0.5 * dt_ * k1),
                     k3 = phi_rate(spec, phi + 0.5 * dt_ * k2), k4 = phi_rate(spec, phi + dt_ * k3);
        phi += dt_ / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
        if (lap_time_ == 0 && phi >= 2 * M_PI) lap_time_ = (i + 1) * dt_;
    }
    for (int i = 0; i < 20000; ++i) {
        const Point p = curve(spec, 2 * M_PI * i / 20000.0);
        lap_.push_back({p.x, p.y});
    }
}

PathSample ReferencePath::at(double t) const {
    const double f = std::clamp(t / dt_, 0.0, static_cast<double>(table_.size() - 1));
    const auto i = static_cast<std::size_t>(std::floor(f));
    if (i + 1 >= table_.size()) return table_.back();
    const double w = f - static_cast<double>(i);
    const PathSample& a = table_[i];
    const PathSample& b = table_[i + 1];
    return {t, a.x + w * (b.x - a.x), a.y + w * (b.y - a.y), a.theta + w * (b.theta - a.theta), a.v + w * (b.v - a.v),
            a.omega + w * (b.omega - a.omega)};
}

double ReferencePath::distance_to_path(double x, double y) const {
    double best = INFINITY;
    for (std::size_t i = 0; i < lap_.size(); ++i) {
        const auto& p = lap_[i];
        const auto& q = lap_[(i + 1) % lap_.size()];
        const double ex = q.first - p.first, ey = q.second - p.second;
        const double len2 = ex * ex + ey * ey;
        const double u = len2 > 0 ? std::clamp(((x - p.first) * ex + (y - p.second) * ey) / len2, 0.0, 1.0) : 0.0;
        best = std::min(best, std::hypot(x - p.first - u * ex, y - p.second - u * ey));
    }
    return best;
}

}  // namespace rodbot
