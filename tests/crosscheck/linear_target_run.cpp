#include "linear_target_run.h"

#include <fmt/core.h>

#include <cmath>

#include "qemu_run.h"

namespace magmpc::crosscheck {

double target_bound_value(double v) { return std::isinf(v) ? (v > 0 ? 1e30 : -1e30) : v; }

std::vector<GeneratedResult> run_linear_on_target(const std::string& elf, const std::string& tag, int N, int NX, int NU,
                                                  const std::vector<TargetStep>& steps) {
    std::vector<char> file;
    const auto count = static_cast<std::uint32_t>(steps.size());
    // the record layout of linear_target_crosscheck.c ("LIN3": with references and the affine term)
    const std::uint32_t header[5] = {0x4c494e33u, count, static_cast<std::uint32_t>(N), static_cast<std::uint32_t>(NX),
                                     static_cast<std::uint32_t>(NU)};
    append_bytes(file, header);
    auto put = [&](double v) { append_bytes(file, static_cast<float>(target_bound_value(v))); };
    for (const auto& step : steps) {
        const LinearInstance& in = *step.instance;
        put(step.cold ? 1.0 : 0.0);
        put(in.bounds ? 1.0 : 0.0);
        put(in.u_prev ? 1.0 : 0.0);
        put(in.x_ref.empty() && in.u_ref.empty() ? 0.0 : 1.0);
        put(in.c.empty() ? 0.0 : 1.0);
        for (int i = 0; i < NU; ++i) put(in.u_prev ? (*in.u_prev)[i] : 0.0);
        for (int i = 0; i < NX; ++i) put(in.x0[i]);
        for (int k = 0; k < N; ++k)
            for (int i = 0; i < NX; ++i)
                for (int j = 0; j < NX; ++j) put(in.A[static_cast<std::size_t>(k)](i, j));
        for (int k = 0; k < N; ++k)
            for (int i = 0; i < NX; ++i)
                for (int j = 0; j < NU; ++j) put(in.B[static_cast<std::size_t>(k)](i, j));
        auto bounds = [&](const std::vector<std::vector<double>>* b, int n) {
            for (std::size_t k = 0; k < static_cast<std::size_t>(N); ++k)
                for (std::size_t i = 0; i < static_cast<std::size_t>(n); ++i) put(b ? (*b)[k][i] : 0.0);
        };
        bounds(in.bounds ? &in.bounds->u_lo : nullptr, NU);
        bounds(in.bounds ? &in.bounds->u_hi : nullptr, NU);
        bounds(in.bounds ? &in.bounds->x_lo : nullptr, NX);
        bounds(in.bounds ? &in.bounds->x_hi : nullptr, NX);
        auto vectors = [&](const std::vector<Eigen::VectorXd>& v, int stages, int n) {
            for (int k = 0; k < stages; ++k)
                for (int i = 0; i < n; ++i) put(v.empty() ? 0.0 : v[static_cast<std::size_t>(k)][i]);
        };
        vectors(in.x_ref, N + 1, NX);
        vectors(in.u_ref, N, NU);
        vectors(in.c, N, NX);
    }
    std::vector<char> out;
    if (!run_qemu(elf, tag, file, out)) return {};
    std::vector<GeneratedResult> results;
    std::size_t pos = 0;
    for (std::uint32_t n = 0; n < count; ++n) {
        GeneratedResult g;
        std::vector<float> u(static_cast<std::size_t>(N * NU)), input(static_cast<std::size_t>(NU));
        std::int32_t ints[4];
        bool ok = true;
        for (float& v : u) ok = ok && read_bytes(out, pos, v);
        for (float& v : input) ok = ok && read_bytes(out, pos, v);
        ok = ok && read_bytes(out, pos, ints) && read_bytes(out, pos, g.instructions);
        if (!ok) break;
        g.rc = ints[0];
        g.status = ints[1];
        g.iterations = ints[2];
        g.polished = ints[3];
        g.U = Eigen::Map<const Eigen::VectorXf>(u.data(), N * NU).cast<double>();
        g.input.assign(input.begin(), input.end());
        g.detail = fmt::format("target polished {}", g.polished);
        results.push_back(g);
    }
    return results;
}

}  // namespace magmpc::crosscheck
