#include "qemu_run.h"

#include <fmt/core.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <iterator>

namespace magmpc::crosscheck {

bool run_qemu(const std::string& elf, const std::string& tag, const std::vector<char>& instances,
              std::vector<char>& results) {
    namespace fs = std::filesystem;
    const fs::path dir = fs::temp_directory_path() / fmt::format("magmpc-qemu-{}-{}", tag, ::getpid());
    fs::create_directories(dir);
    {
        std::ofstream out(dir / "instances.bin", std::ios::binary);
        out.write(instances.data(), static_cast<std::streamsize>(instances.size()));
    }
    const std::string command = fmt::format(
        "cd '{}' && timeout 600 qemu-system-arm -M netduinoplus2 -nographic -monitor none -serial none "
        "-semihosting-config enable=on,target=native -icount shift=0,align=off,sleep=off -kernel '{}' > qemu.log 2>&1",
        dir.string(), fs::absolute(elf).string());
    const int rc = std::system(command.c_str());
    std::ifstream in(dir / "results.bin", std::ios::binary);
    if (rc != 0 || !in) {
        std::ifstream log(dir / "qemu.log");
        std::cerr << "QEMU run failed (status " << rc << "):\n" << log.rdbuf() << "\n";
        fs::remove_all(dir);
        return false;
    }
    results.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
    fs::remove_all(dir);
    return true;
}

}  // namespace magmpc::crosscheck
