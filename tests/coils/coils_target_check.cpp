// The float32 MFG-100 mapping on the Cortex-M4F (QEMU) against the same generated code built for the host:
// runs the ELF of tests/target/coils_bench.c, reads the currents it wrote, replays the same workload
// (tests/target/coils_sequence.h) on the host and compares.
//   coils_target_check ELF [--workdir DIR]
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
#include "mfg100.h"

namespace {

struct Record {
    float currents[MFG100_NUM_COILS];
    int32_t status;
    uint32_t instructions;
};

}  // namespace

int main(int argc, char** argv) {
    if (argc < 2) {
        std::fprintf(stderr, "usage: coils_target_check ELF [--workdir DIR]\n");
        return 2;
    }
    const std::string elf = std::filesystem::absolute(argv[1]).string();
    std::string dir = std::filesystem::temp_directory_path() / "magmpc_coils_qemu";
    if (argc >= 4 && std::string(argv[2]) == "--workdir") dir = argv[3];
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
    int compared = 0, status_mismatch = 0, worst_index = -1;
    double worst = 0;
    for (int k = 0; k < COILS_SEQ_ROLL_TICKS + COILS_SEQ_MAP_CALLS; ++k) {
        Record r{};
        in.read(reinterpret_cast<char*>(&r), sizeof r);
        if (!in) {
            std::fprintf(stderr, "coils_target_check: results end at record %d\n", k);
            return 1;
        }
        float I[MFG100_NUM_COILS];
        int status;
        if (k < COILS_SEQ_ROLL_TICKS) {
            const coils_roll_input x = coils_seq_roll(k);
            status = mfg100_roll(&ws, x.position, x.v, x.theta, I, nullptr);
        } else {
            const coils_map_input x = coils_seq_map(&rng);
            status = mfg100_currents(&ws, x.position, x.field, nullptr, I, nullptr);
        }
        if (status != r.status) {
            ++status_mismatch;  // a saturation decision at the edge of a limit may round either way
            continue;
        }
        ++compared;
        for (int e = 0; e < MFG100_NUM_COILS; ++e) {
            const double d = std::abs(static_cast<double>(I[e]) - r.currents[e]) / mfg100_current_max(e);
            if (d > worst) {
                worst = d;
                worst_index = k;
            }
        }
    }
    std::printf("coils_target_check: %d records compared, %d status differences, worst |ΔI| / I_max = %.2e (record %d)\n",
                compared, status_mismatch, worst, worst_index);
    const bool ok = status_mismatch <= (COILS_SEQ_ROLL_TICKS + COILS_SEQ_MAP_CALLS) / 100 && worst <= 1e-3;
    if (!ok) std::printf("coils_target_check: FAIL (allowed: 1%% status differences, 1e-3 of the limit)\n");
    return ok ? 0 : 1;
}
