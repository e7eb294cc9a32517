// Independent host models of a coil system's field (C++/Eigen, double), for checking the generated mapping:
// not the generator's code and not its fitted model.
//   - point dipoles: the analytic field and gradient, from the spec's numbers;
//   - measured grids, two ways, both from the raw calibration files through their own reader:
//       kFit     a least-squares fit in a Legendre basis of the same total degree as the generated model
//                (the same function space by another basis and solver: checks fit, emission and evaluation);
//       kInterp  tricubic (Lagrange, 4×4×4 stencil) interpolation of the raw data (checks the model itself);
//   - MPEM calibrations: the scalar potential of each source as the file states it, differentiated by the
//     computer rather than by hand — the field by the complex step, the gradient by hyper-dual numbers (both
//     exact to rounding, no step size) — with the file read by its own reader (not the board's closed-form
//     derivatives, not the generator's reader).
#pragma once

#include <Eigen/Dense>
#include <array>
#include <memory>
#include <string>
#include <vector>

namespace magmpc::field_model {

using Vec3 = Eigen::Vector3d;

class HostFieldModel {
public:
    virtual ~HostFieldModel() = default;
    /// 8 × coils: Bx, By, Bz, ∂Bx/∂x, ∂Bx/∂y, ∂Bx/∂z, ∂By/∂y, ∂By/∂z per ampere.
    virtual Eigen::MatrixXd actuation(const Vec3& p) const = 0;
    virtual int coils() const = 0;
    Vec3 offset = Vec3::Zero();

    /// Field and gradient rows with all currents zero at p (a uniform offset unless the model has its own).
    virtual Eigen::VectorXd offset_rows(const Vec3& /*p*/) const {
        Eigen::VectorXd out = Eigen::VectorXd::Zero(8);
        out.head<3>() = offset;
        return out;
    }

    /// Field (offset included) and gradient rows of the currents at p.
    Eigen::VectorXd rows(const Vec3& p, const Eigen::VectorXd& currents) const {
        return actuation(p) * currents + offset_rows(p);
    }
    /// Full 3×3 gradient ∂B_i/∂p_j of the currents at p (from the model, not from the 5 rows).
    virtual Eigen::Matrix3d gradient(const Vec3& p, const Eigen::VectorXd& currents) const = 0;
};

enum class GridVariant { kFit, kInterp };

/// Reads the `coils:` section of a coil spec (yaml-cpp) and builds the host model it describes; grid files
/// are looked up in data_dir; `degree` is the generated model's (its manifest says which); `exclude` names
/// MPEM sources ("Coil_2/Src_1") left out (the generator's dropped sources, from its manifest).
std::unique_ptr<HostFieldModel> load_host_model(const std::string& spec_path, const std::string& data_dir,
                                                GridVariant variant = GridVariant::kFit, int degree = 6,
                                                const std::vector<std::string>& exclude = {});

/// One source of an MPEM file as the host reads it.
struct HostSource {
    std::string name;  // "Coil_2/Src_1"
    int coil;          // Coil_List index among the coils; -1: the offset field
    Vec3 position, direction;
    std::vector<double> a, b;
};

/// Every source of an MPEM file (yaml-cpp, Coil_List order), and its workspace box.
std::vector<HostSource> read_mpem_sources(const std::string& path, Vec3* ws_min = nullptr, Vec3* ws_max = nullptr);

/// A source's field (3) and full gradient ∂b_i/∂x_j at p per ampere, by numerical differentiation of its potential.
void host_source_field(const HostSource& s, const Vec3& p, Vec3& b, Eigen::Matrix3d* g);

/// The current limits of the spec (one per coil).
std::vector<double> spec_current_limits(const std::string& spec_path);

}  // namespace magmpc::field_model
