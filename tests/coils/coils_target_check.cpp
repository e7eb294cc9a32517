// The float32 MFG-100 mapping on the Cortex-M4F (QEMU): runs the ELF of tests/target/coils_bench.c, reads
// the currents it wrote for the fixed workload (tests/target/coils_sequence.h) and checks them two ways:
//   - against the same generated code built for the host: the same status for every record (no allowance)
//     and the currents within float32 rounding of the target's arithmetic;
//   - against the independent host field model (host_field_model.h: its own reader of the raw maps, its own
//     fit): the field and gradient the target's currents make — the requested field (OK), a scaled request in
//     its direction (SATURATED), zero gradient (the spec's field_zero_gradient mode), and for the roll ticks a
//     field in the rolling plane of the heading.
//   coils_target_check ELF SPEC DATA_DIR MANIFEST [--workdir DIR]
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

extern "C" {
#include "coils_sequence.h"
}
#include "host_field_model.h"
#include "mfg100.h"

namespace {

struct Record {
    float currents[MFG100_NUM_COILS];
    int32_t status;
    uint32_t instructions;
};

}  // namespace

int main(int argc, char** argv) {
    if (argc < 5) {
        std::fprintf(stderr, "usage: coils_target_check ELF SPEC DATA_DIR MANIFEST [--workdir DIR]\n");
        return 2;
    }
    const std::string elf = std::filesystem::absolute(argv[1]).string();
    std::string dir = std::filesystem::temp_directory_path() / "magmpc_coils_qemu";
    if (argc >= 7 && std::string(argv[5]) == "--workdir") dir = argv[6];
    std::ifstream manifest_in(argv[4]);
    const int degree = nlohmann::json::parse(manifest_in).at("field_model").at("degree").get<int>();
    const auto model = magmpc::field_model::load_host_model(argv[2], argv[3], magmpc::field_model::GridVariant::kFit, degree);
    std::filesystem::create_directories(dir);
    std::filesystem::remove(dir + "/coils_results.bin");
    const std::string cmd = "cd '" + dir + "' && timeout 300 qemu-system-arm -M netduinoplus2 -nographic -monitor none -serial none "
                            "-semihosting-config enable=on,target=native -icount shift=0,align=off,sleep=off -kernel '" + elf + "'";
    const int rc = std::system(cmd.c_str());
    if (rc != 0) {
        std::fprintf(stderr, "coils_target_check: QEMU run failed (status %d): %s\n", rc, cmd.c_str());
        return 1;
    }
    std::ifstream in(dir + "/coils_results.bin", std::ios::binary);
    uint32_t magic = 0;
    in.read(reinterpret_cast<char*>(&magic), sizeof magic);
    if (magic != COILS_SEQ_MAGIC) {
        std::fprintf(stderr, "coils_target_check: no results from the target\n");
        return 1;
    }
    static mfg100_workspace ws;
    mfg100_init(&ws);
    uint32_t rng = 12345u;
    int compared = 0, status_mismatch = 0, worst_index = -1, saturated = 0, ok_records = 0;
    double worst = 0, field_ok = 0, field_sat = 0, sat_scale_over = 0, gradient = 0, off_plane = 0;
    constexpr double kFieldScale = 0.02, kGradientScale = 1.0;  // T, T/m: the workload's largest request, 1 T/m
    for (int k = 0; k < COILS_SEQ_ROLL_TICKS + COILS_SEQ_MAP_CALLS; ++k) {
        Record r{};
        in.read(reinterpret_cast<char*>(&r), sizeof r);
        if (!in) {
            std::fprintf(stderr, "coils_target_check: results end at record %d\n", k);
            return 1;
        }
        float I[MFG100_NUM_COILS];
        int status;
        Eigen::Vector3d p, requested = Eigen::Vector3d::Zero();
        double theta = 0;
        if (k < COILS_SEQ_ROLL_TICKS) {
            const coils_roll_input x = coils_seq_roll(k);
            status = mfg100_roll(&ws, x.position, x.v, x.theta, I, nullptr);
            p = {x.position[0], x.position[1], x.position[2]};
            theta = x.theta;
        } else {
            const coils_map_input x = coils_seq_map(&rng);
            status = mfg100_currents(&ws, x.position, x.field, nullptr, I, nullptr);
            p = {x.position[0], x.position[1], x.position[2]};
            requested = {x.field[0], x.field[1], x.field[2]};
        }
        if (status != r.status) {
            ++status_mismatch;
            std::printf("coils_target_check: record %d: status %d on the target, %d on the host\n", k, r.status, status);
            continue;
        }
        ++compared;
        Eigen::VectorXd target_I(MFG100_NUM_COILS);
        for (int e = 0; e < MFG100_NUM_COILS; ++e) {
            target_I[e] = r.currents[e];
            const double d = std::abs(static_cast<double>(I[e]) - r.currents[e]) / mfg100_current_max(e);
            if (d > worst) {
                worst = d;
                worst_index = k;
            }
        }
        if (r.status != MFG100_OK && r.status != MFG100_SATURATED) continue;
        // What the target's currents make, by the independent model (the offset is the spec's, zero here).
        const Eigen::VectorXd rows = model->rows(p, target_I);
        const Eigen::Vector3d B = rows.head<3>();
        gradient = std::max(gradient, rows.tail<5>().cwiseAbs().maxCoeff() / kGradientScale);
        if (k < COILS_SEQ_ROLL_TICKS) {
            const Eigen::Vector3d normal(-std::sin(theta), std::cos(theta), 0.0);  // the rolling plane's normal
            off_plane = std::max(off_plane, std::abs(B.dot(normal)) / kFieldScale);
        } else if (r.status == MFG100_OK) {
            ++ok_records;
            field_ok = std::max(field_ok, (B - requested).norm() / kFieldScale);
        } else {
            ++saturated;
            const double s_fit = B.dot(requested) / requested.squaredNorm();  // the scale the target applied
            field_sat = std::max(field_sat, (B - s_fit * requested).norm() / kFieldScale);
            sat_scale_over = std::max(sat_scale_over, s_fit - 1.0);
        }
    }
    std::printf("coils_target_check: %d records compared, %d status differences, worst |ΔI| / I_max = %.2e (record %d)\n",
                compared, status_mismatch, worst, worst_index);
    std::printf("coils_target_check: independent model: OK (%d) |B - B_req| / 20 mT = %.2e; saturated (%d) off the "
                "request's direction %.2e, scale above 1 by %.2e; gradient max %.2e T/m; roll field off its plane %.2e\n",
                ok_records, field_ok, saturated, field_sat, sat_scale_over, gradient, off_plane);
    // Tolerances: about ten times what was measured (BENCHMARKS.md, coil mapping on the target).
    const bool ok = status_mismatch == 0 && worst <= 3e-6 && field_ok <= 4e-6 && field_sat <= 4e-6 &&
                    sat_scale_over <= 4e-6 && gradient <= 8e-6 && off_plane <= 2e-6 && ok_records > 0 && saturated > 0;
    if (!ok)
        std::printf("coils_target_check: FAIL (allowed: no status difference, |ΔI| / I_max 3e-6; field 4e-6 of 20 mT, "
                    "gradient 8e-6 T/m, off the rolling plane 2e-6 of 20 mT)\n");
    return ok ? 0 : 1;
}
