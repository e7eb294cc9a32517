// libFuzzer target of the spec reader (sanitizer configuration, clang): any text is parsed and validated as a
// spec, MPC or coil (calibration files named by a coil spec are read from tests/generator/bad, where the seed
// specs find theirs). A bad spec must end in SpecError — the FILE:LINE:COL message the CLI prints with exit
// status 2; any other exception, a crash or a sanitizer report is a finding.
#include <cstddef>
#include <cstdint>
#include <string>

#include "spec.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string text(reinterpret_cast<const char*>(data), size);
    try {
        (void)magmpc::gen::parse_spec(text, "fuzz.yaml", MAGMPC_FUZZ_DATA_DIR);
    } catch (const magmpc::gen::SpecError&) {
    }
    return 0;
}
