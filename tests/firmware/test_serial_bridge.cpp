// The vision PC's side in C++ (label firmware): SerialPort on a pseudo-terminal (raw bytes both ways, read
// timeouts, the device disappearing), and the bridge against a fake board on the pty's other end (uploads in
// segments, poses with their stamps, bad input lines, garbage and another protocol version from the board, a
// vanished device, record and replay, the plot).
#include <arpa/inet.h>
#include <fcntl.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <gtest/gtest.h>
#include <pty.h>
#include <termios.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <sstream>
#include <thread>

#include <pb_encode.h>

#include "bridge.h"
#include "link.h"
#include "fake_board.h"
#include "serial_port.h"

namespace {

namespace link = magmpc::link;
namespace fs = std::filesystem;
using namespace std::chrono_literals;
using magmpc::test::FakeBoard;
using magmpc::test::Input;
using magmpc::test::Pty;

std::vector<std::uint8_t> read_all(int fd, std::chrono::milliseconds for_how_long) {
    std::vector<std::uint8_t> out;
    const auto end = std::chrono::steady_clock::now() + for_how_long;
    while (std::chrono::steady_clock::now() < end) {
        std::uint8_t buf[512];
        const ssize_t n = ::read(fd, buf, sizeof buf);
        if (n > 0) out.insert(out.end(), buf, buf + n);
        else std::this_thread::sleep_for(1ms);
    }
    return out;
}

TEST(SerialPort, CarriesEveryByteValueUnchangedBothWays) {
    Pty pty;
    link::SerialPort port(pty.name, 115200);
    std::vector<std::uint8_t> all(256);
    for (int i = 0; i < 256; ++i) all[static_cast<std::size_t>(i)] = static_cast<std::uint8_t>(i);  // ^C, ^Q, CR, LF, ...
    port.write(all);
    EXPECT_EQ(read_all(pty.master, 200ms), all);
    ASSERT_EQ(::write(pty.master, all.data(), all.size()), 256);
    std::vector<std::uint8_t> got;
    for (int i = 0; i < 50 && got.size() < all.size(); ++i) {
        const auto b = port.read(20);
        got.insert(got.end(), b.begin(), b.end());
    }
    EXPECT_EQ(got, all);
}

TEST(SerialPort, ReadTimesOutEmpty) {
    Pty pty;
    link::SerialPort port(pty.name);
    const auto t0 = std::chrono::steady_clock::now();
    EXPECT_TRUE(port.read(50).empty());
    EXPECT_GE(std::chrono::steady_clock::now() - t0, 45ms);
}

TEST(SerialPort, ADeviceThatDisappearsIsDeviceGone) {
    Pty pty;
    link::SerialPort port(pty.name);
    pty.close_master();
    EXPECT_THROW(port.read(100), link::DeviceGone);
    EXPECT_THROW(
        {
            for (int i = 0; i < 1000; ++i) port.write(std::vector<std::uint8_t>(64, 1), 100);
        },
        link::DeviceGone);
}

TEST(SerialPort, ClearErrorsOnOpen) {
    try {
        link::SerialPort p("/dev/does-not-exist-magmpc");
        FAIL();
    } catch (const std::runtime_error& e) {
        EXPECT_NE(std::string(e.what()).find("/dev/does-not-exist-magmpc"), std::string::npos) << e.what();
    }
    try {
        link::SerialPort p("/dev/null");
        FAIL();
    } catch (const std::runtime_error& e) {
        EXPECT_NE(std::string(e.what()).find("not a terminal"), std::string::npos) << e.what();
    }
    Pty pty;
    try {
        link::SerialPort p(pty.name, 12345);
        FAIL();
    } catch (const std::runtime_error& e) {
        EXPECT_NE(std::string(e.what()).find("12345"), std::string::npos) << e.what();
    }
}

TEST(Bridge, PoseLinesAndFilesParseWithLocatedErrors) {
    std::uint32_t stamp = 0;
    std::array<float, 3> p{};
    std::string why;
    EXPECT_TRUE(link::parse_pose_line("120, 1.5, -2, 0.25", stamp, p, why));
    EXPECT_EQ(stamp, 120u);
    EXPECT_EQ(p[1], -2.0f);
    EXPECT_FALSE(link::parse_pose_line("120 1.5 -2", stamp, p, why));
    EXPECT_NE(why.find("4 fields"), std::string::npos);
    EXPECT_FALSE(link::parse_pose_line("-5 1 2 3", stamp, p, why));
    EXPECT_NE(why.find("stamp_ms"), std::string::npos);
    EXPECT_FALSE(link::parse_pose_line("5 1 nan 3", stamp, p, why));
    EXPECT_NE(why.find("'y'"), std::string::npos);
    EXPECT_FALSE(link::parse_pose_line("5 1 2 1e99", stamp, p, why));
    EXPECT_NE(why.find("'theta'"), std::string::npos);
    EXPECT_FALSE(link::parse_pose_line("99999999999 1 2 3", stamp, p, why));

    const fs::path f = fs::temp_directory_path() / "magmpc_bad_reference.csv";
    std::ofstream(f) << "x y theta\n1 2 3\n# comment\n\n4 5 x6\n";
    static const char* const names[3] = {"x", "y", "theta"};
    try {
        link::read_triples(f.string(), "reference", names);
        FAIL();
    } catch (const std::runtime_error& e) {
        EXPECT_NE(std::string(e.what()).find(f.string() + ":5: field 'theta'"), std::string::npos) << e.what();
    }
    fs::remove(f);
}

/// The bridge on the pty's other end, its standard input the test's pipe.
link::BridgeOptions options_for(const Pty& pty, const Input& in) {
    link::BridgeOptions o;
    o.port = pty.name;
    o.input_fd = in.fd[0];
    return o;
}

fs::path reference_file(int samples) {
    const fs::path f = fs::temp_directory_path() / ("magmpc_ref_" + std::to_string(::getpid()) + ".csv");
    std::ofstream out(f);
    out << "x y theta\n";
    for (int k = 0; k < samples; ++k) out << 0.1 * k << ' ' << -0.2 * k << ' ' << 0.01 * k << '\n';
    return f;
}

TEST(Bridge, UploadsInSegmentsSendsPosesAndSkipsBadLines) {
    Pty pty;
    FakeBoard board(pty);
    Input in;
    const fs::path ref = reference_file(60);
    const fs::path rec = fs::temp_directory_path() / ("magmpc_rec_" + std::to_string(::getpid()) + ".jsonl");
    link::BridgeOptions o;
    o.port = pty.name;
    o.reference_file = ref.string();
    o.arm = true;
    o.input_fd = in.fd[0];
    o.record_file = rec.string();
    o.linger_ms = 200;
    std::ostringstream out, err;
    link::BridgeStats stats;
    std::thread feeder([&] {
        std::this_thread::sleep_for(100ms);
        for (int i = 0; i < 10; ++i) {
            in.line(std::to_string(2000 + 33 * i) + " " + std::to_string(0.5 * i) + " 1.0 0.1");
            if (i == 4) in.line("2100 1.0 oops 0.1");
            if (i == 6) in.line("this is not a pose");
            std::this_thread::sleep_for(10ms);
        }
        in.end();
    });
    const int rc = link::run_bridge(o, out, err, &stats);
    feeder.join();
    std::this_thread::sleep_for(60ms);
    board.stop();
    EXPECT_EQ(rc, link::kBridgeOk) << err.str();
    EXPECT_EQ(stats.poses_sent, 10u);
    EXPECT_EQ(stats.bad_input_lines, 2u);
    EXPECT_NE(err.str().find("stdin:6: field 'y' is not a finite number: 'oops' (line skipped)"), std::string::npos) << err.str();
    EXPECT_NE(err.str().find("stdin:9: expected 4 fields"), std::string::npos) << err.str();
    // what the board got: 4 segments (16, 16, 16, 12; the first restarts), arm, the poses in order, disarm
    const auto got = board.received();
    std::vector<int> segment_sizes, pose_stamps;
    int arms = 0, disarms = 0;
    for (const auto& f : got) {
        if (f.which_payload == magmpc_link_Frame_reference_tag) {
            segment_sizes.push_back(static_cast<int>(f.payload.reference.samples_count));
            EXPECT_EQ(f.payload.reference.first_index, 16u * (segment_sizes.size() - 1));
            EXPECT_EQ(f.payload.reference.has_restart && f.payload.reference.restart, segment_sizes.size() == 1);
        }
        if (f.which_payload == magmpc_link_Frame_pose_tag) pose_stamps.push_back(static_cast<int>(f.payload.pose.stamp_ms));
        if (f.which_payload == magmpc_link_Frame_arm_tag) (f.payload.arm.armed ? arms : disarms)++;
    }
    EXPECT_EQ(segment_sizes, (std::vector<int>{16, 16, 16, 12}));
    ASSERT_EQ(pose_stamps.size(), 10u);
    for (int i = 0; i < 10; ++i) EXPECT_EQ(pose_stamps[static_cast<std::size_t>(i)], 2000 + 33 * i);
    EXPECT_EQ(arms, 1);
    EXPECT_EQ(disarms, 1);
    // telemetry printed as CSV under its header, one row per frame
    std::istringstream lines(out.str());
    std::string header, row;
    std::getline(lines, header);
    EXPECT_EQ(header, link::telemetry_csv_header());
    int rows = 0;
    while (std::getline(lines, row)) ++rows;
    EXPECT_EQ(static_cast<std::uint64_t>(rows), stats.telemetry);
    EXPECT_GT(rows, 5);
    EXPECT_EQ(stats.pose_latency_us.size(), 10u);

    // The record replays offline to the same telemetry, and plots.
    link::BridgeOptions r;
    r.replay_file = rec.string();
    std::ostringstream out2, err2;
    EXPECT_EQ(link::run_bridge(r, out2, err2), link::kBridgeOk) << err2.str();
    EXPECT_EQ(out2.str(), out.str());
    const fs::path png = fs::temp_directory_path() / ("magmpc_plot_" + std::to_string(::getpid()) + ".png");
    link::plot_record(rec.string(), png.string());
    std::ifstream p(png, std::ios::binary);
    char magic[8] = {};
    p.read(magic, 8);
    EXPECT_EQ(std::string(magic + 1, 3), "PNG");
    EXPECT_GT(fs::file_size(png), 10000u);
    // what was drawn, kept beside the image: titles as written, the tracking error, the currents' envelope, v
    // and ω, the status and each fault bit by its protocol name
    std::ifstream gp(png.string() + ".gp");
    const std::string script((std::istreambuf_iterator<char>(gp)), std::istreambuf_iterator<char>());
    for (const char* needle : {"noenhanced", "tracking error", "envelope", "v [mm/s]", "MPC status", "FAULT_POSE_TIMEOUT",
                               "FAULT_COILS", "FAULT_SOLVER", "FLAG_REFERENCE_END"})
        EXPECT_NE(script.find(needle), std::string::npos) << needle;
    fs::remove(png);
    fs::remove(png.string() + ".gp");
    fs::remove(rec);
    fs::remove(ref);
}

TEST(Bridge, GarbageFromTheBoardIsCountedAndTheLinkGoesOn) {
    Pty pty;
    FakeBoard board(pty);
    board.garbage = true;
    Input in;
    link::BridgeOptions o = options_for(pty, in);
    o.duration_s = 0.5;
    std::ostringstream out, err;
    link::BridgeStats stats;
    EXPECT_EQ(link::run_bridge(o, out, err, &stats), link::kBridgeOk) << err.str();
    EXPECT_GT(stats.telemetry, 10u);
    // each telemetry frame came with a bad-CRC, a short and a non-COBS frame (the bridge may stop between)
    EXPECT_GE(stats.rejected_from_board, 3 * stats.telemetry - 3);
    EXPECT_LE(stats.rejected_from_board, 3 * stats.telemetry + 3);
    EXPECT_NE(err.str().find("cobs "), std::string::npos) << err.str();
    EXPECT_NE(err.str().find("crc "), std::string::npos) << err.str();
    EXPECT_NE(err.str().find("short "), std::string::npos) << err.str();
}

TEST(Bridge, ABoardOfAnotherProtocolVersionIsNotDriven) {
    Pty pty;
    FakeBoard board(pty, 2);
    Input in;
    link::BridgeOptions o = options_for(pty, in);
    o.arm = true;
    std::ostringstream out, err;
    EXPECT_EQ(link::run_bridge(o, out, err), link::kBridgeBoard);
    EXPECT_NE(err.str().find("speaks protocol version 2, this bridge version 1"), std::string::npos) << err.str();
    std::this_thread::sleep_for(50ms);
    board.stop();
    EXPECT_TRUE(board.received().empty());  // not even the arm frame
}

TEST(Bridge, ASilentBoardIsReported) {
    Pty pty;
    FakeBoard board(pty);
    board.silent = true;
    Input in;
    link::BridgeOptions o = options_for(pty, in);
    o.wait_board_ms = 200;
    std::ostringstream out, err;
    EXPECT_EQ(link::run_bridge(o, out, err), link::kBridgeBoard);
    EXPECT_NE(err.str().find("no frame from the board on " + pty.name + " within 200 ms"), std::string::npos) << err.str();
}

TEST(Bridge, ADeviceThatVanishesMidRunEndsTheBridgeCleanly) {
    Pty pty;
    auto board = std::make_unique<FakeBoard>(pty);
    Input in;
    link::BridgeOptions o = options_for(pty, in);
    o.duration_s = 5;
    std::ostringstream out, err;
    std::thread unplug([&] {
        std::this_thread::sleep_for(300ms);
        board->stop();
        pty.close_master();
    });
    EXPECT_EQ(link::run_bridge(o, out, err), link::kBridgeDeviceGone);
    unplug.join();
    EXPECT_NE(err.str().find("disappeared"), std::string::npos) << err.str();
    EXPECT_NE(err.str().find("the board's pose timeout takes over"), std::string::npos) << err.str();
}

/// Sends `lines` as one datagram each to 127.0.0.1:port from the loopback address `from`.
void send_from(const char* from, int port, const std::vector<std::string>& lines) {
    const int s = ::socket(AF_INET, SOCK_DGRAM, 0);
    sockaddr_in src{};
    src.sin_family = AF_INET;
    ::inet_pton(AF_INET, from, &src.sin_addr);
    ASSERT_EQ(::bind(s, reinterpret_cast<sockaddr*>(&src), sizeof src), 0) << from;
    sockaddr_in to{};
    to.sin_family = AF_INET;
    to.sin_port = htons(static_cast<std::uint16_t>(port));
    to.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    for (const auto& l : lines) {
        ::sendto(s, l.data(), l.size(), 0, reinterpret_cast<sockaddr*>(&to), sizeof to);
        std::this_thread::sleep_for(20ms);
    }
    ::close(s);
}

// The UDP input listens on loopback unless told otherwise, and with an allow-list drops (and counts) every
// datagram from anyone else: here 127.0.0.2, another address of this machine.
TEST(Bridge, UdpTakesPosesOnlyFromItsAllowedSenders) {
    EXPECT_EQ(link::BridgeOptions{}.udp_bind, "127.0.0.1");
    Pty pty;
    FakeBoard board(pty);
    link::BridgeOptions o;
    o.port = pty.name;
    o.udp_port = 47233;
    o.udp_allow = {"127.0.0.1"};
    o.stamp = link::StampMode::now;
    o.duration_s = 0.8;
    std::ostringstream out, err;
    link::BridgeStats stats;
    std::thread sender([&] {
        std::this_thread::sleep_for(300ms);
        send_from("127.0.0.2", 47233, {"0 9 9 0\n", "0 9 9 0\n", "0 9 9 0\n"});
        send_from("127.0.0.1", 47233, {"0 1 2 0.5\n", "0 2 2 0.5\n"});
    });
    EXPECT_EQ(link::run_bridge(o, out, err, &stats), link::kBridgeOk) << err.str();
    sender.join();
    board.stop();
    EXPECT_EQ(stats.poses_sent, 2u);
    EXPECT_EQ(stats.udp_dropped, 3u);
    EXPECT_NE(err.str().find("udp: a datagram from 127.0.0.2 dropped"), std::string::npos) << err.str();
    EXPECT_NE(err.str().find("udp datagrams dropped 3"), std::string::npos) << err.str();
    std::vector<float> xs;
    for (const auto& f : board.received())
        if (f.which_payload == magmpc_link_Frame_pose_tag) xs.push_back(f.payload.pose.x);
    EXPECT_EQ(xs, (std::vector<float>{1, 2}));
}

// Beyond loopback the bridge refuses to start without an allow-list, and names the option; a malformed
// address is a usage error too. Nothing is opened in either case.
TEST(Bridge, UdpBeyondLoopbackNeedsAnAllowList) {
    link::BridgeOptions o;
    o.port = "/nonexistent/device";
    o.udp_port = 47234;
    o.udp_bind = "0.0.0.0";
    std::ostringstream out, err;
    EXPECT_EQ(link::run_bridge(o, out, err), link::kBridgeUsage);
    EXPECT_NE(err.str().find("--udp-bind 0.0.0.0 listens beyond this machine"), std::string::npos) << err.str();
    EXPECT_NE(err.str().find("--udp-allow"), std::string::npos) << err.str();
    o.udp_bind = "127.0.0.1";
    o.udp_allow = {"10.0.0"};
    std::ostringstream err2;
    EXPECT_EQ(link::run_bridge(o, out, err2), link::kBridgeUsage);
    EXPECT_NE(err2.str().find("--udp-allow 10.0.0: not an IPv4 address"), std::string::npos) << err2.str();
}

// A fault the board reports is named at once, by the protocol's names, once per fresh bit.
TEST(Bridge, ReportsTheBoardsFaultsByNameAtOnce) {
    Pty pty;
    FakeBoard board(pty);
    link::BridgeOptions o;
    o.port = pty.name;
    o.duration_s = 0.8;
    int never[2];
    ASSERT_EQ(::pipe(never), 0);  // an input that stays open and silent
    o.input_fd = never[0];
    std::ostringstream out, err;
    std::thread faults([&] {
        std::this_thread::sleep_for(300ms);
        board.faults = magmpc_link_Fault_FAULT_POSE_TIMEOUT;
        std::this_thread::sleep_for(200ms);
        board.faults = magmpc_link_Fault_FAULT_POSE_TIMEOUT | magmpc_link_Fault_FAULT_COILS;
    });
    EXPECT_EQ(link::run_bridge(o, out, err), link::kBridgeOk) << err.str();
    faults.join();
    board.stop();
    ::close(never[0]);
    ::close(never[1]);
    const std::string e = err.str();
    EXPECT_NE(e.find("the board reports FAULT_POSE_TIMEOUT at board time"), std::string::npos) << e;
    EXPECT_NE(e.find("the board reports FAULT_COILS at board time"), std::string::npos) << e;
    EXPECT_EQ(e.find("FAULT_POSE_TIMEOUT|FAULT_COILS"), std::string::npos) << "an old bit named again:\n" << e;
}

TEST(Bridge, PosesFromUdpStampedWithTheBoardsClock) {
    Pty pty;
    FakeBoard board(pty);
    link::BridgeOptions o;
    o.port = pty.name;
    o.udp_port = 47231;
    o.stamp = link::StampMode::now;
    o.duration_s = 0.8;
    std::ostringstream out, err;
    link::BridgeStats stats;
    std::thread sender([&] {
        std::this_thread::sleep_for(300ms);  // the bridge has heard the board by now
        const int s = ::socket(AF_INET, SOCK_DGRAM, 0);
        sockaddr_in a{};
        a.sin_family = AF_INET;
        a.sin_port = htons(47231);
        a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
        for (int i = 0; i < 5; ++i) {
            const std::string msg = "0 " + std::to_string(i) + " 2 0.5\n";  // the stamp is replaced ('now')
            ::sendto(s, msg.data(), msg.size(), 0, reinterpret_cast<sockaddr*>(&a), sizeof a);
            std::this_thread::sleep_for(50ms);
        }
        const std::string two = "0 10 2 0.5\n0 11 2 0.5\n";  // two lines in one datagram
        ::sendto(s, two.data(), two.size(), 0, reinterpret_cast<sockaddr*>(&a), sizeof a);
        ::close(s);
    });
    EXPECT_EQ(link::run_bridge(o, out, err, &stats), link::kBridgeOk) << err.str();
    sender.join();
    std::this_thread::sleep_for(50ms);
    board.stop();
    EXPECT_EQ(stats.poses_sent, 7u);
    std::vector<float> xs;
    std::vector<std::uint32_t> stamps;
    for (const auto& f : board.received())
        if (f.which_payload == magmpc_link_Frame_pose_tag) {
            xs.push_back(f.payload.pose.x);
            stamps.push_back(f.payload.pose.stamp_ms);
        }
    EXPECT_EQ(xs, (std::vector<float>{0, 1, 2, 3, 4, 10, 11}));
    // the fake board's clock starts at 1000 ms and advances 20 ms per 20 ms frame: 'now' stamps follow it
    ASSERT_EQ(stamps.size(), 7u);
    EXPECT_GE(stamps[0], 1000u + 200u);
    for (std::size_t i = 1; i < stamps.size(); ++i) EXPECT_GE(stamps[i], stamps[i - 1]);
    EXPECT_GE(stamps[4] - stamps[0], 150u);  // sent at least 4 × 50 ms apart
}

TEST(Bridge, AReplayWithAPortSendsTheRecordedHostFramesAgain) {
    const fs::path rec = fs::temp_directory_path() / ("magmpc_rec2_" + std::to_string(::getpid()) + ".jsonl");
    {
        std::ofstream r(rec);
        r << R"({"t_ms": 0, "dir": "in", "line": "0 1 2 3"})" << "\n";
        const auto w1 = link::encode(link::pose(500, 1, 2, 3), 7), w2 = link::encode(link::arm(true), 8);
        auto hexs = [](const std::vector<std::uint8_t>& w) {
            std::string h;
            char b[3];
            for (auto c : w) {
                std::snprintf(b, sizeof b, "%02x", c);
                h += b;
            }
            return h;
        };
        r << R"({"t_ms": 10, "dir": "tx", "hex": ")" << hexs(w1) << "\"}\n";
        r << R"({"t_ms": 20, "dir": "rx", "hex": "00"})" << "\n";
        r << R"({"t_ms": 150, "dir": "tx", "hex": ")" << hexs(w2) << "\"}\n";
    }
    Pty pty;
    FakeBoard board(pty);
    link::BridgeOptions o;
    o.port = pty.name;
    o.replay_file = rec.string();
    o.linger_ms = 100;
    std::ostringstream out, err;
    link::BridgeStats stats;
    EXPECT_EQ(link::run_bridge(o, out, err, &stats), link::kBridgeOk) << err.str();
    std::this_thread::sleep_for(50ms);
    board.stop();
    const auto got = board.received();
    ASSERT_EQ(got.size(), 2u);
    EXPECT_EQ(got[0].which_payload, magmpc_link_Frame_pose_tag);
    EXPECT_EQ(got[0].seq, 7u);  // the recorded bytes as they were
    EXPECT_EQ(got[0].payload.pose.stamp_ms, 500u);
    EXPECT_EQ(got[1].which_payload, magmpc_link_Frame_arm_tag);
    EXPECT_EQ(stats.frames_sent, 2u);
    fs::remove(rec);
}

}  // namespace
