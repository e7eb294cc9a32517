// One C++ interface over every generated coil mapping the tests link (different prefixes and precisions),
// so that each property is written once and run against all of them.
#pragma once

#include <Eigen/Dense>
#include <memory>
#include <string>
#include <vector>

namespace magmpc::field_model {

struct MapResult {
    int status;
    Eigen::VectorXd currents;
    Eigen::Vector3d field;           // reported achieved field
    Eigen::Matrix<double, 5, 1> gradient;
    double scale;
    bool saturated, null_space;
};

struct RollResult {
    int status;
    Eigen::VectorXd currents;
    Eigen::Vector3d field;
    double amplitude, amplitude_bound, frequency, phase;
    bool saturated, capped;
    int iterations;
};

class CoilMapping {
public:
    virtual ~CoilMapping() = default;
    virtual std::string name() const = 0;
    virtual bool is_float() const = 0;
    virtual int coils() const = 0;
    virtual void init() = 0;
    virtual MapResult currents(const Eigen::Vector3d& p, const Eigen::Vector3d& field, const double* gradient) = 0;
    virtual RollResult roll(const Eigen::Vector3d& p, double v, double theta) = 0;
    /// The roll in its two parts: the plan for a whole turn (status only) and one tick of it.
    virtual int roll_plan(const Eigen::Vector3d& p, double v, double theta) = 0;
    virtual RollResult roll_tick() = 0;
    virtual int actuation(const Eigen::Vector3d& p, Eigen::MatrixXd& A) = 0;
    /// The 8 field and gradient rows that `currents` make at p (offset included), from the generated _field.
    virtual int field_rows(const Eigen::Vector3d& p, const Eigen::VectorXd& currents, Eigen::VectorXd& rows) = 0;
    virtual double current_max(int e) const = 0;
    /// The calibrated workspace box [m].
    virtual void workspace_box(Eigen::Vector3d& lo, Eigen::Vector3d& hi) const = 0;
    /// The raw C call with NULL / non-finite arguments, for the bad-input tests.
    virtual int currents_raw(const double* p, const double* field, bool null_out) = 0;
};

/// The manifest path of `name` in a CMake-made list "name=path|name=path|…" ("" when absent).
inline std::string manifest_path(const std::string& list, const std::string& name) {
    const std::string all = "|" + list, key = "|" + name + "=";
    const std::size_t at = all.find(key);
    if (at == std::string::npos) return "";
    const std::size_t from = at + key.size(), to = all.find('|', from);
    return all.substr(from, to == std::string::npos ? std::string::npos : to - from);
}

/// Binds a generated mapping through its descriptor (the generated <prefix>_descriptor: sizes and entry points),
/// the same code for every mapping: bind_coils<mfg100_descriptor>().
template <class D>
class CoilBinding final : public ::magmpc::field_model::CoilMapping {
public:
    using real = typename D::real;
    std::string name() const override { return D::name; }
    bool is_float() const override { return sizeof(real) == sizeof(float); }
    int coils() const override { return D::num_coils; }
    void init() override { D::init(ws_.get()); }
    ::magmpc::field_model::MapResult currents(const Eigen::Vector3d& p, const Eigen::Vector3d& field,
                                             const double* gradient) override {
        real pr[3], fr[3], gr[5], I[D::num_coils];
        for (int i = 0; i < 3; ++i) {
            pr[i] = static_cast<real>(p(i));
            fr[i] = static_cast<real>(field(i));
        }
        for (int i = 0; i < 5; ++i) gr[i] = gradient ? static_cast<real>(gradient[i]) : real(0);
        typename D::result res;
        ::magmpc::field_model::MapResult out;
        out.status = D::currents(ws_.get(), pr, fr, gradient ? gr : nullptr, I, &res);
        out.currents.resize(D::num_coils);
        for (int e = 0; e < D::num_coils; ++e) out.currents(e) = I[e];
        for (int i = 0; i < 3; ++i) out.field(i) = res.field[i];
        for (int i = 0; i < 5; ++i) out.gradient(i) = res.gradient[i];
        out.scale = res.scale;
        out.saturated = res.saturated != 0;
        out.null_space = res.used_null_space != 0;
        return out;
    }
    ::magmpc::field_model::RollResult roll(const Eigen::Vector3d& p, double v, double theta) override {
        real pr[3] = {static_cast<real>(p(0)), static_cast<real>(p(1)), static_cast<real>(p(2))};
        real I[D::num_coils];
        typename D::roll_info info;
        const int status = D::roll(ws_.get(), pr, static_cast<real>(v), static_cast<real>(theta), I, &info);
        return roll_result(status, I, info);
    }
    int roll_plan(const Eigen::Vector3d& p, double v, double theta) override {
        real pr[3] = {static_cast<real>(p(0)), static_cast<real>(p(1)), static_cast<real>(p(2))};
        return D::roll_plan(ws_.get(), pr, static_cast<real>(v), static_cast<real>(theta), nullptr);
    }
    ::magmpc::field_model::RollResult roll_tick() override {
        real I[D::num_coils];
        typename D::roll_info info;
        const int status = D::roll_tick(ws_.get(), I, &info);
        return roll_result(status, I, info);
    }
    static ::magmpc::field_model::RollResult roll_result(int status, const real* I, const typename D::roll_info& info) {
        ::magmpc::field_model::RollResult out;
        out.status = status;
        out.currents.resize(D::num_coils);
        for (int e = 0; e < D::num_coils; ++e) out.currents(e) = I[e];
        for (int i = 0; i < 3; ++i) out.field(i) = info.field[i];
        out.amplitude = info.amplitude;
        out.amplitude_bound = info.amplitude_bound;
        out.iterations = info.iterations;
        out.frequency = info.frequency;
        out.phase = info.phase;
        out.saturated = info.saturated != 0;
        out.capped = info.frequency_capped != 0;
        return out;
    }
    void workspace_box(Eigen::Vector3d& lo, Eigen::Vector3d& hi) const override {
        real l[3], h[3];
        D::workspace_box(l, h);
        lo = Eigen::Vector3d(l[0], l[1], l[2]);
        hi = Eigen::Vector3d(h[0], h[1], h[2]);
    }
    int actuation(const Eigen::Vector3d& p, Eigen::MatrixXd& A) override {
        real pr[3] = {static_cast<real>(p(0)), static_cast<real>(p(1)), static_cast<real>(p(2))};
        real M[D::rows][D::num_coils];
        const int status = D::actuation_matrix(ws_.get(), pr, M);
        A.resize(D::rows, D::num_coils);
        for (int r = 0; r < D::rows; ++r)
            for (int e = 0; e < D::num_coils; ++e) A(r, e) = M[r][e];
        return status;
    }
    int field_rows(const Eigen::Vector3d& p, const Eigen::VectorXd& currents, Eigen::VectorXd& rows) override {
        real pr[3] = {static_cast<real>(p(0)), static_cast<real>(p(1)), static_cast<real>(p(2))};
        real I[D::num_coils], b[3], g[5];
        for (int e = 0; e < D::num_coils; ++e) I[e] = static_cast<real>(currents(e));
        const int status = D::field(ws_.get(), pr, I, b, g);
        rows.resize(8);
        for (int r = 0; r < 3; ++r) rows(r) = b[r];
        for (int r = 0; r < 5; ++r) rows(3 + r) = g[r];
        return status;
    }
    double current_max(int e) const override { return D::current_max(e); }
    int currents_raw(const double* p, const double* field, bool null_out) override {
        real pr[3], fr[3], I[D::num_coils];
        for (int i = 0; i < 3; ++i) {
            pr[i] = p ? static_cast<real>(p[i]) : real(0);
            fr[i] = field ? static_cast<real>(field[i]) : real(0);
        }
        return D::currents(ws_.get(), p ? pr : nullptr, field ? fr : nullptr, nullptr, null_out ? nullptr : I, nullptr);
    }
    typename D::workspace& workspace() { return *ws_; }

private:
    std::unique_ptr<typename D::workspace> ws_ = std::make_unique<typename D::workspace>();
};

/// The mapping of the descriptor D (a generated <prefix>_descriptor), initialised.
template <class D>
std::unique_ptr<::magmpc::field_model::CoilMapping> bind_coils() {
    auto m = std::make_unique<CoilBinding<D>>();
    m->init();
    return m;
}

}  // namespace magmpc::field_model
