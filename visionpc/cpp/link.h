// magmpc::link — the host side of the board protocol (for a vision PC program): building frames,
// encoding them for the serial line, and receiving the board's frames from a byte stream.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

extern "C" {
#include "link_frame.h"
}

namespace magmpc::link {

using Frame = magmpc_link_Frame;

Frame pose(std::uint32_t stamp_ms, float x, float y, float theta);
/// Reference samples (x, y, θ) from index first; restart starts a new reference (first must be 0).
Frame reference(std::uint32_t first, const std::vector<std::array<float, 3>>& samples, bool restart);
Frame obstacles(const std::vector<std::array<float, 3>>& discs);
/// Obstacles that move: x, y, radius, vx, vy, growth each, where they are at the board time stamp_ms.
Frame moving_obstacles(const std::vector<std::array<float, 6>>& discs, std::uint32_t stamp_ms);
Frame arm(bool armed);
Frame params(std::uint32_t pose_timeout_ms, std::uint32_t replan_period_ms, std::uint32_t telemetry_period_ms);

/// Wire bytes of a frame (version and sequence number set here), delimiter included. Throws on overflow.
std::vector<std::uint8_t> encode(Frame frame, std::uint32_t seq);

/// Byte-stream receiver: frames out, every rejected frame counted by reason.
class Receiver {
public:
    Receiver() { magmpc_link_rx_init(&rx_); }
    /// Feeds bytes; returns the complete frames among them.
    std::vector<Frame> push(const std::uint8_t* data, std::size_t length);
    std::vector<Frame> push(const std::vector<std::uint8_t>& bytes) { return push(bytes.data(), bytes.size()); }
    std::uint64_t rejected() const { return rejected_; }
    std::uint64_t rejected(magmpc_link_event kind) const { return by_kind_[static_cast<std::size_t>(-kind - 1)]; }
    /// The version field of the last well-formed frame of another protocol version (0: none seen).
    std::uint32_t foreign_version() const { return foreign_version_; }

private:
    magmpc_link_rx rx_{};
    std::uint64_t rejected_ = 0;
    std::uint64_t by_kind_[MAGMPC_LINK_ERROR_KINDS] = {};
    std::uint32_t foreign_version_ = 0;
};

/// The fault and condition bits of Telemetry.faults by name, as the .proto's enum Fault spells them
/// ("FAULT_POSE_TIMEOUT|FAULT_COILS"; "none" for 0; an unknown bit as "bit N").
std::string fault_names(std::uint32_t faults);

/// The name of a rejection kind ("crc", "cobs", …) for messages and logs.
const char* reject_name(magmpc_link_event kind);

/// The name of entry `index` of Telemetry.rejected_by_kind: the link's kinds (reject_name, at −err − 1), then
/// the board application's ("range", "direction", "future", "stale", "outlier": firmware/app/app.h,
/// MAGMPC_APP_REJECT_*); "?" past them.
const char* rejected_by_kind_name(std::size_t index);

/// A frame as one line of JSON (for logs and the CLI).
std::string to_json(const Frame& frame);

}  // namespace magmpc::link
