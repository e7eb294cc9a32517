// magmpc::link::SerialPort — a serial device in raw mode (termios), the vision PC's end of the board link:
// a USB-serial adapter (/dev/ttyUSB0, /dev/ttyACM0) or a pseudo-terminal (QEMU's -serial pty).
#pragma once

#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

namespace magmpc::link {

/// The device went away (unplugged, hung up, closed by the other side): the link is over.
class DeviceGone : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

class SerialPort {
public:
    /// Opens `device` in raw mode (8N1, no flow control, no echo, no line editing) at `baud` (a standard
    /// rate: 9600 … 4000000). Throws std::runtime_error naming the device and the reason.
    SerialPort(const std::string& device, unsigned baud = 115200);
    ~SerialPort();
    SerialPort(const SerialPort&) = delete;
    SerialPort& operator=(const SerialPort&) = delete;

    /// Writes every byte (waits up to `timeout_ms` for the driver to take them); DeviceGone when the device
    /// has disappeared, std::runtime_error on a timeout.
    void write(const std::uint8_t* data, std::size_t length, int timeout_ms = 1000);
    void write(const std::vector<std::uint8_t>& bytes, int timeout_ms = 1000) { write(bytes.data(), bytes.size(), timeout_ms); }
    /// Reads what arrives within `timeout_ms` (returns as soon as some bytes are there; empty on a timeout);
    /// DeviceGone when the device has disappeared.
    std::vector<std::uint8_t> read(int timeout_ms);
    /// The file descriptor, for poll() beside other inputs.
    int fd() const { return fd_; }
    const std::string& device() const { return device_; }

private:
    int fd_ = -1;
    std::string device_;
};

}  // namespace magmpc::link
