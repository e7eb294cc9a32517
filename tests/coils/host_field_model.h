// Independent host models of a coil system's field (C++/Eigen, double), for checking the generated mapping:
// not the generator's code and not its fitted model.
//   - point dipoles: the analytic field and gradient, from the spec's numbers;
//   - measured grids, two ways, both from the raw calibration files through their own reader:
//       kFit     a least-squares fit in a Legendre basis of the same total degree as the generated model
//                (the same function space by another basis and solver: checks fit, emission and evaluation);
//       kInterp  tricubic (Lagrange, 4×4×4 stencil) interpolation of the raw data (checks the model itself).
#pragma once

#include <Eigen/Dense>
#include <array>
#include <memory>
#include <string>
#include <vector>

namespace magmpc::coils_test {

using Vec3 = Eigen::Vector3d;

class HostFieldModel {
public:
    virtual ~HostFieldModel() = default;
    /// 8 × coils: Bx, By, Bz, ∂Bx/∂x, ∂Bx/∂y, ∂Bx/∂z, ∂By/∂y, ∂By/∂z per ampere.
    virtual Eigen::MatrixXd actuation(const Vec3& p) const = 0;
    virtual int coils() const = 0;
    Vec3 offset = Vec3::Zero();

    /// Field (offset included) and gradient rows of the currents at p.
    Eigen::VectorXd rows(const Vec3& p, const Eigen::VectorXd& currents) const {
        Eigen::VectorXd out = actuation(p) * currents;
        out.head<3>() += offset;
        return out;
    }
    /// Full 3×3 gradient ∂B_i/∂p_j of the currents at p (from the model, not from the 5 rows).
    virtual Eigen::Matrix3d gradient(const Vec3& p, const Eigen::VectorXd& currents) const = 0;
};

enum class GridVariant { kFit, kInterp };

/// Reads the `coils:` section of a coil spec (yaml-cpp) and builds the host model it describes; grid files
/// are looked up in data_dir; `degree` is the generated model's (its manifest says which).
std::unique_ptr<HostFieldModel> load_host_model(const std::string& spec_path, const std::string& data_dir,
                                                GridVariant variant = GridVariant::kFit, int degree = 6);

/// The current limits of the spec (one per coil).
std::vector<double> spec_current_limits(const std::string& spec_path);

}  // namespace magmpc::coils_test
