#include "host_field_model.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <complex>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace magmpc::field_model {

namespace {

class DipoleModel : public HostFieldModel {
public:
    std::vector<Vec3> position, moment;

    int coils() const override { return static_cast<int>(position.size()); }

    /// B = 3 r (m·r)/|r|⁵ − m/|r|³ and its Jacobian, written out from the potential of a dipole.
    Eigen::Matrix3d jacobian(int e, const Vec3& p, Vec3* field) const {
        const Vec3 r = p - position[static_cast<std::size_t>(e)];
        const Vec3& m = moment[static_cast<std::size_t>(e)];
        const double r2 = r.squaredNorm(), r1 = std::sqrt(r2), r5 = r2 * r2 * r1, r7 = r5 * r2;
        const double mr = m.dot(r);
        if (field) *field = 3 * r * mr / r5 - m / (r2 * r1);
        Eigen::Matrix3d J = 3 * (r * m.transpose() + m * r.transpose() + mr * Eigen::Matrix3d::Identity()) / r5 -
                            15 * mr * r * r.transpose() / r7;
        return J;
    }

    Eigen::MatrixXd actuation(const Vec3& p) const override {
        Eigen::MatrixXd A(8, coils());
        for (int e = 0; e < coils(); ++e) {
            Vec3 b;
            const Eigen::Matrix3d J = jacobian(e, p, &b);
            A.col(e) << b, J(0, 0), J(0, 1), J(0, 2), J(1, 1), J(1, 2);
        }
        return A;
    }

    Eigen::Matrix3d gradient(const Vec3& p, const Eigen::VectorXd& I) const override {
        Eigen::Matrix3d G = Eigen::Matrix3d::Zero();
        for (int e = 0; e < coils(); ++e) G += I(e) * jacobian(e, p, nullptr);
        return G;
    }
};

/// One coil's raw map on its regular grid.
struct RawGrid {
    int n[3];
    double lo[3], hi[3];
    std::vector<Vec3> b;  // (ix, iy, iz) at (ix*ny + iy)*nz + iz
    const Vec3& at(int ix, int iy, int iz) const { return b[static_cast<std::size_t>((ix * n[1] + iy) * n[2] + iz)]; }
};

RawGrid read_raw(const std::string& path) {
    std::ifstream in(path);
    if (!in) throw std::runtime_error("cannot open " + path);
    RawGrid g{};
    long count = 0;
    in >> count >> g.n[0] >> g.n[1] >> g.n[2];
    for (int a = 0; a < 3; ++a) in >> g.lo[a] >> g.hi[a];
    g.b.assign(static_cast<std::size_t>(count), Vec3::Zero());
    for (long i = 0; i < count; ++i) {
        double x[3], f[3];
        in >> x[0] >> x[1] >> x[2] >> f[0] >> f[1] >> f[2];
        int idx[3];
        for (int a = 0; a < 3; ++a) idx[a] = static_cast<int>(std::lround((x[a] - g.lo[a]) / (g.hi[a] - g.lo[a]) * (g.n[a] - 1)));
        g.b[static_cast<std::size_t>((idx[0] * g.n[1] + idx[1]) * g.n[2] + idx[2])] = Vec3(f[0], f[1], f[2]);
    }
    if (!in) throw std::runtime_error("truncated " + path);
    return g;
}

/// Cubic Lagrange weights on the nodes −1, 0, 1, 2 at local coordinate u, and their derivatives.
void lagrange(double u, double w[4], double dw[4]) {
    w[0] = -u * (u - 1) * (u - 2) / 6;
    w[1] = (u + 1) * (u - 1) * (u - 2) / 2;
    w[2] = -(u + 1) * u * (u - 2) / 2;
    w[3] = (u + 1) * u * (u - 1) / 6;
    dw[0] = -(3 * u * u - 6 * u + 2) / 6;
    dw[1] = (3 * u * u - 4 * u - 1) / 2;
    dw[2] = -(3 * u * u - 2 * u - 2) / 2;
    dw[3] = (3 * u * u - 1) / 6;
}

class GridModel : public HostFieldModel {
public:
    std::vector<RawGrid> grids;
    int coils() const override { return static_cast<int>(grids.size()); }

