// The serial bridge's test rig: a pseudo-terminal, a fake board on its far end (telemetry every 20 ms, what it
// receives kept; garbage, silence, another protocol version or fault bits on demand), and a pipe for the
// bridge's standard input.
#pragma once

#include <pty.h>
#include <termios.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cstdint>
#include <mutex>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include <pb_encode.h>

#include "link.h"

namespace magmpc::test {

namespace link = magmpc::link;
using namespace std::chrono_literals;

struct Pty {
    int master = -1, slave = -1;
    std::string name;
    Pty() {
        char n[128];
        if (openpty(&master, &slave, n, nullptr, nullptr) != 0) throw std::runtime_error("openpty failed");
        name = n;
        termios t{};
        tcgetattr(master, &t);
        cfmakeraw(&t);
        tcsetattr(master, TCSANOW, &t);
        fcntl(master, F_SETFL, fcntl(master, F_GETFL) | O_NONBLOCK);
    }
    ~Pty() {
        close_master();
        if (slave >= 0) ::close(slave);
    }
    void close_master() {
        if (master >= 0) ::close(master);
        master = -1;
    }
};

/// The board's end of the pty: answers with telemetry every 20 ms, keeps what it receives.
class FakeBoard {
public:
    explicit FakeBoard(Pty& pty, std::uint32_t version = MAGMPC_LINK_VERSION) : pty_(pty), version_(version) {
        thread_ = std::thread([this] { loop(); });
    }
    ~FakeBoard() { stop(); }
    void stop() {
        done_ = true;
        if (thread_.joinable()) thread_.join();
    }
    std::vector<link::Frame> received() {
        std::lock_guard<std::mutex> lock(mutex_);
        return frames_;
    }
    std::atomic<bool> garbage{false}, silent{false};
    std::atomic<std::uint32_t> faults{0};  // the fault bits its telemetry reports

private:
    void loop() {
        std::uint32_t t = 1000, seq = 1;
        link::Receiver rx;
        while (!done_) {
            std::uint8_t buf[512];
            const ssize_t n = pty_.master >= 0 ? ::read(pty_.master, buf, sizeof buf) : -1;
            if (n > 0) {
                std::lock_guard<std::mutex> lock(mutex_);
                for (const auto& f : rx.push(buf, static_cast<std::size_t>(n))) {
                    frames_.push_back(f);
                    last_seq_ = f.seq;  // as the board: the last accepted frame, armed by an arm frame
                    if (f.which_payload == magmpc_link_Frame_arm_tag) armed_ = f.payload.arm.armed;
                }
            }
            if (!silent && pty_.master >= 0) {
                link::Frame f{};
                f.which_payload = magmpc_link_Frame_telemetry_tag;
                f.payload.telemetry.time_ms = t;
                f.payload.telemetry.last_seq = last_seq_;
                f.payload.telemetry.armed = armed_;
                f.payload.telemetry.faults = faults;
                f.payload.telemetry.currents_count = 8;
                f.payload.telemetry.currents[3] = 0.5f;
                auto wire = link::encode(f, seq++);
                if (version_ != MAGMPC_LINK_VERSION) {  // the same frame from a board of another protocol version
                    f.version = version_;
                    std::uint8_t out[MAGMPC_LINK_MAX_WIRE];
                    std::uint8_t pb[MAGMPC_LINK_MAX_PAYLOAD];
                    pb_ostream_t s = pb_ostream_from_buffer(pb, sizeof pb - 4);
                    pb_encode(&s, magmpc_link_Frame_fields, &f);
                    std::size_t len = s.bytes_written;
                    const std::uint32_t crc = magmpc_link_crc32(pb, len);
                    for (int k = 0; k < 4; ++k) pb[len++] = static_cast<std::uint8_t>(crc >> (8 * k));
                    out[0] = 0;
                    const std::size_t w = magmpc_link_cobs_encode(pb, len, out + 1, sizeof out - 2);
                    out[w + 1] = 0;
                    wire.assign(out, out + w + 2);
                }
                if (garbage) {
                    auto bad = wire;
                    bad[5] ^= 0x40;  // CRC
                    const std::uint8_t noise[] = {0x00, 0x02, 0x41, 0x00, 0x05, 0x41, 0x00};  // short, then not COBS
                    bad.insert(bad.end(), noise, noise + sizeof noise);
                    wire.insert(wire.begin(), bad.begin(), bad.end());
                }
                if (::write(pty_.master, wire.data(), wire.size()) < 0) {
                }
            }
            t += 20;
            std::this_thread::sleep_for(20ms);
        }
    }
    Pty& pty_;
    std::uint32_t version_;
    std::atomic<bool> done_{false};
    std::thread thread_;
    std::mutex mutex_;
    std::vector<link::Frame> frames_;
    std::uint32_t last_seq_ = 0;
    bool armed_ = false;
};

struct Input {  // the bridge's standard input, a pipe the test writes
    int fd[2] = {-1, -1};
    Input() {
        if (pipe(fd) != 0) throw std::runtime_error("pipe");
    }
    ~Input() {
        end();
        ::close(fd[0]);
    }
    void line(const std::string& l) {
        const std::string s = l + "\n";
        if (::write(fd[1], s.data(), s.size()) != static_cast<ssize_t>(s.size())) throw std::runtime_error("write");
    }
    void end() {
        if (fd[1] >= 0) ::close(fd[1]);
        fd[1] = -1;
    }
};

}  // namespace magmpc::test
