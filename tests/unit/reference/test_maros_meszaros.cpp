// The reference solver on the 40 Maros–Meszaros problems of ../shared/qp-testset against their published
// optimal objectives. No problem is skipped; the whole set is skipped (with a message) only when the shared
// folder is absent.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "kkt_check.h"
#include "magmpc/reference/qps_reader.h"
#include "magmpc/reference/reference_solver.h"
#include "../../require_shared.h"


namespace {

namespace fs = std::filesystem;
using magmpc::reference::Status;

struct Published {
    std::string name;
    double objective;
    bool about_zero;  // "true optimum ~0: compare absolutely"
};

fs::path testset_dir() { return fs::path(MAGMPC_SHARED_DIR) / "qp-testset"; }

std::vector<Published> read_optima() {
    std::vector<Published> rows;
    std::ifstream in(testset_dir() / "optima.tsv");
    std::string line;
    std::getline(in, line);  // header
    while (std::getline(in, line)) {
        std::vector<std::string> f;
        std::stringstream ss(line);
        std::string field;
        while (std::getline(ss, field, '\t')) f.push_back(field);
        if (f.size() < 8) continue;
        rows.push_back({f[0], std::stod(f[6]), f[7].find("absolutely") != std::string::npos});
    }
    return rows;
}

class MarosMeszaros : public ::testing::TestWithParam<std::string> {};

TEST(MarosMeszarosSet, HasAllFortyProblems) {
    if (!fs::exists(testset_dir() / "optima.tsv"))
        MAGMPC_SKIP_WITHOUT_SHARED() << "shared test set not found at " << testset_dir() << " (set MAGMPC_SHARED_DIR)";
    const auto optima = read_optima();
    EXPECT_EQ(optima.size(), 40u);
    for (const auto& p : optima) EXPECT_TRUE(fs::exists(testset_dir() / (p.name + ".QPS"))) << p.name;
}

TEST_P(MarosMeszaros, SolvesToPublishedOptimum) {
    if (!fs::exists(testset_dir() / "optima.tsv"))
        MAGMPC_SKIP_WITHOUT_SHARED() << "shared test set not found at " << testset_dir() << " (set MAGMPC_SHARED_DIR)";
    const auto optima = read_optima();
    const auto it = std::find_if(optima.begin(), optima.end(), [](const Published& p) { return p.name == GetParam(); });
    ASSERT_NE(it, optima.end());
    const auto qp = magmpc::reference::read_qps_file((testset_dir() / (GetParam() + ".QPS")).string());
    const auto r = magmpc::reference::solve(qp);
    ASSERT_EQ(r.status, Status::kSolved) << r.message;

    EXPECT_TRUE(magmpc::test::kkt_holds(qp, r));  // independent check of the returned point

    const double published = it->objective;
    if (it->about_zero) {
        // These objectives are sums of squares (≥ 0) whose true optimum is 0; the published value is an
        // upper bound. Within 1e-8 absolute of [0, published].
        EXPECT_GE(r.objective, -1e-8);
        EXPECT_LE(r.objective, published + 1e-8);
        return;
    }
    const double rel = std::abs(r.objective - published) / std::abs(published);
    if (rel <= 1e-7) return;
    // A point that is feasible (checked above, independently) and certified optimal by the duality gap,
    // with an objective *below* the published one, shows the published figure is not accurate to 1e-7
    // (QPCBLEND and QSC205, whose optima are about 1e-3 in size). Anything else fails.
    EXPECT_LT(r.objective, published) << "relative error " << rel;
    EXPECT_LE(r.duality_gap_rel, 1e-9);
    EXPECT_LE(rel, 1e-6) << "relative error " << rel;
    std::cout << "[ note ] " << GetParam() << ": objective " << r.objective << " is " << rel
              << " (relative) below the published " << published << " at a certified optimum\n";
}

std::vector<std::string> problem_names() {
    std::vector<std::string> names;
    for (const auto& p : read_optima()) names.push_back(p.name);
    if (names.empty()) names.push_back("HS21");  // so the suite still instantiates (and skips) without data
    return names;
}

INSTANTIATE_TEST_SUITE_P(TestSet, MarosMeszaros, ::testing::ValuesIn(problem_names()),
                         [](const ::testing::TestParamInfo<std::string>& param_info) { return param_info.param; });

}  // namespace