    /// Interpolated field of coil e at p and its Jacobian.
    Eigen::Matrix3d interpolate(int e, const Vec3& p, Vec3& field) const {
        const RawGrid& g = grids[static_cast<std::size_t>(e)];
        int base[3];
        double w[3][4], dw[3][4], pitch[3];
        for (int a = 0; a < 3; ++a) {
            pitch[a] = (g.hi[a] - g.lo[a]) / (g.n[a] - 1);
            const double t = (p(a) - g.lo[a]) / pitch[a];
            base[a] = std::clamp(static_cast<int>(std::floor(t)), 1, g.n[a] - 3);
            lagrange(t - base[a], w[a], dw[a]);
        }
        field.setZero();
        Eigen::Matrix3d J = Eigen::Matrix3d::Zero();
        for (int i = 0; i < 4; ++i)
            for (int j = 0; j < 4; ++j)
                for (int k = 0; k < 4; ++k) {
                    const Vec3& f = g.at(base[0] - 1 + i, base[1] - 1 + j, base[2] - 1 + k);
                    field += w[0][i] * w[1][j] * w[2][k] * f;
                    J.col(0) += dw[0][i] * w[1][j] * w[2][k] / pitch[0] * f;
                    J.col(1) += w[0][i] * dw[1][j] * w[2][k] / pitch[1] * f;
                    J.col(2) += w[0][i] * w[1][j] * dw[2][k] / pitch[2] * f;
                }
        return J;
    }

    Eigen::MatrixXd actuation(const Vec3& p) const override {
        Eigen::MatrixXd A(8, coils());
        for (int e = 0; e < coils(); ++e) {
            Vec3 b;
            const Eigen::Matrix3d J = interpolate(e, p, b);
            A.col(e) << b, J(0, 0), J(0, 1), J(0, 2), J(1, 1), J(1, 2);
        }
        return A;
    }

    Eigen::Matrix3d gradient(const Vec3& p, const Eigen::VectorXd& I) const override {
        Eigen::Matrix3d G = Eigen::Matrix3d::Zero();
        for (int e = 0; e < coils(); ++e) {
            Vec3 b;
            G += I(e) * interpolate(e, p, b);
        }
        return G;
    }
};

/// Legendre polynomials P_0..P_D at x and their derivatives (three-term recurrences).
void legendre(double x, int degree, std::vector<double>& P, std::vector<double>& dP) {
    P.assign(static_cast<std::size_t>(degree + 1), 0.0);
    dP.assign(static_cast<std::size_t>(degree + 1), 0.0);
    P[0] = 1;
    if (degree >= 1) {
        P[1] = x;
        dP[1] = 1;
    }
    for (int n = 1; n < degree; ++n) {
        const auto k = static_cast<std::size_t>(n);
        P[k + 1] = ((2 * n + 1) * x * P[k] - n * P[k - 1]) / (n + 1);
        dP[k + 1] = dP[k - 1] + (2 * n + 1) * P[k];
    }
}

/// Least-squares fit of the raw maps in a Legendre basis of total degree ≤ D: the same function space as the
/// generator's monomial model, reached by a different basis, reader and solver.
class GridFitModel : public HostFieldModel {
public:
    GridFitModel(std::vector<RawGrid> grids, int degree) : grids_(std::move(grids)), degree_(degree) {
        const RawGrid& g = grids_.front();
        for (int a = 0; a < 3; ++a) {
            centre_[a] = 0.5 * (g.lo[a] + g.hi[a]);
            half_[a] = 0.5 * (g.hi[a] - g.lo[a]);
        }
        for (int i = 0; i <= degree_; ++i)
            for (int j = 0; j <= degree_ - i; ++j)
                for (int k = 0; k <= degree_ - i - j; ++k) powers_.push_back({i, j, k});
        const long points = static_cast<long>(g.n[0]) * g.n[1] * g.n[2];
        Eigen::MatrixXd V(points, static_cast<Eigen::Index>(powers_.size()));
        std::vector<Vec3> where;
        for (int ix = 0; ix < g.n[0]; ++ix)
            for (int iy = 0; iy < g.n[1]; ++iy)
                for (int iz = 0; iz < g.n[2]; ++iz) {
                    const int idx[3] = {ix, iy, iz};
                    Vec3 p;
                    for (int a = 0; a < 3; ++a) p(a) = g.lo[a] + (g.hi[a] - g.lo[a]) * idx[a] / (g.n[a] - 1);
                    V.row(static_cast<Eigen::Index>(where.size())) = basis(p).row(0);
                    where.push_back(p);
                }
        const Eigen::HouseholderQR<Eigen::MatrixXd> qr(V);
        for (const RawGrid& coil : grids_) {
            Eigen::MatrixXd rhs(points, 3);
            for (int ix = 0, r = 0; ix < g.n[0]; ++ix)
                for (int iy = 0; iy < g.n[1]; ++iy)
                    for (int iz = 0; iz < g.n[2]; ++iz, ++r) rhs.row(r) = coil.at(ix, iy, iz).transpose();
            coef_.push_back(qr.solve(rhs));  // terms × 3
        }
    }
    int coils() const override { return static_cast<int>(grids_.size()); }

