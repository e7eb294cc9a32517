// Replays MPC instances on which the reference solver once failed: each case names the spec, the instance
// (reference, obstacles, state) and the status the reference solver must return for its host QP.
//
//   test_reference_regressions SPEC_DIR CASE.json [CASE.json ...]
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>

#include "host_qp_model.h"
#include "magmpc/reference/reference_solver.h"

int main(int argc, char** argv) {
    if (argc < 3) {
        std::cerr << "usage: test_reference_regressions SPEC_DIR CASE.json...\n";
        return 2;
    }
    int failed = 0, passed = 0;
    for (int i = 2; i < argc; ++i) {
        std::ifstream in(argv[i]);
        const auto j = nlohmann::json::parse(in);
        const auto spec = magmpc::crosscheck::read_problem_spec(std::string(argv[1]) + "/" + j.at("spec").get<std::string>() + ".yaml");
        magmpc::crosscheck::Instance instance;
        instance.reference = j.at("instance").at("reference").get<std::vector<magmpc::crosscheck::Pose>>();
        instance.obstacles = j.at("instance").at("obstacles").get<std::vector<magmpc::crosscheck::Obstacle>>();
        instance.state = j.at("instance").at("state").get<magmpc::crosscheck::Pose>();
        const auto host = magmpc::crosscheck::build_host_qp(spec, instance);
        const auto r = magmpc::reference::solve(host.qp);
        const std::string expected = j.at("expected_reference_status").get<std::string>();
        const std::string got = magmpc::reference::status_name(r.status);
        if (got == expected) {
            ++passed;
        } else {
            ++failed;
            std::cerr << argv[i] << ": reference solver returned " << got << " (" << r.message << "), expected "
                      << expected << "\n";
        }
    }
    std::cout << passed << " passed, " << failed << " failed\n";
    return failed == 0 ? 0 : 1;
}
