#include "serial_port.h"

#include <fcntl.h>
#include <poll.h>
#include <termios.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

namespace magmpc::link {

namespace {

speed_t speed_of(unsigned baud) {
    switch (baud) {
        case 9600: return B9600;
        case 19200: return B19200;
        case 38400: return B38400;
        case 57600: return B57600;
        case 115200: return B115200;
        case 230400: return B230400;
        case 460800: return B460800;
        case 500000: return B500000;
        case 921600: return B921600;
        case 1000000: return B1000000;
        case 2000000: return B2000000;
        case 3000000: return B3000000;
        case 4000000: return B4000000;
        default:
            throw std::runtime_error("serial: baud rate " + std::to_string(baud) +
                                     " is not a standard rate (9600, 19200, 38400, 57600, 115200, 230400, 460800, "
                                     "500000, 921600, 1000000, 2000000, 3000000, 4000000)");
    }
}

bool gone(int error) { return error == EIO || error == ENXIO || error == ENODEV || error == EBADF || error == EPIPE; }

}  // namespace

SerialPort::SerialPort(const std::string& device, unsigned baud) : device_(device) {
    const speed_t speed = speed_of(baud);
    fd_ = ::open(device.c_str(), O_RDWR | O_NOCTTY | O_NONBLOCK | O_CLOEXEC);
    if (fd_ < 0) throw std::runtime_error("serial: cannot open " + device + ": " + std::strerror(errno));
    termios tio{};
    if (tcgetattr(fd_, &tio) != 0) {
        const int e = errno;
        ::close(fd_);
        throw std::runtime_error("serial: " + device + " is not a terminal device: " + std::strerror(e));
    }
    cfmakeraw(&tio);
    tio.c_cflag |= CLOCAL | CREAD;
    tio.c_cflag &= ~static_cast<tcflag_t>(CSTOPB | CRTSCTS);
    tio.c_iflag &= ~static_cast<tcflag_t>(IXON | IXOFF | IXANY);
    tio.c_cc[VMIN] = 0;  // reads never block: poll() gives the timeouts
    tio.c_cc[VTIME] = 0;
    cfsetispeed(&tio, speed);
    cfsetospeed(&tio, speed);
    if (tcsetattr(fd_, TCSANOW, &tio) != 0) {
        const int e = errno;
        ::close(fd_);
        throw std::runtime_error("serial: cannot set raw mode at " + std::to_string(baud) + " baud on " + device + ": " +
                                 std::strerror(e));
    }
    tcflush(fd_, TCIOFLUSH);
}

SerialPort::~SerialPort() {
    if (fd_ >= 0) ::close(fd_);
}

void SerialPort::write(const std::uint8_t* data, std::size_t length, int timeout_ms) {
    std::size_t done = 0;
    while (done < length) {
        const ssize_t n = ::write(fd_, data + done, length - done);
        if (n > 0) {
            done += static_cast<std::size_t>(n);
            continue;
        }
        if (n < 0 && errno != EAGAIN && errno != EINTR) {
            if (gone(errno)) throw DeviceGone("serial: " + device_ + " disappeared (write: " + std::strerror(errno) + ")");
            throw std::runtime_error("serial: write to " + device_ + " failed: " + std::strerror(errno));
        }
        pollfd p{fd_, POLLOUT, 0};
        const int r = ::poll(&p, 1, timeout_ms);
        if (r == 0) throw std::runtime_error("serial: " + device_ + " took no bytes for " + std::to_string(timeout_ms) + " ms");
        if (r > 0 && (p.revents & (POLLHUP | POLLERR | POLLNVAL)))
            throw DeviceGone("serial: " + device_ + " disappeared (hung up while writing)");
    }
}

std::vector<std::uint8_t> SerialPort::read(int timeout_ms) {
    pollfd p{fd_, POLLIN, 0};
    const int r = ::poll(&p, 1, timeout_ms);
    if (r < 0) {
        if (errno == EINTR) return {};
        throw std::runtime_error("serial: poll on " + device_ + " failed: " + std::strerror(errno));
    }
    if (r == 0) return {};
    std::vector<std::uint8_t> out(4096);
    const ssize_t n = ::read(fd_, out.data(), out.size());
    if (n > 0) {
        out.resize(static_cast<std::size_t>(n));
        return out;
    }
    if (n == 0 || (p.revents & (POLLHUP | POLLERR | POLLNVAL)) || (n < 0 && gone(errno)))
        throw DeviceGone("serial: " + device_ + " disappeared (" + (n < 0 ? std::strerror(errno) : "hung up") + ")");
    return {};  // EAGAIN / EINTR
}

}  // namespace magmpc::link