    /// Row 0: the basis at p; rows 1..3: its derivatives along x, y, z.
    Eigen::MatrixXd basis(const Vec3& p) const {
        std::vector<double> P[3], dP[3];
        for (int a = 0; a < 3; ++a) legendre((p(a) - centre_[a]) / half_[a], degree_, P[a], dP[a]);
        Eigen::MatrixXd out(4, static_cast<Eigen::Index>(powers_.size()));
        for (std::size_t t = 0; t < powers_.size(); ++t) {
            const auto i = static_cast<std::size_t>(powers_[t][0]), j = static_cast<std::size_t>(powers_[t][1]),
                       k = static_cast<std::size_t>(powers_[t][2]);
            const auto c = static_cast<Eigen::Index>(t);
            out(0, c) = P[0][i] * P[1][j] * P[2][k];
            out(1, c) = dP[0][i] * P[1][j] * P[2][k] / half_[0];
            out(2, c) = P[0][i] * dP[1][j] * P[2][k] / half_[1];
            out(3, c) = P[0][i] * P[1][j] * dP[2][k] / half_[2];
        }
        return out;
    }

    Eigen::MatrixXd actuation(const Vec3& p) const override {
        const Eigen::MatrixXd b = basis(p);
        Eigen::MatrixXd A(8, coils());
        for (int e = 0; e < coils(); ++e) {
            const Eigen::MatrixXd v = b * coef_[static_cast<std::size_t>(e)];  // (value, d/dx, d/dy, d/dz) × component
            A.col(e) << v(0, 0), v(0, 1), v(0, 2), v(1, 0), v(2, 0), v(3, 0), v(2, 1), v(3, 1);
        }
        return A;
    }

