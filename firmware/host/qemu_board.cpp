#include "qemu_board.h"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <regex>
#include <thread>
#include <stdexcept>

namespace magmpc::link {

QemuBoard::QemuBoard(const std::string& elf, const std::string& dir) {
    if (!std::filesystem::exists(elf)) throw std::runtime_error("no firmware ELF at " + elf);
    std::filesystem::create_directories(dir);
    const std::string in = dir + "/serial.in", out = dir + "/serial.out";
    std::filesystem::remove(in);
    std::filesystem::remove(out);
    if (mkfifo(in.c_str(), 0600) != 0 || mkfifo(out.c_str(), 0600) != 0) throw std::runtime_error("mkfifo failed in " + dir);
    pid_ = fork();
    if (pid_ < 0) throw std::runtime_error("fork failed");
    if (pid_ == 0) {
        const int log = open((dir + "/qemu.log").c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0600);
        if (log >= 0) {  // QEMU's own messages (its "terminating on signal" at the end) go to the log
            dup2(log, STDOUT_FILENO);
            dup2(log, STDERR_FILENO);
        }
        const std::string chardev = "pipe,id=s0,path=" + dir + "/serial";
        execlp("timeout", "timeout", "900", "qemu-system-arm", "-M", "netduinoplus2", "-nographic", "-monitor", "none",
               "-chardev", chardev.c_str(), "-serial", "chardev:s0", "-semihosting-config", "enable=on,target=native",
               "-kernel", elf.c_str(), static_cast<char*>(nullptr));
        _exit(127);
    }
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
    pid_ = fork();
    if (pid_ < 0) throw std::runtime_error("fork failed");
    if (pid_ == 0) {
        const int fd = open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0600);
        if (fd >= 0) {
            dup2(fd, STDOUT_FILENO);
            dup2(fd, STDERR_FILENO);
        }
        execlp("qemu-system-arm", "qemu-system-arm", "-M", "netduinoplus2", "-nographic", "-monitor", "none",
               "-chardev", "pty,id=s0", "-serial", "chardev:s0", "-semihosting-config", "enable=on,target=native",
               "-kernel", elf.c_str(), static_cast<char*>(nullptr));
        _exit(127);
    }
    const std::regex redirected("char device redirected to (/dev/pts/[0-9]+)");
    for (int i = 0; i < 500 && device_.empty(); ++i) {  // QEMU prints the device before it starts the guest
        std::this_thread::sleep_for(std::chrono::milliseconds(10));
        std::ifstream in(log);
        std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
        std::smatch m;
        if (std::regex_search(text, m, redirected)) device_ = m[1];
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

}  // namespace magmpc::link
