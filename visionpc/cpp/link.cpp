#include "link.h"

#include <iterator>

#include <array>
#include <cstring>
#include <nlohmann/json.hpp>
#include <stdexcept>

namespace magmpc::link {

namespace {

Frame empty(pb_size_t tag) {
    Frame f;
    std::memset(&f, 0, sizeof f);
    f.which_payload = tag;
    return f;
}

}  // namespace

Frame pose(std::uint32_t stamp_ms, float x, float y, float theta) {
    Frame f = empty(magmpc_link_Frame_pose_tag);
    f.payload.pose = {stamp_ms, x, y, theta};
    return f;
}

Frame reference(std::uint32_t first, const std::vector<std::array<float, 3>>& samples, bool restart) {
    Frame f = empty(magmpc_link_Frame_reference_tag);
    auto& r = f.payload.reference;
    if (samples.size() > sizeof r.samples / sizeof r.samples[0]) throw std::invalid_argument("too many samples in one segment");
    r.first_index = first;
    r.samples_count = static_cast<pb_size_t>(samples.size());
    for (std::size_t i = 0; i < samples.size(); ++i) r.samples[i] = {samples[i][0], samples[i][1], samples[i][2]};
    r.has_restart = restart;
    r.restart = restart;
    return f;
}

Frame moving_obstacles(const std::vector<std::array<float, 6>>& discs, std::uint32_t stamp_ms) {
    Frame f = empty(magmpc_link_Frame_obstacles_tag);
    auto& o = f.payload.obstacles;
    if (discs.size() > sizeof o.obstacles / sizeof o.obstacles[0]) throw std::invalid_argument("too many obstacles");
    o.obstacles_count = static_cast<pb_size_t>(discs.size());
    for (std::size_t i = 0; i < discs.size(); ++i) {
        const auto& d = discs[i];
        o.obstacles[i] = magmpc_link_Obstacle{d[0], d[1], d[2], true, d[3], true, d[4], true, d[5]};
    }
    o.has_stamp_ms = true;
    o.stamp_ms = stamp_ms;
    return f;
}

Frame obstacles(const std::vector<std::array<float, 3>>& discs) {
    Frame f = empty(magmpc_link_Frame_obstacles_tag);
    auto& o = f.payload.obstacles;
    if (discs.size() > sizeof o.obstacles / sizeof o.obstacles[0]) throw std::invalid_argument("too many obstacles");
    o.obstacles_count = static_cast<pb_size_t>(discs.size());
    for (std::size_t i = 0; i < discs.size(); ++i) o.obstacles[i] = magmpc_link_Obstacle{discs[i][0], discs[i][1], discs[i][2], false, 0, false, 0, false, 0};
    return f;
}

Frame arm(bool armed) {
    Frame f = empty(magmpc_link_Frame_arm_tag);
    f.payload.arm.armed = armed;
    return f;
}

Frame params(std::uint32_t pose_timeout_ms, std::uint32_t replan_period_ms, std::uint32_t telemetry_period_ms) {
    Frame f = empty(magmpc_link_Frame_params_tag);
    auto& p = f.payload.params;
    p.has_pose_timeout_ms = p.has_replan_period_ms = p.has_telemetry_period_ms = true;
    p.pose_timeout_ms = pose_timeout_ms;
    p.replan_period_ms = replan_period_ms;
    p.telemetry_period_ms = telemetry_period_ms;
    return f;
}

std::vector<std::uint8_t> encode(Frame frame, std::uint32_t seq) {
    std::vector<std::uint8_t> out(MAGMPC_LINK_MAX_WIRE);
    frame.seq = seq;
    const std::size_t n = magmpc_link_encode(&frame, out.data(), out.size());
    if (n == 0) throw std::runtime_error("magmpc::link: frame does not encode");
    out.resize(n);
    return out;
}

std::vector<Frame> Receiver::push(const std::uint8_t* data, std::size_t length) {
    std::vector<Frame> frames;
    Frame f;
    for (std::size_t i = 0; i < length; ++i) {
        const magmpc_link_event e = magmpc_link_rx_push(&rx_, data[i], &f);
        if (e == MAGMPC_LINK_FRAME) frames.push_back(f);
        else if (e < 0) {
            ++rejected_;
            ++by_kind_[static_cast<std::size_t>(-e - 1)];
            if (e == MAGMPC_LINK_ERR_VERSION) foreign_version_ = f.version;  // decoded: only the version differs
        }
    }
    return frames;
}

std::string fault_names(std::uint32_t faults) {
    if (faults == 0) return "none";
    std::string out;
    for (int bit = 0; bit < 32; ++bit) {
        const std::uint32_t b = 1u << bit;
        if (!(faults & b)) continue;
        const char* name = magmpc_link_Fault_name(static_cast<magmpc_link_Fault>(b));
        // nanopb names a value outside the enum "unknown"
        const std::string text = name && std::string(name) != "unknown" ? name : "bit " + std::to_string(bit);
        out += (out.empty() ? "" : "|") + text;
    }
    return out;
}

const char* reject_name(magmpc_link_event kind) {
    switch (kind) {
        case MAGMPC_LINK_ERR_OVERSIZE: return "oversize";
        case MAGMPC_LINK_ERR_COBS: return "cobs";
        case MAGMPC_LINK_ERR_SHORT: return "short";
        case MAGMPC_LINK_ERR_CRC: return "crc";
        case MAGMPC_LINK_ERR_DECODE: return "decode";
        case MAGMPC_LINK_ERR_VERSION: return "version";
        case MAGMPC_LINK_ERR_TYPE: return "type";
        default: return "none";
    }
}

const char* rejected_by_kind_name(std::size_t index) {
    static const char* const application[] = {"range", "direction", "future", "stale", "outlier"};
    if (index < MAGMPC_LINK_ERROR_KINDS) return reject_name(static_cast<magmpc_link_event>(-static_cast<int>(index) - 1));
    index -= MAGMPC_LINK_ERROR_KINDS;
    return index < std::size(application) ? application[index] : "?";
}

std::string to_json(const Frame& f) {
    nlohmann::ordered_json j = {{"version", f.version}, {"seq", f.seq}};
    switch (f.which_payload) {
        case magmpc_link_Frame_pose_tag:
            j["pose"] = {{"stamp_ms", f.payload.pose.stamp_ms}, {"x", f.payload.pose.x}, {"y", f.payload.pose.y}, {"theta", f.payload.pose.theta}};
            break;
        case magmpc_link_Frame_reference_tag: {
            const auto& r = f.payload.reference;
            nlohmann::ordered_json samples = nlohmann::ordered_json::array();
            for (pb_size_t i = 0; i < r.samples_count; ++i) samples.push_back({r.samples[i].x, r.samples[i].y, r.samples[i].theta});
            j["reference"] = {{"first_index", r.first_index}, {"samples", samples}, {"restart", r.has_restart && r.restart}};
            break;
        }
        case magmpc_link_Frame_obstacles_tag: {
            nlohmann::ordered_json discs = nlohmann::ordered_json::array();
            for (pb_size_t i = 0; i < f.payload.obstacles.obstacles_count; ++i) {
                const magmpc_link_Obstacle& d = f.payload.obstacles.obstacles[i];
                if (d.has_vx || d.has_vy || d.has_growth)  // moving: x, y, radius, vx, vy, growth
                    discs.push_back({d.x, d.y, d.radius, d.vx, d.vy, d.growth});
                else
                    discs.push_back({d.x, d.y, d.radius});
            }
            j["obstacles"] = discs;
            if (f.payload.obstacles.has_stamp_ms) j["obstacles_stamp_ms"] = f.payload.obstacles.stamp_ms;
            break;
        }
        case magmpc_link_Frame_arm_tag: j["arm"] = {{"armed", f.payload.arm.armed}}; break;
        case magmpc_link_Frame_params_tag: {
            const auto& p = f.payload.params;
            nlohmann::ordered_json q = nlohmann::ordered_json::object();
            if (p.has_pose_timeout_ms) q["pose_timeout_ms"] = p.pose_timeout_ms;
            if (p.has_replan_period_ms) q["replan_period_ms"] = p.replan_period_ms;
            if (p.has_telemetry_period_ms) q["telemetry_period_ms"] = p.telemetry_period_ms;
            j["params"] = q;
            break;
        }
        case magmpc_link_Frame_ready_tag:
            j["ready"] = {{"protocol", f.payload.ready.protocol}, {"firmware", std::string(f.payload.ready.firmware)}};
            break;
        case magmpc_link_Frame_telemetry_tag: {
            const auto& t = f.payload.telemetry;
            std::vector<float> currents(t.currents, t.currents + t.currents_count);
            j["telemetry"] = {{"time_ms", t.time_ms}, {"armed", t.armed}, {"faults", t.faults}, {"currents", currents},
                              {"mpc_status", t.mpc_status}, {"iterations", t.iterations},
                              {"solve_instructions", t.solve_instructions}, {"rejected_frames", t.rejected_frames},
                              {"reference_available", t.reference_available}, {"v", t.v}, {"omega", t.omega},
                              {"replans", t.replans}, {"missed_ticks", t.missed_ticks}, {"last_seq", t.last_seq},
                              {"field", std::vector<float>(t.field, t.field + t.field_count)},
                              {"primal_residual", t.primal_residual}, {"frequency", t.frequency},
                              {"amplitude", t.amplitude}, {"slip_scale", t.slip_scale},
                              {"replan_state", std::vector<float>(t.replan_state, t.replan_state + t.replan_state_count)},
                              {"replan_reference_ms", t.replan_reference_ms}, {"reference_start_ms", t.reference_start_ms}};
            break;
        }
        default: j["payload"] = nullptr;
    }
    return j.dump();
}

}  // namespace magmpc::link
