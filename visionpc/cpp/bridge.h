// magmpc::link::run_bridge — the vision PC's bridge to the coil driver board: poses in (CSV lines on
// standard input or UDP datagrams), the reference and obstacles uploaded, arm/disarm, telemetry out (CSV or
// JSON lines), everything on the wire recorded for replay and plots. `magmpc-link run` is its CLI; the
// Python package (visionpc/python/magmpc_link) implements the same bridge and the same record format.
#pragma once

#include <array>
#include <cstdint>
#include <iosfwd>
#include <optional>
#include <string>
#include <vector>

#include "link.h"

namespace magmpc::link {

/// Where a pose's stamp comes from: the board's clock as given on the line (board), the host's monotonic
/// clock in ms converted with the offset learnt from telemetry (host), or the estimated board time when the
/// line arrives (now: for trackers that do not know their exposure time).
enum class StampMode { board, host, now };
enum class OutputFormat { csv, json };

struct BridgeOptions {
    std::string port;                  // serial device (or pty); empty with replay: print the record
    unsigned baud = 115200;
    int input_fd = 0;                  // pose lines from this descriptor (standard input)
    int udp_port = -1;                 // ≥ 0: poses from UDP datagrams on this port instead
    std::string udp_bind = "127.0.0.1";  // the IPv4 address it listens on: loopback, only this machine, by default
    std::vector<std::string> udp_allow;  // senders accepted (IPv4); needed to listen beyond loopback, where a
                                         // datagram from anyone else is dropped and counted
    std::string reference_file;        // CSV `x y theta` per line, samples at the MPC's T_s
    std::string obstacles_file;        // CSV `x y radius` per line
    bool arm = false;                  // arm once the reference is uploaded (and disarm on the way out)
    StampMode stamp = StampMode::board;
    OutputFormat format = OutputFormat::csv;
    std::string record_file;           // JSON lines: every line in, every frame out and in, host time
    std::string replay_file;           // a record: with a port, its host frames are sent again at their times
    double duration_s = 0;             // stop after this long (0: when the input ends, after linger_ms)
    int linger_ms = 500;               // after the input ends: keep printing telemetry this long
    int wait_board_ms = 5000;          // the board must send a frame within this time
    std::optional<std::uint32_t> pose_timeout_ms, replan_period_ms, telemetry_period_ms;
};

/// Summary of a run (also printed on the error stream at the end).
struct BridgeStats {
    std::uint64_t poses_sent = 0, frames_sent = 0, frames_received = 0, telemetry = 0, rejected_from_board = 0;
    std::uint64_t bad_input_lines = 0;
    std::uint64_t udp_dropped = 0;        // datagrams from a sender not in udp_allow
    std::vector<double> pose_latency_us;  // line complete → bytes written to the device
    std::uint32_t board_rejected = 0;     // the board's own count of rejected frames (last telemetry)
};

/// Exit statuses of the bridge.
enum BridgeExit { kBridgeOk = 0, kBridgeUsage = 2, kBridgeBoard = 3, kBridgeDeviceGone = 4 };

/// Runs the bridge until the input ends (plus linger), the duration elapses, SIGINT/SIGTERM, or an error.
/// Telemetry goes to `out`, messages and the summary to `err`. Returns a BridgeExit.
int run_bridge(const BridgeOptions& options, std::ostream& out, std::ostream& err, BridgeStats* stats = nullptr);

/// One pose line `stamp_ms x y theta` (commas or blanks); false with `why` set when it does not parse.
bool parse_pose_line(const std::string& line, std::uint32_t& stamp_ms, std::array<float, 3>& pose, std::string& why);
/// A CSV file of rows of three finite numbers (reference samples or obstacles); throws std::runtime_error
/// naming FILE:LINE and the field on a bad row.
std::vector<std::array<float, 3>> read_triples(const std::string& path, const char* what, const char* const names[3]);

/// The header and one row of the CSV telemetry output (the Python bridge prints the same columns).
std::string telemetry_csv_header();
std::string telemetry_csv(const Frame& telemetry);

/// A recorded run: the frames each way and the input lines, with host times.
struct RecordEntry {
    double t_ms = 0;
    std::string dir;                 // "tx" (host → board), "rx" (board → host), "in" (an input line)
    std::vector<std::uint8_t> wire;  // tx / rx: the frame's wire bytes
    std::string line;                // in: the line
};
std::vector<RecordEntry> read_record(const std::string& path);

/// PNG of a recorded run with gnuplot: trajectory (poses) against the reference and the tracking error, the
/// command in force (v, ω), the coil currents' envelope, the field, the solve's instructions and status and each
/// fault bit by name over board time; the gnuplot script kept beside it as PNG.gp. Throws std::runtime_error
/// when gnuplot fails.
void plot_record(const std::string& record, const std::string& png);

}  // namespace magmpc::link