    Eigen::Matrix3d gradient(const Vec3& p, const Eigen::VectorXd& I) const override {
        const Eigen::MatrixXd b = basis(p);
        Eigen::Matrix3d G = Eigen::Matrix3d::Zero();
        for (int e = 0; e < coils(); ++e) G += I(e) * (b.bottomRows(3) * coef_[static_cast<std::size_t>(e)]).transpose();
        return G;
    }

private:
    std::vector<RawGrid> grids_;
    int degree_;
    double centre_[3], half_[3];
    std::vector<std::array<int, 3>> powers_;
    std::vector<Eigen::MatrixXd> coef_;
};

Vec3 vec3(const YAML::Node& n) { return Vec3(n[0].as<double>(), n[1].as<double>(), n[2].as<double>()); }

using Complex = std::complex<double>;

/// Hyper-dual numbers a + b ε₁ + c ε₂ + d ε₁ε₂ (ε₁² = ε₂² = 0): evaluating ψ at p + ε₁ e_i + ε₂ e_j gives
/// ∂²ψ/∂x_i∂x_j in d, exactly to rounding (forward-mode second derivatives, no step size).
struct HyperDual {
    double a = 0, b = 0, c = 0, d = 0;
    HyperDual() = default;
    HyperDual(double v) : a(v) {}  // NOLINT: a constant
    HyperDual(double a_, double b_, double c_, double d_) : a(a_), b(b_), c(c_), d(d_) {}
    /// g applied with its first two derivatives at a.
    HyperDual apply(double g, double g1, double g2) const { return {g, g1 * b, g1 * c, g1 * d + g2 * b * c}; }
};
HyperDual operator+(const HyperDual& x, const HyperDual& y) { return {x.a + y.a, x.b + y.b, x.c + y.c, x.d + y.d}; }
HyperDual operator-(const HyperDual& x, const HyperDual& y) { return {x.a - y.a, x.b - y.b, x.c - y.c, x.d - y.d}; }
HyperDual operator*(const HyperDual& x, const HyperDual& y) {
    return {x.a * y.a, x.a * y.b + x.b * y.a, x.a * y.c + x.c * y.a, x.a * y.d + x.b * y.c + x.c * y.b + x.d * y.a};
}
HyperDual operator/(const HyperDual& x, const HyperDual& y) {
    const double inv = 1.0 / y.a;
    return x * y.apply(inv, -inv * inv, 2 * inv * inv * inv);
}
HyperDual& operator+=(HyperDual& x, const HyperDual& y) { return x = x + y; }
HyperDual& operator*=(HyperDual& x, const HyperDual& y) { return x = x * y; }
HyperDual sqrt(const HyperDual& x) {
    const double r = std::sqrt(x.a);
    return x.apply(r, 0.5 / r, -0.25 / (r * x.a));
}

/// ψ at a complex or hyper-dual point: Σ_n (A_n rⁿ + B_n r^-(n+1)) P_n(cos γ), r = √(ρ·ρ) (continued without
/// a conjugate), cos γ = d·ρ / r; P_n by Bonnet's recurrence.
template <class T>
T potential(const HostSource& s, const std::array<T, 3>& p) {
    using std::sqrt;
    std::array<T, 3> rho;
    T r2 = 0.0, t = 0.0;
    for (std::size_t i = 0; i < 3; ++i) {
        rho[i] = p[i] - T(s.position(static_cast<int>(i)));
        r2 += rho[i] * rho[i];
        t += T(s.direction(static_cast<int>(i))) * rho[i];
    }
    const T r = sqrt(r2), c = t / r, inv_r = T(1.0) / r;
    T prev = 1.0, cur = c, psi = 0.0, r_n = 1.0, r_inv_n = inv_r;
    const std::size_t order = std::max(s.a.size(), s.b.size());
    for (std::size_t n = 1; n <= order; ++n) {
        const double coef_a = n <= s.a.size() ? s.a[n - 1] : 0.0, coef_b = n <= s.b.size() ? s.b[n - 1] : 0.0;
        r_n *= r;          // rⁿ
        r_inv_n *= inv_r;  // r^-(n+1)
        psi += (T(coef_a) * r_n + T(coef_b) * r_inv_n) * cur;
        const T next = (T(static_cast<double>(2 * n + 1)) * c * cur - T(static_cast<double>(n)) * prev) / T(static_cast<double>(n + 1));
        prev = cur;
        cur = next;
    }
    return psi;
}

/// ∂ψ/∂x_i at the real point q by the complex step (no subtraction, so exact to rounding).
double potential_derivative(const HostSource& s, const Vec3& q, int i) {
    const double h = 1e-30;
    std::array<Complex, 3> z = {Complex(q(0)), Complex(q(1)), Complex(q(2))};
    z[static_cast<std::size_t>(i)] += Complex(0.0, h);
    return potential(s, z).imag() / h;
}

/// ∂²ψ/∂x_i∂x_j at q with hyper-dual numbers.
double potential_second_derivative(const HostSource& s, const Vec3& q, int i, int j) {
    std::array<HyperDual, 3> z = {HyperDual(q(0)), HyperDual(q(1)), HyperDual(q(2))};
    z[static_cast<std::size_t>(i)].b = 1;
    z[static_cast<std::size_t>(j)].c = 1;
    return potential(s, z).d;
}

class MpemModel : public HostFieldModel {
public:
    std::vector<HostSource> sources;
    int count = 0;

    int coils() const override { return count; }

    Eigen::MatrixXd actuation(const Vec3& p) const override {
        Eigen::MatrixXd A = Eigen::MatrixXd::Zero(8, count);
        for (const auto& s : sources)
            if (s.coil >= 0) A.col(s.coil) += rows_of(s, p);
        return A;
    }
    Eigen::VectorXd offset_rows(const Vec3& p) const override {
        Eigen::VectorXd out = HostFieldModel::offset_rows(p);
        for (const auto& s : sources)
            if (s.coil < 0) out += rows_of(s, p);
        return out;
    }
    Eigen::Matrix3d gradient(const Vec3& p, const Eigen::VectorXd& currents) const override {
        Eigen::Matrix3d G = Eigen::Matrix3d::Zero();
        for (const auto& s : sources) {
            if (s.coil < 0) continue;
            Vec3 b;
            Eigen::Matrix3d g;
            host_source_field(s, p, b, &g);
            G += currents(s.coil) * g;
        }
        return G;
    }

private:
    static Eigen::VectorXd rows_of(const HostSource& s, const Vec3& p) {
        Vec3 b;
        Eigen::Matrix3d g;
        host_source_field(s, p, b, &g);
        Eigen::VectorXd out(8);
        out << b, g(0, 0), g(0, 1), g(0, 2), g(1, 1), g(1, 2);
        return out;
    }
};

}  // namespace

