// SPDX-License-Identifier: MIT
// fluidise: command-line front end of the analysis library (analysis/README.md documents it).
#include <iostream>
#include <string>

#include "CliSupport.hpp"

namespace {
const char* kUsage =
    "usage: fluidise <command> [options]\n"
    "commands:\n"
    "  analyse SNAPSHOT...   per-layer micromechanics (Z, Ms, Si/Sc, R, B_R, stress, e, i_hyd) as CSV/JSON\n"
    "  export SNAPSHOT... -o DIR   ParaView views: grains, contact lines, fluid fields, a .pvd series\n"
    "  info SNAPSHOT         counts, box, time and optional groups of a snapshot\n"
    "  convert liggghts ATOMS PAIRS [WALLS] -o OUT.h5 --friction MU (--box .. | --walls-stl F)\n"
    "                        LIGGGHTS dumps -> HDF5 snapshot\n"
    "'fluidise <command> --help' describes each command.\n";
} // namespace

int main(int argc, char** argv) {
    if (argc < 2) {
        std::cerr << kUsage;
        return cli::kExitUsage;
    }
    const std::string cmd = argv[1];
    if (cmd == "--help" || cmd == "-h" || cmd == "help") {
        std::cout << kUsage;
        return cli::kExitOk;
    }
    if (cmd == "analyse" || cmd == "analyze") return cli::runAnalyse(argc - 2, argv + 2);
    if (cmd == "export") return cli::runExport(argc - 2, argv + 2);
    if (cmd == "info") return cli::runInfo(argc - 2, argv + 2);
    if (cmd == "convert") return cli::runConvert(argc - 2, argv + 2);
    std::cerr << "fluidise: unknown command '" << cmd << "'\n" << kUsage;
    return cli::kExitUsage;
}
