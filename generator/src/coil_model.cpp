#include "coil_model.h"

#include <cmath>

namespace magmpc::gen {

namespace {

void dipole_column(const Dipole& d, const std::array<double, 3>& p, Eigen::Ref<Eigen::VectorXd> col) {
    const Eigen::Vector3d r = Eigen::Vector3d(p[0], p[1], p[2]) - Eigen::Vector3d(d.position[0], d.position[1], d.position[2]);
    const Eigen::Vector3d m(d.moment[0], d.moment[1], d.moment[2]);
    const double n = r.norm();
    const Eigen::Vector3d u = r / n;
    const double mu = m.dot(u);
    const Eigen::Vector3d b = (3 * mu * u - m) / (n * n * n);
    Eigen::Matrix3d g;
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j)
            g(i, j) = 3 / std::pow(n, 4) * (mu * ((i == j ? 1.0 : 0.0) - 5 * u(i) * u(j)) + m(i) * u(j) + m(j) * u(i));
    col << b, g(0, 0), g(0, 1), g(0, 2), g(1, 1), g(1, 2);
}

void grid_column(const FieldFit& fit, int coil, const std::array<double, 3>& p, Eigen::Ref<Eigen::VectorXd> col) {
    std::array<double, 3> b{};
    std::array<std::array<double, 3>, 3> jac{};
    evaluate_fit(fit, coil, p, b, &jac);
    col << b[0], b[1], b[2], jac[0][0], jac[0][1], jac[0][2], jac[1][1], jac[1][2];
}

void multipole_column(const MpemCalibration& cal, int coil, const std::array<double, 3>& p, Eigen::Ref<Eigen::VectorXd> col) {
    col.setZero();
    for (const auto& s : cal.sources) {
        if (s.coil != coil) continue;
        std::array<double, 3> b{};
        std::array<std::array<double, 3>, 3> g{};
        multipole_field(s, p, b, g);
        col += (Eigen::VectorXd(8) << b[0], b[1], b[2], g[0][0], g[0][1], g[0][2], g[1][1], g[1][2]).finished();
    }
}

}  // namespace

Eigen::MatrixXd actuation_matrix(const CoilSpec& c, const std::array<double, 3>& p) {
    Eigen::MatrixXd A(8, c.count);
    for (int e = 0; e < c.count; ++e) {
        if (c.model == FieldModel::kDipole) dipole_column(c.dipoles[static_cast<std::size_t>(e)], p, A.col(e));
        else if (c.model == FieldModel::kMultipole) multipole_column(c.mpem, e, p, A.col(e));
        else grid_column(c.fit, e, p, A.col(e));
    }
    return A;
}

int mapping_rows(const CoilSpec& c) { return c.mode == MappingMode::kField ? 3 : 8; }

std::array<double, 8> row_weights(const CoilSpec& c) {
    std::array<double, 3> centre{};
    for (std::size_t a = 0; a < 3; ++a) centre[a] = 0.5 * (c.ws_min[a] + c.ws_max[a]);
    const Eigen::MatrixXd A = actuation_matrix(c, centre);
    const double field_rms = std::sqrt(A.topRows(3).squaredNorm() / static_cast<double>(3 * c.count));
    const double gradient_rms = std::sqrt(A.bottomRows(5).squaredNorm() / static_cast<double>(5 * c.count));
    std::array<double, 8> w{};
    for (std::size_t r = 0; r < 8; ++r) w[r] = r < 3 ? c.field_weight / field_rms : c.gradient_weight / gradient_rms;
    return w;
}

Conditioning conditioning(const CoilSpec& c) {
    const auto w = row_weights(c);
    const int rows = mapping_rows(c);
    Conditioning out{0, 0, {0, 0, 0}};
    for (int ix = 0; ix < 3; ++ix)
        for (int iy = 0; iy < 3; ++iy)
            for (int iz = 0; iz < 3; ++iz) {
                const int idx[3] = {ix, iy, iz};
                std::array<double, 3> p{};
                for (std::size_t a = 0; a < 3; ++a) p[a] = c.ws_min[a] + 0.5 * idx[a] * (c.ws_max[a] - c.ws_min[a]);
                Eigen::MatrixXd M = actuation_matrix(c, p).topRows(rows);
                for (int r = 0; r < rows; ++r) M.row(r) *= w[static_cast<std::size_t>(r)];
                const Eigen::JacobiSVD<Eigen::MatrixXd> svd(M);
                const auto& sv = svd.singularValues();
                const double cond = sv(sv.size() - 1) > 0 ? sv(0) / sv(sv.size() - 1) : INFINITY;
                if (ix == 1 && iy == 1 && iz == 1) out.centre = cond;
                if (cond > out.worst) {
                    out.worst = cond;
                    out.worst_at = p;
                }
            }
    return out;
}

}  // namespace magmpc::gen
