// magmpc-link: the board protocol from the command line (the vision PC's side).
//   magmpc-link run --port DEV [--baud N] [--reference F] [--obstacles F] [--arm] ...
//                                             poses in (stdin CSV `stamp_ms x y theta`, or --udp PORT),
//                                             telemetry out (CSV or JSON lines), --record / --replay
//   magmpc-link plot RECORD --out run.png     trajectory, currents, field, solve time, faults (gnuplot)
//   magmpc-link qemu ELF                      the firmware in QEMU on a pty: prints the device, runs until killed
//   magmpc-link decode < capture.bin          one JSON line per frame on stdout, rejected-frame counts on stderr
//   magmpc-link encode pose STAMP X Y THETA   wire bytes of one frame on stdout (also: arm 0|1, reference, ...)
#include <CLI/CLI.hpp>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <iostream>
#include <iterator>

#include "bridge.h"
#include "link.h"
#include "qemu_board.h"

namespace {

volatile sig_atomic_t g_quit = 0;
void on_quit(int) { g_quit = 1; }

float number(const std::string& s) {
    std::size_t used = 0;
    const float v = std::stof(s, &used);
    if (used != s.size()) throw std::invalid_argument("not a number: " + s);
    return v;
}

}  // namespace

int main(int argc, char** argv) {
    namespace link = magmpc::link;
    CLI::App app{"magmpc-link: the vision PC's side of the magmpc coil driver protocol"};
    app.require_subcommand(1);

    auto* run = app.add_subcommand("run", "bridge: poses to the board, telemetry from it");
    link::BridgeOptions o;
    std::string stamp = "board", format = "csv";
    std::uint32_t timeout_ms = 0, replan_ms = 0, telemetry_ms = 0;
    run->add_option("--port", o.port, "serial device (/dev/ttyUSB0, a pty)");
    run->add_option("--baud", o.baud, "baud rate")->capture_default_str();
    run->add_option("--udp", o.udp_port, "poses from UDP datagrams on this port instead of stdin")->check(CLI::Range(0, 65535));
    run->add_option("--udp-bind", o.udp_bind, "the IPv4 address the UDP input listens on (loopback: this machine only)")
        ->capture_default_str();
    run->add_option("--udp-allow", o.udp_allow,
                    "a sender the UDP input accepts (repeat for more); needed beyond loopback, others are dropped");
    run->add_option("--reference", o.reference_file, "reference CSV: x y theta per line, at the MPC's sample time");
    run->add_option("--obstacles", o.obstacles_file, "obstacles CSV: x y radius per line");
    run->add_flag("--arm", o.arm, "arm after the upload (disarm on exit)");
    run->add_option("--stamp", stamp, "pose stamps: board (board ms), host (host monotonic ms), now")
        ->check(CLI::IsMember({"board", "host", "now"}))->capture_default_str();
    run->add_option("--format", format, "telemetry as csv or json lines")->check(CLI::IsMember({"csv", "json"}))->capture_default_str();
    run->add_option("--record", o.record_file, "record every line and frame (JSON lines)");
    run->add_option("--replay", o.replay_file, "a record: its host frames sent again (with --port), or its telemetry printed");
    run->add_option("--duration", o.duration_s, "stop after this many seconds");
    run->add_option("--linger-ms", o.linger_ms, "after the input ends, keep reading this long")->capture_default_str();
    run->add_option("--wait-board-ms", o.wait_board_ms, "the board must answer within this time")->capture_default_str();
    auto* t_opt = run->add_option("--pose-timeout-ms", timeout_ms, "the board's pose timeout");
    auto* r_opt = run->add_option("--replan-period-ms", replan_ms, "the board's replan period");
    auto* y_opt = run->add_option("--telemetry-period-ms", telemetry_ms, "the board's telemetry period");

    auto* plot = app.add_subcommand("plot", "PNG of a recorded run (gnuplot)");
    std::string record, png;
    plot->add_option("record", record, "a record made with run --record")->required();
    plot->add_option("--out", png, "PNG file")->required();

    auto* qemu = app.add_subcommand("qemu", "run a firmware ELF in QEMU with its serial port on a pty");
    std::string elf, log = "qemu-board.log";
    qemu->add_option("elf", elf, "firmware ELF")->required();
    qemu->add_option("--log", log, "QEMU's messages")->capture_default_str();

    auto* decode = app.add_subcommand("decode", "decode a byte stream from stdin");
    auto* encode = app.add_subcommand("encode", "encode one frame to stdout");
    std::vector<std::string> words;
    std::uint32_t seq = 0;
    encode->add_option("message", words, "pose STAMP X Y THETA | arm 0|1 | reference FIRST RESTART X Y TH ... | obstacles X Y R ... | moving-obstacles STAMP X Y R VX VY GROWTH ...")
        ->required();
    encode->add_option("--seq", seq, "sequence number");
    CLI11_PARSE(app, argc, argv);
    try {
        if (run->parsed()) {
            o.stamp = stamp == "host" ? link::StampMode::host : stamp == "now" ? link::StampMode::now : link::StampMode::board;
            o.format = format == "json" ? link::OutputFormat::json : link::OutputFormat::csv;
            if (t_opt->count()) o.pose_timeout_ms = timeout_ms;
            if (r_opt->count()) o.replan_period_ms = replan_ms;
            if (y_opt->count()) o.telemetry_period_ms = telemetry_ms;
            return link::run_bridge(o, std::cout, std::cerr);
        }
        if (plot->parsed()) {
            link::plot_record(record, png);
            std::cerr << "magmpc-link: wrote " << png << "\n";
            return 0;
        }
        if (qemu->parsed()) {
            signal(SIGINT, on_quit);
            signal(SIGTERM, on_quit);
            signal(SIGCHLD, on_quit);  // QEMU gone: so is the board
            link::QemuPtyBoard board(elf, log);
            std::cout << board.device() << std::endl;
            while (!g_quit) pause();
            int status = 0;
            if (waitpid(board.pid(), &status, WNOHANG) == board.pid()) {
                std::cerr << "magmpc-link: QEMU exited (see " << log << ")\n";
                return 1;
            }
            return 0;
        }
        if (decode->parsed()) {
            const std::vector<std::uint8_t> bytes{std::istreambuf_iterator<char>(std::cin), std::istreambuf_iterator<char>()};
            link::Receiver rx;
            for (const auto& f : rx.push(bytes)) std::cout << link::to_json(f) << "\n";
            std::cerr << "rejected frames: " << rx.rejected();
            for (int k = 1; k <= MAGMPC_LINK_ERROR_KINDS; ++k) {
                const auto kind = static_cast<magmpc_link_event>(-k);
                if (rx.rejected(kind)) std::cerr << " " << link::reject_name(kind) << "=" << rx.rejected(kind);
            }
            std::cerr << "\n";
            return rx.rejected() == 0 ? 0 : 3;
        }
        link::Frame f;
        if (words.size() == 5 && words[0] == "pose") {
            f = link::pose(static_cast<std::uint32_t>(std::stoul(words[1])), number(words[2]), number(words[3]), number(words[4]));
        } else if (words.size() == 2 && words[0] == "arm") {
            f = link::arm(words[1] == "1");
        } else if (words.size() >= 3 && words[0] == "reference" && (words.size() - 3) % 3 == 0) {
            std::vector<std::array<float, 3>> s;
            for (std::size_t i = 3; i < words.size(); i += 3) s.push_back({number(words[i]), number(words[i + 1]), number(words[i + 2])});
            f = link::reference(static_cast<std::uint32_t>(std::stoul(words[1])), s, words[2] == "1");
        } else if (words.size() >= 1 && words[0] == "obstacles" && (words.size() - 1) % 3 == 0) {
            std::vector<std::array<float, 3>> d;
            for (std::size_t i = 1; i < words.size(); i += 3) d.push_back({number(words[i]), number(words[i + 1]), number(words[i + 2])});
            f = link::obstacles(d);
        } else if (words.size() >= 2 && words[0] == "moving-obstacles" && (words.size() - 2) % 6 == 0) {
            std::vector<std::array<float, 6>> d;
            for (std::size_t i = 2; i < words.size(); i += 6)
                d.push_back({number(words[i]), number(words[i + 1]), number(words[i + 2]), number(words[i + 3]), number(words[i + 4]),
                             number(words[i + 5])});
            f = link::moving_obstacles(d, static_cast<std::uint32_t>(std::stoul(words[1])));
        } else if (words.size() == 4 && words[0] == "params") {
            f = link::params(static_cast<std::uint32_t>(std::stoul(words[1])), static_cast<std::uint32_t>(std::stoul(words[2])),
                             static_cast<std::uint32_t>(std::stoul(words[3])));
        } else {
            throw std::invalid_argument("unknown message (pose STAMP X Y THETA | arm 0|1 | reference FIRST RESTART X Y TH ... | "
                                        "obstacles X Y R ... | moving-obstacles STAMP X Y R VX VY GROWTH ... | params TIMEOUT REPLAN TELEMETRY)");
        }
        const auto wire = link::encode(f, seq);
        std::fwrite(wire.data(), 1, wire.size(), stdout);
    } catch (const std::exception& e) {
        std::cerr << "magmpc-link: " << e.what() << "\n";
        return 2;
    }
    return 0;
}
