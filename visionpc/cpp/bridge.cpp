#include "bridge.h"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <poll.h>
#include <signal.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <deque>
#include <functional>
#include <fstream>
#include <iomanip>
#include <limits>
#include <nlohmann/json.hpp>
#include <ostream>
#include <sstream>

#include "board_clock.h"
#include "serial_port.h"

namespace magmpc::link {

namespace {

volatile sig_atomic_t g_stop = 0;
void on_signal(int) { g_stop = 1; }

double host_ms() {
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

std::vector<std::string> split_fields(const std::string& line) {
    std::vector<std::string> out;
    std::string cur;
    for (char c : line) {
        if (c == ',' || c == ' ' || c == '\t' || c == ';' || c == '\r') {
            if (!cur.empty()) out.push_back(cur);
            cur.clear();
        } else {
            cur.push_back(c);
        }
    }
    if (!cur.empty()) out.push_back(cur);
    return out;
}

bool parse_float(const std::string& s, float& v) {
    char* end = nullptr;
    errno = 0;
    const double d = std::strtod(s.c_str(), &end);
    if (end == s.c_str() || *end != '\0' || errno == ERANGE || !std::isfinite(d) ||
        std::fabs(d) > static_cast<double>(std::numeric_limits<float>::max()))
        return false;
    v = static_cast<float>(d);
    return true;
}

std::string hex(const std::vector<std::uint8_t>& b) {
    static const char* digits = "0123456789abcdef";
    std::string s;
    s.reserve(2 * b.size());
    for (auto c : b) {
        s.push_back(digits[c >> 4]);
        s.push_back(digits[c & 15]);
    }
    return s;
}

std::vector<std::uint8_t> unhex(const std::string& s, const std::string& where) {
    if (s.size() % 2) throw std::runtime_error(where + ": field 'hex' has an odd number of digits");
    std::vector<std::uint8_t> b(s.size() / 2);
    for (std::size_t i = 0; i < b.size(); ++i) {
        unsigned v = 0;
        for (int k = 0; k < 2; ++k) {
            const char c = s[2 * i + static_cast<std::size_t>(k)];
            const int d = c >= '0' && c <= '9' ? c - '0' : c >= 'a' && c <= 'f' ? c - 'a' + 10 : c >= 'A' && c <= 'F' ? c - 'A' + 10 : -1;
            if (d < 0) throw std::runtime_error(where + ": field 'hex' is not hexadecimal");
            v = v * 16 + static_cast<unsigned>(d);
        }
        b[i] = static_cast<std::uint8_t>(v);
    }
    return b;
}

class Recorder {
public:
    explicit Recorder(const std::string& path) {
        if (path.empty()) return;
        out_.open(path, std::ios::trunc);
        if (!out_) throw std::runtime_error("cannot write the record " + path);
    }
    void frame(double t, const char* dir, const std::vector<std::uint8_t>& wire) {
        if (!out_.is_open()) return;
        out_ << nlohmann::json{{"t_ms", t}, {"dir", dir}, {"hex", hex(wire)}}.dump() << '\n';
    }
    void line(double t, const std::string& l) {
        if (!out_.is_open()) return;
        out_ << nlohmann::json{{"t_ms", t}, {"dir", "in"}, {"line", l}}.dump() << '\n';
    }
    void flush() {
        if (out_.is_open()) out_.flush();
    }

private:
    std::ofstream out_;
};

double median(std::vector<double> v) {
    if (v.empty()) return 0;
    std::sort(v.begin(), v.end());
    return v.size() % 2 ? v[v.size() / 2] : 0.5 * (v[v.size() / 2 - 1] + v[v.size() / 2]);
}

void print_stats(std::ostream& err, const BridgeStats& s, const Receiver& rx) {
    err << "magmpc-link: poses sent " << s.poses_sent << ", frames sent " << s.frames_sent << ", frames received "
        << s.frames_received << " (telemetry " << s.telemetry << "), rejected from the board " << s.rejected_from_board;
    if (s.rejected_from_board) {
        err << " (";
        bool first = true;
        for (int k = 1; k <= MAGMPC_LINK_ERROR_KINDS; ++k) {
            const auto kind = static_cast<magmpc_link_event>(-k);
            if (rx.rejected(kind) == 0) continue;
            err << (first ? "" : ", ") << reject_name(kind) << " " << rx.rejected(kind);
            first = false;
        }
        err << ")";
    }
    err << ", bad input lines " << s.bad_input_lines << ", board's rejected count " << s.board_rejected;
    if (s.udp_dropped) err << ", udp datagrams dropped " << s.udp_dropped;
    if (!s.pose_latency_us.empty())
        err << ", pose latency median " << std::fixed << std::setprecision(1) << median(s.pose_latency_us) << " us max "
            << *std::max_element(s.pose_latency_us.begin(), s.pose_latency_us.end()) << " us";
    err << "\n";
}

}  // namespace

bool parse_pose_line(const std::string& line, std::uint32_t& stamp_ms, std::array<float, 3>& pose, std::string& why) {
    const auto f = split_fields(line);
    if (f.size() != 4) {
        why = "expected 4 fields 'stamp_ms x y theta', got " + std::to_string(f.size());
        return false;
    }
    char* end = nullptr;
    errno = 0;
    const unsigned long long stamp = std::strtoull(f[0].c_str(), &end, 10);
    if (f[0][0] == '-' || end == f[0].c_str() || *end != '\0' || errno == ERANGE || stamp > 0xffffffffull) {
        why = "field 'stamp_ms' is not a whole number of ms in [0, 2^32): '" + f[0] + "'";
        return false;
    }
    static const char* names[3] = {"x", "y", "theta"};
    for (int i = 0; i < 3; ++i)
        if (!parse_float(f[static_cast<std::size_t>(i) + 1], pose[static_cast<std::size_t>(i)])) {
            why = std::string("field '") + names[i] + "' is not a finite number: '" + f[static_cast<std::size_t>(i) + 1] + "'";
            return false;
        }
    stamp_ms = static_cast<std::uint32_t>(stamp);
    return true;
}

std::vector<std::array<float, 3>> read_triples(const std::string& path, const char* what, const char* const names[3]) {
    std::ifstream in(path);
    if (!in) throw std::runtime_error(path + ": cannot read the " + what + " file");
    std::vector<std::array<float, 3>> rows;
    std::string line;
    for (int n = 1; std::getline(in, line); ++n) {
        const auto hash = line.find('#');
        if (hash != std::string::npos) line.resize(hash);
        const auto f = split_fields(line);
        if (f.empty() || f[0] == names[0]) continue;  // blank, comment or header
        const std::string where = path + ":" + std::to_string(n);
        if (f.size() != 3)
            throw std::runtime_error(where + ": a " + what + " row has 3 fields '" + names[0] + " " + names[1] + " " + names[2] +
                                     "', this one " + std::to_string(f.size()));
        std::array<float, 3> r{};
        for (std::size_t i = 0; i < 3; ++i)
            if (!parse_float(f[i], r[i]))
                throw std::runtime_error(where + ": field '" + names[i] + "' is not a finite number: '" + f[i] + "'");
        rows.push_back(r);
    }
    return rows;
}

std::string telemetry_csv_header() {
    std::string h = "time_ms,armed,faults,mpc_status,iterations,solve_instructions,v,omega,replans,rejected_frames,"
                    "missed_ticks,reference_available,frequency,amplitude,slip_scale,field_x,field_y,field_z";
    for (int e = 0; e < 8; ++e) h += ",i" + std::to_string(e);
    return h;
}

std::string telemetry_csv(const Frame& f) {
    const auto& t = f.payload.telemetry;
    std::ostringstream s;
    s << std::setprecision(9) << t.time_ms << ',' << (t.armed ? 1 : 0) << ',' << t.faults << ',' << t.mpc_status << ','
      << t.iterations << ',' << t.solve_instructions << ',' << t.v << ',' << t.omega << ',' << t.replans << ','
      << t.rejected_frames << ',' << t.missed_ticks << ',' << t.reference_available << ',' << t.frequency << ','
      << t.amplitude << ',' << t.slip_scale;
    for (std::size_t i = 0; i < 3; ++i) s << ',' << (i < t.field_count ? t.field[i] : 0.0f);
    for (std::size_t e = 0; e < 8; ++e) s << ',' << (e < t.currents_count ? t.currents[e] : 0.0f);
    return s.str();
}

std::vector<RecordEntry> read_record(const std::string& path) {
    std::ifstream in(path);
    if (!in) throw std::runtime_error(path + ": cannot read the record");
    std::vector<RecordEntry> out;
    std::string line;
    for (int n = 1; std::getline(in, line); ++n) {
        if (line.empty()) continue;
        const std::string where = path + ":" + std::to_string(n);
        nlohmann::json j;
        try {
            j = nlohmann::json::parse(line);
        } catch (const std::exception& e) {
            throw std::runtime_error(where + ": not a JSON line (" + std::string(e.what()) + ")");
        }
        RecordEntry r;
        if (!j.is_object() || !j.contains("t_ms") || !j["t_ms"].is_number())
            throw std::runtime_error(where + ": field 't_ms' missing or not a number");
        if (!j.contains("dir") || !j["dir"].is_string()) throw std::runtime_error(where + ": field 'dir' missing");
        r.t_ms = j["t_ms"].get<double>();
        r.dir = j["dir"].get<std::string>();
        if (r.dir == "in") {
            if (!j.contains("line") || !j["line"].is_string()) throw std::runtime_error(where + ": field 'line' missing");
            r.line = j["line"].get<std::string>();
        } else if (r.dir == "tx" || r.dir == "rx") {
            if (!j.contains("hex") || !j["hex"].is_string()) throw std::runtime_error(where + ": field 'hex' missing");
            r.wire = unhex(j["hex"].get<std::string>(), where);
        } else {
            throw std::runtime_error(where + ": field 'dir' is '" + r.dir + "', expected tx, rx or in");
        }
        out.push_back(std::move(r));
    }
    return out;
}

namespace {

/// The UDP input's network face: its address and the senders it accepts, checked before anything is opened.
struct UdpFace {
    in_addr_t bind = 0;                // network order
    std::vector<in_addr_t> allow;      // empty: any sender (loopback only)
};

in_addr_t ipv4(const std::string& text, const char* option) {
    in_addr a{};
    if (::inet_pton(AF_INET, text.c_str(), &a) != 1)
        throw std::runtime_error(std::string(option) + " " + text + ": not an IPv4 address");
    return a.s_addr;
}

UdpFace udp_face(const BridgeOptions& o) {
    UdpFace f;
    f.bind = ipv4(o.udp_bind, "--udp-bind");
    for (const auto& a : o.udp_allow) f.allow.push_back(ipv4(a, "--udp-allow"));
    const bool loopback = (ntohl(f.bind) >> 24) == 127;
    if (!loopback && f.allow.empty())
        throw std::runtime_error("--udp-bind " + o.udp_bind + " listens beyond this machine: anyone who can reach it "
                                 "could steer the coils; name the senders with --udp-allow");
    return f;
}

}  // namespace

int run_bridge(const BridgeOptions& o, std::ostream& out, std::ostream& err, BridgeStats* stats_out) {
    BridgeStats stats;
    Receiver rx;
    auto emit = [&](const Frame& f) {
        if (f.which_payload != magmpc_link_Frame_telemetry_tag) return;
        ++stats.telemetry;
        stats.board_rejected = f.payload.telemetry.rejected_frames;
        if (o.format == OutputFormat::json) out << to_json(f) << '\n';
        else out << telemetry_csv(f) << '\n';
        out.flush();
    };
    if (o.format == OutputFormat::csv) out << telemetry_csv_header() << '\n';

    std::vector<RecordEntry> replay;
    std::vector<std::array<float, 3>> reference_rows, obstacle_rows;
    UdpFace face;
    try {
        if (o.udp_port >= 0) face = udp_face(o);
        if (!o.replay_file.empty()) replay = read_record(o.replay_file);
        static const char* const ref_names[3] = {"x", "y", "theta"};
        static const char* const obs_names[3] = {"x", "y", "radius"};
        if (!o.reference_file.empty()) reference_rows = read_triples(o.reference_file, "reference", ref_names);
        if (!o.obstacles_file.empty()) obstacle_rows = read_triples(o.obstacles_file, "obstacles", obs_names);
        if (obstacle_rows.size() > sizeof(magmpc_link_Obstacles::obstacles) / sizeof(magmpc_link_Obstacle))
            throw std::runtime_error(o.obstacles_file + ": more obstacles than a frame carries (" +
                                     std::to_string(sizeof(magmpc_link_Obstacles::obstacles) / sizeof(magmpc_link_Obstacle)) + ")");
    } catch (const std::exception& e) {
        err << "magmpc-link: " << e.what() << "\n";
        return kBridgeUsage;
    }

    if (o.port.empty()) {  // a record printed: the telemetry it holds
        if (o.replay_file.empty()) {
            err << "magmpc-link: --port is required (or --replay FILE to print a record)\n";
            return kBridgeUsage;
        }
        for (const auto& r : replay)
            if (r.dir == "rx")
                for (const auto& f : rx.push(r.wire)) {
                    ++stats.frames_received;
                    emit(f);
                }
        stats.rejected_from_board = rx.rejected();
        print_stats(err, stats, rx);
        if (stats_out) *stats_out = stats;
        return kBridgeOk;
    }

    struct sigaction sa {};
    sa.sa_handler = on_signal;
    sigemptyset(&sa.sa_mask);
    struct sigaction old_int {}, old_term {};
    sigaction(SIGINT, &sa, &old_int);
    sigaction(SIGTERM, &sa, &old_term);
    g_stop = 0;
    struct RestoreSignals {
        struct sigaction i, t;
        ~RestoreSignals() {
            sigaction(SIGINT, &i, nullptr);
            sigaction(SIGTERM, &t, nullptr);
        }
    } restore{old_int, old_term};

    int status = kBridgeOk;
    int udp = -1;
    try {
        SerialPort port(o.port, o.baud);
        Recorder rec(o.record_file);
        const double t0 = host_ms();
        std::uint32_t seq = 1;
        BoardClock clock;  // the board's time from the telemetry's (board_clock.h): never ahead of the board
        auto send = [&](Frame f) {
            const auto wire = encode(f, seq++);
            port.write(wire);
            rec.frame(host_ms() - t0, "tx", wire);
            ++stats.frames_sent;
        };
        bool foreign_reported = false;
        std::function<void(const Frame&)> on_telemetry;
        auto receive = [&](int timeout_ms) {
            const auto bytes = port.read(timeout_ms);
            if (bytes.empty()) return;
            const double now = host_ms();
            rec.frame(now - t0, "rx", bytes);
            for (const auto& f : rx.push(bytes)) {
                ++stats.frames_received;
                if (f.which_payload == magmpc_link_Frame_ready_tag) {
                    err << "magmpc-link: board ready: firmware '" << f.payload.ready.firmware << "', protocol "
                        << f.payload.ready.protocol << "\n";
                    if (f.payload.ready.protocol != MAGMPC_LINK_VERSION) {
                        err << "magmpc-link: the board speaks protocol " << f.payload.ready.protocol << ", this bridge "
                            << MAGMPC_LINK_VERSION << "\n";
                        status = kBridgeBoard;
                    }
                }
                if (f.which_payload == magmpc_link_Frame_telemetry_tag) {
                    clock.observe(now - t0, static_cast<double>(f.payload.telemetry.time_ms));
                    if (on_telemetry) on_telemetry(f);
                }
                emit(f);
            }
            stats.rejected_from_board = rx.rejected();
            if (rx.foreign_version() != 0 && !foreign_reported) {
                foreign_reported = true;
                err << "magmpc-link: the board on " << o.port << " speaks protocol version " << rx.foreign_version()
                    << ", this bridge version " << MAGMPC_LINK_VERSION << ": not driving it\n";
                status = kBridgeBoard;
            }
        };

        // The board first: it must answer (ready or telemetry) before anything is sent.
        const double wait_until = host_ms() + o.wait_board_ms;
        while (stats.frames_received == 0 && status == kBridgeOk && !g_stop && host_ms() < wait_until) receive(20);
        if (status != kBridgeOk) throw std::runtime_error("board refused");
        if (stats.frames_received == 0 && !g_stop) {
            err << "magmpc-link: no frame from the board on " << o.port << " within " << o.wait_board_ms
                << " ms (powered? the right device and baud rate?)\n";
            status = kBridgeBoard;
            throw std::runtime_error("no board");
        }

        if (o.pose_timeout_ms || o.replan_period_ms || o.telemetry_period_ms) {
            Frame p = params(o.pose_timeout_ms.value_or(0), o.replan_period_ms.value_or(0), o.telemetry_period_ms.value_or(0));
            p.payload.params.has_pose_timeout_ms = o.pose_timeout_ms.has_value();
            p.payload.params.has_replan_period_ms = o.replan_period_ms.has_value();
            p.payload.params.has_telemetry_period_ms = o.telemetry_period_ms.has_value();
            send(p);
        }
        if (!o.obstacles_file.empty()) send(link::obstacles(obstacle_rows));
        constexpr std::size_t kSegment = sizeof(magmpc_link_ReferenceSegment::samples) / sizeof(magmpc_link_ReferenceSample);
        for (std::size_t first = 0; first < reference_rows.size(); first += kSegment) {
            const std::size_t n = std::min(kSegment, reference_rows.size() - first);
            send(link::reference(static_cast<std::uint32_t>(first),
                                 std::vector<std::array<float, 3>>(reference_rows.begin() + static_cast<std::ptrdiff_t>(first),
                                                                   reference_rows.begin() + static_cast<std::ptrdiff_t>(first + n)),
                                 first == 0));
            receive(0);
        }
        // Arming needs a pose the board finds younger than its timeout. The arm frame goes once telemetry says
        // the board has taken one of our poses (a serial device may hold the first bytes back, a pty until its
        // other side notices the connection), and again while the board reports itself disarmed.
        bool arm_wanted = o.arm;
        std::uint32_t first_pose_seq = 0, arm_tries = 0;
        double arm_sent_at = -1e9;
        std::uint32_t faults_seen = 0;
        on_telemetry = [&](const Frame& f) {
            const auto& t = f.payload.telemetry;
            // a fault or condition the board reports anew, at once and by its name (enum Fault)
            if (const std::uint32_t fresh = t.faults & ~faults_seen; fresh)
                err << "magmpc-link: the board reports " << fault_names(fresh) << " at board time " << t.time_ms << " ms\n";
            faults_seen = t.faults;
            if (!arm_wanted) return;
            if (t.armed) {
                arm_wanted = false;
                err << "magmpc-link: the board is armed\n";
                return;
            }
            if (first_pose_seq == 0 || t.last_seq < first_pose_seq || host_ms() - arm_sent_at < 300) return;
            if (arm_tries == 10) {
                err << "magmpc-link: the board did not arm after 10 tries (faults " << fault_names(t.faults)
                    << "): are the poses stamped in board time?\n";
                arm_wanted = false;
                return;
            }
            ++arm_tries;
            send(link::arm(true));
            arm_sent_at = host_ms();
        };

        // Input: stdin, a UDP socket, or the record's host frames.
        int in_fd = o.input_fd;
        if (!replay.empty()) {
            in_fd = -1;
        } else if (o.udp_port >= 0) {
            udp = ::socket(AF_INET, SOCK_DGRAM | SOCK_CLOEXEC, 0);
            sockaddr_in a{};
            a.sin_family = AF_INET;
            a.sin_addr.s_addr = face.bind;
            a.sin_port = htons(static_cast<std::uint16_t>(o.udp_port));
            if (udp < 0 || ::bind(udp, reinterpret_cast<sockaddr*>(&a), sizeof a) != 0)
                throw std::runtime_error("cannot listen on UDP " + o.udp_bind + ":" + std::to_string(o.udp_port) + ": " +
                                         std::strerror(errno));
            in_fd = udp;
        }
        std::string pending;
        std::uint64_t line_no = 0;
        double input_end = -1;  // host time the input ended
        std::size_t next_replay = 0;
        const double replay_t0 = host_ms();
        auto handle_line = [&](const std::string& raw, double t_line) {
            ++line_no;
            std::string line = raw;
            if (!line.empty() && line.back() == '\r') line.pop_back();
            rec.line(t_line - t0, line);
            const auto fields = split_fields(line);
            if (fields.empty() || line[line.find_first_not_of(" \t")] == '#' || fields[0] == "stamp_ms") return;
            std::uint32_t stamp = 0;
            std::array<float, 3> pose{};
            std::string why;
            if (!parse_pose_line(line, stamp, pose, why)) {
                ++stats.bad_input_lines;
                err << "magmpc-link: " << (udp >= 0 ? "udp" : "stdin") << ":" << line_no << ": " << why << " (line skipped)\n";
                return;
            }
            if (o.stamp == StampMode::host) stamp = clock.board_now(static_cast<double>(stamp) - t0);
            else if (o.stamp == StampMode::now) stamp = clock.board_now(t_line - t0);
            send(link::pose(stamp, pose[0], pose[1], pose[2]));
            ++stats.poses_sent;
            stats.pose_latency_us.push_back(1e3 * (host_ms() - t_line));
            if (first_pose_seq == 0) first_pose_seq = seq - 1;
        };

        while (!g_stop && status == kBridgeOk) {
            const double now = host_ms();
            if (o.duration_s > 0 && now - t0 >= 1e3 * o.duration_s) break;
            if (input_end >= 0 && o.duration_s <= 0 && now - input_end >= o.linger_ms) break;
            if (!replay.empty()) {
                while (next_replay < replay.size() && replay[next_replay].t_ms <= now - replay_t0) {
                    const auto& r = replay[next_replay++];
                    if (r.dir != "tx") continue;
                    port.write(r.wire);  // the recorded bytes as they were (their own sequence numbers)
                    rec.frame(host_ms() - t0, "tx", r.wire);
                    ++stats.frames_sent;
                }
                if (next_replay >= replay.size() && input_end < 0) input_end = host_ms();
            }
            pollfd p[2] = {{port.fd(), POLLIN, 0}, {in_fd, POLLIN, 0}};
            const nfds_t n = (in_fd >= 0 && input_end < 0) ? 2 : 1;
            const int r = ::poll(p, n, 20);
            if (r < 0 && errno != EINTR) throw std::runtime_error(std::string("poll: ") + std::strerror(errno));
            if (r <= 0) continue;
            if (p[0].revents) receive(0);
            if (n == 2 && p[1].revents) {
                char buf[4096];
                if (udp >= 0) {
                    sockaddr_in from{};
                    socklen_t from_len = sizeof from;
                    const ssize_t k = ::recvfrom(udp, buf, sizeof buf, 0, reinterpret_cast<sockaddr*>(&from), &from_len);
                    const bool allowed = face.allow.empty() || std::find(face.allow.begin(), face.allow.end(),
                                                                         from.sin_addr.s_addr) != face.allow.end();
                    if (k > 0 && !allowed) {
                        if (stats.udp_dropped++ == 0) {
                            char who[INET_ADDRSTRLEN] = "?";
                            ::inet_ntop(AF_INET, &from.sin_addr, who, sizeof who);
                            err << "magmpc-link: udp: a datagram from " << who << " dropped (not a sender of --udp-allow)\n";
                        }
                    } else if (k > 0) {
                        std::string d(buf, static_cast<std::size_t>(k));
                        std::istringstream lines(d);
                        for (std::string l; std::getline(lines, l);) handle_line(l, host_ms());
                    }
                } else {
                    const ssize_t k = ::read(in_fd, buf, sizeof buf);
                    if (k > 0) {
                        const double t_in = host_ms();
                        pending.append(buf, static_cast<std::size_t>(k));
                        for (std::size_t nl; (nl = pending.find('\n')) != std::string::npos;) {
                            handle_line(pending.substr(0, nl), t_in);
                            pending.erase(0, nl + 1);
                        }
                        if (pending.size() > 4096) {
                            ++stats.bad_input_lines;
                            err << "magmpc-link: stdin: a line longer than 4096 bytes (dropped)\n";
                            pending.clear();
                        }
                    } else if (k == 0 || (errno != EAGAIN && errno != EINTR)) {
                        if (!pending.empty()) handle_line(pending, host_ms());
                        pending.clear();
                        input_end = host_ms();
                    }
                }
            }
        }
        if (o.arm && status != kBridgeDeviceGone) {
            try {
                send(link::arm(false));
            } catch (const std::exception&) {
            }
        }
        rec.flush();
    } catch (const DeviceGone& e) {
        err << "magmpc-link: " << e.what() << "; the board's pose timeout takes over\n";
        status = kBridgeDeviceGone;
    } catch (const std::exception& e) {
        if (status == kBridgeOk) {
            err << "magmpc-link: " << e.what() << "\n";
            status = kBridgeBoard;
        }
    }
    if (udp >= 0) ::close(udp);
    print_stats(err, stats, rx);
    if (stats_out) *stats_out = stats;
    return status;
}

}  // namespace magmpc::link
