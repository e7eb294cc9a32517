#include "qemu_board.h"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <thread>
#include <vector>
#include <stdexcept>
#include <string>

#include "lockstep.h"

namespace magmpc::link {

namespace {

/// Starts QEMU's netduinoplus2 on `elf` with `serial` (its serial-port options), semihosting on, QEMU's own
/// messages to `log`, in the directory `cwd` (empty: this one), under `timeout SECONDS` when given. Returns
/// the pid; the three boards below differ only in these arguments.
pid_t spawn_qemu(const std::string& elf, const std::vector<std::string>& serial, const std::string& log,
                 const std::string& cwd = {}, int timeout_s = 0) {
    std::vector<std::string> args;
    if (timeout_s > 0) args = {"timeout", std::to_string(timeout_s)};
    for (const char* a : {"qemu-system-arm", "-M", "netduinoplus2", "-nographic", "-monitor", "none"}) args.emplace_back(a);
    args.insert(args.end(), serial.begin(), serial.end());
    for (const std::string& a : {std::string("-semihosting-config"), std::string("enable=on,target=native"), std::string("-kernel"), elf})
        args.push_back(a);
    std::vector<char*> argv;
    for (auto& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    const pid_t pid = fork();
    if (pid < 0) throw std::runtime_error("fork failed");
    if (pid == 0) {
        prctl(PR_SET_PDEATHSIG, SIGKILL);  // QEMU goes with its host process, however that ends
        if (getppid() == 1) _exit(125);      // the host ended before the line above
        if (!cwd.empty() && chdir(cwd.c_str()) != 0) _exit(126);
        const int fd = open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0600);
        if (fd >= 0) {  // QEMU's own messages (its "terminating on signal" at the end) go to the log
            dup2(fd, STDOUT_FILENO);
            dup2(fd, STDERR_FILENO);
        }
        execvp(argv[0], argv.data());
        _exit(127);
    }
    return pid;
}

}  // namespace

QemuBoard::QemuBoard(const std::string& elf, const std::string& dir) {
    if (!std::filesystem::exists(elf)) throw std::runtime_error("no firmware ELF at " + elf);
    std::filesystem::create_directories(dir);
    const std::string in = dir + "/serial.in", out = dir + "/serial.out";
    std::filesystem::remove(in);
    std::filesystem::remove(out);
    if (mkfifo(in.c_str(), 0600) != 0 || mkfifo(out.c_str(), 0600) != 0) throw std::runtime_error("mkfifo failed in " + dir);
    pid_ = spawn_qemu(elf, {"-chardev", "pipe,id=s0,path=" + dir + "/serial", "-serial", "chardev:s0"}, dir + "/qemu.log", {}, 900);
    wr_ = open(in.c_str(), O_WRONLY);
    rd_ = open(out.c_str(), O_RDONLY | O_NONBLOCK);
    if (wr_ < 0 || rd_ < 0) throw std::runtime_error("cannot open the serial pipes in " + dir);
}

QemuBoard::~QemuBoard() {
    if (pid_ > 0) {
        kill(pid_, SIGTERM);
        waitpid(pid_, nullptr, 0);
    }
    if (wr_ >= 0) close(wr_);
    if (rd_ >= 0) close(rd_);
}

void QemuBoard::send(const std::vector<std::uint8_t>& bytes) {
    std::size_t done = 0;
    while (done < bytes.size()) {
        const ssize_t n = write(wr_, bytes.data() + done, bytes.size() - done);
        if (n <= 0) throw std::runtime_error("serial write to QEMU failed");
        done += static_cast<std::size_t>(n);
    }
}

bool QemuBoard::next(Frame& out, int timeout_ms) {
    for (;;) {
        if (!pending_.empty()) {
            out = pending_.front();
            pending_.erase(pending_.begin());
            return true;
        }
        pollfd p{rd_, POLLIN, 0};
        if (poll(&p, 1, timeout_ms) <= 0) return false;
        std::uint8_t buf[512];
        const ssize_t n = read(rd_, buf, sizeof buf);
        if (n <= 0) continue;
        for (auto& f : rx_.push(buf, static_cast<std::size_t>(n))) pending_.push_back(f);
    }
}

bool QemuBoard::next_telemetry(Frame& out) {
    while (next(out, 5000))
        if (out.which_payload == magmpc_link_Frame_telemetry_tag) return true;
    return false;
}

bool QemuBoard::wait_ready(int timeout_ms) {
    Frame f;
    while (next(f, timeout_ms))
        if (f.which_payload == magmpc_link_Frame_ready_tag) return true;
    return false;
}

QemuPtyBoard::QemuPtyBoard(const std::string& elf, const std::string& log) {
    if (!std::filesystem::exists(elf)) throw std::runtime_error("no firmware ELF at " + elf);
    std::filesystem::remove(log);
    pid_ = spawn_qemu(elf, {"-chardev", "pty,id=s0", "-serial", "chardev:s0"}, log);
    const std::string said = "char device redirected to ", pts = "/dev/pts/";  // QEMU's line (no <regex>: GCC 12
                                                                              // warns inside it under the sanitizers)
    for (int i = 0; i < 500 && device_.empty(); ++i) {  // QEMU prints the device before it starts the guest
        std::this_thread::sleep_for(std::chrono::milliseconds(10));
        std::ifstream in(log);
        std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
        const auto at = text.find(said + pts);
        if (at != std::string::npos) {  // "/dev/pts/" and the digits after it
            const std::size_t from = at + said.size(), digits = from + pts.size();
            std::size_t end = digits;
            while (end < text.size() && text[end] >= '0' && text[end] <= '9') ++end;
            if (end > digits) device_ = text.substr(from, end - from);
        }
        int st = 0;
        if (device_.empty() && waitpid(pid_, &st, WNOHANG) == pid_) {
            pid_ = -1;
            throw std::runtime_error("QEMU exited before it opened its pty: " + text);
        }
    }
    if (device_.empty()) {
        kill(pid_, SIGKILL);
        waitpid(pid_, nullptr, 0);
        pid_ = -1;
        throw std::runtime_error("QEMU printed no pty device in 5 s (see " + log + ")");
    }
}

QemuPtyBoard::~QemuPtyBoard() {
    if (pid_ > 0 && kill(pid_, SIGTERM) == 0) waitpid(pid_, nullptr, 0);
}

namespace {

/// Reads exactly `n` bytes (poll with a timeout); false at the end of the stream.
bool read_exact(int fd, void* buffer, std::size_t n, int timeout_ms) {
    auto* b = static_cast<std::uint8_t*>(buffer);
    while (n > 0) {
        pollfd p{fd, POLLIN, 0};
        const int r = poll(&p, 1, timeout_ms);
        if (r == 0) throw std::runtime_error("the lock-step board did not answer within " + std::to_string(timeout_ms) + " ms");
        if (r < 0) {
            if (errno == EINTR) continue;
            throw std::runtime_error("poll on the lock-step link failed");
        }
        const ssize_t k = read(fd, b, n);
        if (k == 0) return false;
        if (k < 0) {
            if (errno == EINTR || errno == EAGAIN) continue;
            return false;
        }
        b += k;
        n -= static_cast<std::size_t>(k);
    }
    return true;
}

}  // namespace

QemuLockstepBoard::QemuLockstepBoard(const std::string& elf, const std::string& dir) : dir_(dir) {
    if (!std::filesystem::exists(elf)) throw std::runtime_error("no firmware ELF at " + elf);
    elf_ = std::filesystem::absolute(elf).string();
    start();
}

void QemuLockstepBoard::start() {
    std::filesystem::create_directories(dir_);
    const std::string out = dir_ + "/" MAGMPC_LOCKSTEP_TO_HOST, in = dir_ + "/" MAGMPC_LOCKSTEP_TO_BOARD;
    std::filesystem::remove(out);
    std::filesystem::remove(in);
    if (mkfifo(out.c_str(), 0600) != 0 || mkfifo(in.c_str(), 0600) != 0) throw std::runtime_error("mkfifo failed in " + dir_);
    // in `dir`: the board opens its FIFOs relative to QEMU's directory
    pid_ = spawn_qemu(elf_, {"-serial", "none", "-icount", "shift=0,align=off,sleep=off"}, "qemu.log", dir_);
    // The board opens its output FIFO, then its input: the same order here (each open waits for the other end).
    from_ = open(out.c_str(), O_RDONLY);
    to_ = open(in.c_str(), O_WRONLY);
    if (from_ < 0 || to_ < 0) throw std::runtime_error("cannot open the lock-step FIFOs in " + dir_);
    exit_status_ = -1;
}

void QemuLockstepBoard::stop() {
    if (to_ >= 0) close(to_);  // the board reads the end of its input and exits
    if (from_ >= 0) close(from_);
    to_ = from_ = -1;
    if (pid_ > 0) {
        int status = 0;
        pid_t done = 0;
        for (int i = 0; i < 200 && (done = waitpid(pid_, &status, WNOHANG)) == 0; ++i) usleep(10000);
        if (done == 0) {
            kill(pid_, SIGKILL);
            waitpid(pid_, &status, 0);
        }
        if (exit_status_ < 0) exit_status_ = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + (WIFSIGNALED(status) ? WTERMSIG(status) : 0);
        pid_ = -1;
    }
}

QemuLockstepBoard::~QemuLockstepBoard() { stop(); }

int QemuLockstepBoard::ended() {
    if (pid_ > 0) {
        int status = 0;
        if (waitpid(pid_, &status, 0) == pid_) {
            exit_status_ = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + (WIFSIGNALED(status) ? WTERMSIG(status) : 0);
            pid_ = -1;
        }
    }
    return exit_status_;
}

void QemuLockstepBoard::restart() {
    stop();
    start();
}

bool QemuLockstepBoard::tick(Tick& out) {
    std::uint32_t header[MAGMPC_LOCKSTEP_HEADER_WORDS];
    if (!read_exact(from_, header, sizeof header, 60000)) return false;
    if (header[0] != MAGMPC_LOCKSTEP_MAGIC) throw std::runtime_error("the lock-step link is out of step (bad magic)");
    out.ms = header[1];
    out.booted = (header[2] & MAGMPC_LOCKSTEP_BOOTED) != 0;
    std::memcpy(out.setpoints.data(), &header[3], sizeof(float) * MAGMPC_LOCKSTEP_COILS);
    out.stack_used = header[3 + MAGMPC_LOCKSTEP_COILS];
    out.rx_held_max = header[4 + MAGMPC_LOCKSTEP_COILS];
    out.tx_max = header[5 + MAGMPC_LOCKSTEP_COILS];
    out.bytes.resize(header[MAGMPC_LOCKSTEP_HEADER_WORDS - 1u]);
    return out.bytes.empty() || read_exact(from_, out.bytes.data(), out.bytes.size(), 60000);
}

bool QemuLockstepBoard::tick(std::uint32_t& board_ms, std::vector<std::uint8_t>& from_board) {
    Tick t;
    t.bytes.swap(from_board);
    const bool more = tick(t);
    board_ms = t.ms;
    from_board.swap(t.bytes);
    return more;
}

void QemuLockstepBoard::reply(const std::vector<std::uint8_t>& to_board, std::uint32_t control, std::uint32_t stall_ms) {
    if (to_board.size() > MAGMPC_LOCKSTEP_HOST_MAX)
        throw std::runtime_error("the lock-step board takes at most " + std::to_string(MAGMPC_LOCKSTEP_HOST_MAX) + " bytes per tick");
    const std::uint32_t head[3] = {control, stall_ms, static_cast<std::uint32_t>(to_board.size())};
    std::vector<std::uint8_t> buf(sizeof head + to_board.size());
    std::memcpy(buf.data(), head, sizeof head);
    if (!to_board.empty()) std::memcpy(buf.data() + sizeof head, to_board.data(), to_board.size());  // data() may be null
    std::size_t done = 0;
    while (done < buf.size()) {
        const ssize_t k = write(to_, buf.data() + done, buf.size() - done);
        if (k <= 0) {
            if (k < 0 && errno == EINTR) continue;
            throw std::runtime_error("the lock-step board went away");
        }
        done += static_cast<std::size_t>(k);
    }
}

}  // namespace magmpc::link
