// magmpc: the generator's command line.
//
//   magmpc generate SPEC.yaml -o DIR [--data-dir D]   writes DIR/<name>.h, <name>.c, <name>.json
//   magmpc check SPEC.yaml [--data-dir D]              validates only
//
// A spec is an MPC problem (the solver) or a coil system (`coils:`, the coil-current mapping); calibration
// files of a coil spec are found in --data-dir, or next to the spec.
//
// Exit status: 0 on success, 2 on an invalid spec ("FILE:LINE:COL: error: …", nothing written),
// 1 on an I/O failure.
#include <CLI/CLI.hpp>

#include <iostream>

#include "emit.h"
#include "layout.h"
#include "spec.h"

int main(int argc, char** argv) {
    CLI::App app{"magmpc: MPC code generator for magnetically guided rolling microrobots"};
    app.require_subcommand(1);
    app.set_version_flag("--version", magmpc::gen::kVersion);
    std::string spec_path;
    std::string out_dir;
    auto* generate = app.add_subcommand("generate", "generate the C solver of a spec");
    generate->add_option("spec", spec_path, "spec file (YAML)")->required();
    generate->add_option("-o,--output", out_dir, "output directory")->required();
    std::string expect_name;
    generate->add_option("--expect-name", expect_name, "fail unless the spec's name is this (for build systems)");
    std::string data_dir;
    generate->add_option("--data-dir", data_dir, "folder of the calibration files a coil spec names (default: the spec's)");
    auto* check = app.add_subcommand("check", "validate a spec without writing anything");
    check->add_option("spec", spec_path, "spec file (YAML)")->required();
    check->add_option("--data-dir", data_dir, "folder of the calibration files a coil spec names (default: the spec's)");
    CLI11_PARSE(app, argc, argv);

    try {
        const magmpc::gen::Spec spec = magmpc::gen::load_spec(spec_path, data_dir);
        magmpc::gen::check_budgets(spec);
        if (check->parsed()) {
            std::cout << spec_path << ": ok\n";
            return 0;
        }
        if (!expect_name.empty() && spec.name != expect_name) {
            std::cerr << spec_path << ": error: the spec's name is '" << spec.name << "' but the build expects '"
                      << expect_name << "' (magmpc_add_solver's NAME must be the spec's name)\n";
            return 2;
        }
        const auto files = magmpc::gen::generate(spec);
        magmpc::gen::write_files(files, out_dir);
    } catch (const magmpc::gen::SpecError& e) {
        std::cerr << e.what() << "\n";
        return 2;
    } catch (const std::exception& e) {
        std::cerr << "magmpc: error: " << e.what() << "\n";
        return 1;
    }
    return 0;
}
