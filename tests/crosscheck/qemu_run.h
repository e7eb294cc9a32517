// Running a cross-check program on the Cortex-M4F under QEMU (netduinoplus2, -icount: retired instructions
// are counted exactly): the instance file goes in and the result file comes out through semihosting, in a
// private temporary directory. Shared by both cross-check harnesses.
#pragma once

#include <cstring>
#include <string>
#include <vector>

namespace magmpc::crosscheck {

/// Writes `instances` as instances.bin, runs `elf` under QEMU in a fresh directory and returns the bytes of
/// results.bin. On failure (QEMU's exit status, a missing result file) prints QEMU's log and returns false.
/// `tag` names the temporary directory (the solver's header name).
bool run_qemu(const std::string& elf, const std::string& tag, const std::vector<char>& instances,
              std::vector<char>& results);

/// Appends the bytes of `value` (a trivially copyable record field) to `out`.
template <typename T>
void append_bytes(std::vector<char>& out, const T& value) {
    const char* p = reinterpret_cast<const char*>(&value);
    out.insert(out.end(), p, p + sizeof value);
}

/// Reads `value` from `in` at `pos` and advances it; false when `in` is too short.
template <typename T>
bool read_bytes(const std::vector<char>& in, std::size_t& pos, T& value) {
    if (in.size() < pos + sizeof value) return false;
    std::memcpy(&value, in.data() + pos, sizeof value);
    pos += sizeof value;
    return true;
}

}  // namespace magmpc::crosscheck
