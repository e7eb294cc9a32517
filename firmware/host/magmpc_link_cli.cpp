// magmpc-link: the board protocol from the command line.
//   magmpc-link decode < capture.bin            one JSON line per frame on stdout, rejected-frame counts on stderr
//   magmpc-link encode pose STAMP X Y THETA     wire bytes of one frame on stdout (also: arm 0|1)
#include <CLI/CLI.hpp>

#include <cstdio>
#include <iostream>
#include <iterator>

#include "link.h"

int main(int argc, char** argv) {
    CLI::App app{"magmpc-link: encode and decode frames of the magmpc coil driver protocol"};
    app.require_subcommand(1);
    auto* decode = app.add_subcommand("decode", "decode a byte stream from stdin");
    auto* encode = app.add_subcommand("encode", "encode one frame to stdout");
    std::vector<std::string> words;
    std::uint32_t seq = 0;
    encode->add_option("message", words, "pose STAMP X Y THETA | arm 0|1")->required();
    encode->add_option("--seq", seq, "sequence number");
    CLI11_PARSE(app, argc, argv);
    try {
        if (decode->parsed()) {
            const std::vector<std::uint8_t> bytes{std::istreambuf_iterator<char>(std::cin), std::istreambuf_iterator<char>()};
            magmpc::link::Receiver rx;
            for (const auto& f : rx.push(bytes)) std::cout << magmpc::link::to_json(f) << "\n";
            std::cerr << "rejected frames: " << rx.rejected() << "\n";
            return rx.rejected() == 0 ? 0 : 3;
        }
        magmpc::link::Frame f;
        if (words.size() == 5 && words[0] == "pose")
            f = magmpc::link::pose(static_cast<std::uint32_t>(std::stoul(words[1])), std::stof(words[2]), std::stof(words[3]), std::stof(words[4]));
        else if (words.size() == 2 && words[0] == "arm")
            f = magmpc::link::arm(words[1] == "1");
        else
            throw std::invalid_argument("unknown message (pose STAMP X Y THETA | arm 0|1)");
        const auto wire = magmpc::link::encode(f, seq);
        std::fwrite(wire.data(), 1, wire.size(), stdout);
    } catch (const std::exception& e) {
        std::cerr << "magmpc-link: " << e.what() << "\n";
        return 2;
    }
    return 0;
}