std::vector<HostSource> read_mpem_sources(const std::string& path, Vec3* ws_min, Vec3* ws_max) {
    const YAML::Node root = YAML::LoadFile(path);
    if (ws_min && ws_max) {
        const YAML::Node w = root["Workspace_Dimensions"];
        for (int a = 0; a < 3; ++a) {
            (*ws_min)(a) = w[static_cast<std::size_t>(a)][0].as<double>();
            (*ws_max)(a) = w[static_cast<std::size_t>(a)][1].as<double>();
        }
    }
    std::vector<HostSource> out;
    int coil = 0;
    for (const auto& entry : root["Coil_List"]) {
        const std::string name = entry.as<std::string>();
        const bool offset = name.find("Offset") != std::string::npos;
        const YAML::Node c = root[name];
        for (const auto& src : c["Source_List"]) {
            const YAML::Node n = c[src.as<std::string>()];
            HostSource s;
            s.name = name + "/" + src.as<std::string>();
            s.coil = offset ? -1 : coil;
            s.position = vec3(n["Source_Position"]);
            s.direction = vec3(n["Source_Direction"]).normalized();
            if (n["A_Coeff"] && !n["A_Coeff"].IsNull()) s.a = n["A_Coeff"].as<std::vector<double>>();
            if (n["B_Coeff"] && !n["B_Coeff"].IsNull()) s.b = n["B_Coeff"].as<std::vector<double>>();
            out.push_back(std::move(s));
        }
        if (!offset) ++coil;
    }
    return out;
}

void host_source_field(const HostSource& s, const Vec3& p, Vec3& b, Eigen::Matrix3d* g) {
    for (int i = 0; i < 3; ++i) b(i) = -potential_derivative(s, p, i);
    if (!g) return;
    // ∂b_i/∂x_j = −∂²ψ/∂x_i∂x_j, every entry evaluated (symmetric by construction; the trace, i.e. that the
    // file's potential is harmonic as the host evaluates it, is the check)
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) (*g)(i, j) = -potential_second_derivative(s, p, i, j);
}


std::unique_ptr<HostFieldModel> load_host_model(const std::string& spec_path, const std::string& data_dir,
                                                GridVariant variant, int degree, const std::vector<std::string>& exclude) {
    const YAML::Node coils = YAML::LoadFile(spec_path)["coils"];
    const YAML::Node model = coils["model"];
    std::unique_ptr<HostFieldModel> out;
    if (model["type"].as<std::string>() == "dipole") {
        auto d = std::make_unique<DipoleModel>();
        for (const auto& node : model["dipoles"]) {
            d->position.push_back(vec3(node["position"]));
            d->moment.push_back(vec3(node["moment"]));
        }
        out = std::move(d);
    } else if (model["type"].as<std::string>() == "mpem") {
        auto m = std::make_unique<MpemModel>();
        m->count = coils["count"].as<int>();
        for (auto& src : read_mpem_sources(data_dir + "/" + model["file"].as<std::string>()))
            if (std::find(exclude.begin(), exclude.end(), src.name) == exclude.end()) m->sources.push_back(std::move(src));
        out = std::move(m);
    } else {
        std::vector<RawGrid> grids;
        for (const auto& f : model["files"]) grids.push_back(read_raw(data_dir + "/" + f.as<std::string>()));
        if (variant == GridVariant::kFit) {
            out = std::make_unique<GridFitModel>(std::move(grids), degree);
        } else {
            auto g = std::make_unique<GridModel>();
            g->grids = std::move(grids);
            out = std::move(g);
        }
    }
    if (coils["offset_field"]) out->offset = vec3(coils["offset_field"]);
    return out;
}

std::vector<double> spec_current_limits(const std::string& spec_path) {
    const YAML::Node coils = YAML::LoadFile(spec_path)["coils"];
    const int count = coils["count"].as<int>();
    const YAML::Node lim = coils["current_limit"];
    if (lim.IsSequence()) return lim.as<std::vector<double>>();
    return std::vector<double>(static_cast<std::size_t>(count), lim.as<double>());
}

}  // namespace magmpc::field_model
