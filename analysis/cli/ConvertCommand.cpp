// SPDX-License-Identifier: MIT
// `fluidise convert liggghts ATOMS PAIRS [WALLS] -o OUT.h5 --friction MU (--box ..|--walls-stl F)`.
#include <iostream>

#include <boost/program_options.hpp>

#include "CliSupport.hpp"
#include "import/LiggghtsReader.hpp"
#include "snapshot/SnapshotIO.hpp"

namespace po = boost::program_options;

namespace cli {

int runConvert(int argc, char** argv) {
    return guarded("convert", [&] {
        const auto args = foldMultiValues(argc, argv, {{"--box", 6}});
        po::options_description desc(
            "usage: fluidise convert liggghts ATOMS PAIRS [WALLS] -o OUT.h5 --friction MU\n"
            "                        (--box X0 X1 Y0 Y1 Z0 Z1 | --walls-stl WALLS.stl) [--pair-columns SPEC]\n"
            "LIGGGHTS 3.8 dumps (dump custom atoms; dump local of pair/gran/local and, optionally,\n"
            "wall/gran/local; plain or .gz) -> HDF5 snapshot (schema v1, written atomically).\noptions");
        desc.add_options()("help,h", "this help")
            ("output,o", po::value<std::string>(), "output snapshot (.h5)")
            ("friction", po::value<double>(), "Coulomb friction mu of every contact (LIGGGHTS does not dump it)")
            ("box", po::value<std::string>(), "X0 X1 Y0 Y1 Z0 Z1: the walls' inner faces [m]")
            ("walls-stl", po::value<std::string>(), "ASCII STL of the wall box (its bounding box is the box)")
            ("pair-columns", po::value<std::string>(), "explicit pair/gran/local column mapping (see the importer docs)")
            ("density", po::value<double>()->default_value(2650.0), "grain density [kg/m^3] when the atoms dump has no mass");
        po::variables_map vm;
        if (!parseCommandLine(args, desc, "input", vm)) return kExitOk;
        const auto in = vm.count("input") ? vm["input"].as<std::vector<std::string>>() : std::vector<std::string>{};
        if (in.empty() || in[0] != "liggghts")
            throw UsageError(in.empty() ? "no input format given (supported: liggghts)"
                                        : "unsupported input format '" + in[0] + "' (supported: liggghts)");
        if (in.size() < 3 || in.size() > 4) throw UsageError("liggghts needs ATOMS PAIRS [WALLS]");
        if (!vm.count("output")) throw UsageError("-o OUT.h5 is required");
        if (!vm.count("friction")) throw UsageError("--friction MU is required (LIGGGHTS does not dump it)");
        if (vm.count("box") == vm.count("walls-stl")) throw UsageError("give exactly one of --box and --walls-stl");

        importer::LiggghtsOptions o;
        o.atomsPath = in[1];
        o.pairsPath = in[2];
        if (in.size() == 4) o.wallsPath = in[3];
        o.friction = vm["friction"].as<double>();
        if (!(o.friction >= 0.0)) throw UsageError("--friction must be >= 0");
        if (vm.count("box")) {
            const auto b = parseNumbers("--box", vm["box"].as<std::string>(), 6);
            if (!(b[1] > b[0] && b[3] > b[2] && b[5] > b[4])) throw UsageError("--box: need X0 < X1, Y0 < Y1, Z0 < Z1");
            o.box = std::array<double, 6>{b[0], b[1], b[2], b[3], b[4], b[5]};
        } else {
            o.wallsStlPath = vm["walls-stl"].as<std::string>();
        }
        if (vm.count("pair-columns")) o.pairColumns = vm["pair-columns"].as<std::string>();
        o.density = vm["density"].as<double>();
        if (!(o.density > 0.0)) throw UsageError("--density must be > 0");
        snapshot::Snapshot s;
        try {
            s = importer::readLiggghts(o);
        } catch (const importer::ImportError& e) {
            throw InputError(e.what());
        }
        const std::string out = vm["output"].as<std::string>();
        try {
            snapshot::writeSnapshot(out, s);
        } catch (const snapshot::SnapshotError& e) {
            throw InputError(e.what());
        }
        std::cerr << "fluidise convert: wrote " << out << " (" << s.particles.size() << " particles, "
                  << s.contacts.size() << " contacts)\n";
        return kExitOk;
    });
}

} // namespace cli
