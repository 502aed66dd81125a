// SPDX-License-Identifier: MIT
#include "CliSupport.hpp"

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

#include <boost/program_options/errors.hpp>
#include <unistd.h>

namespace cli {

std::vector<std::string> foldMultiValues(int argc, char** argv, const std::vector<std::pair<std::string, int>>& multi) {
    std::vector<std::string> out;
    for (int i = 0; i < argc; ++i) {
        const std::string a = argv[i];
        bool folded = false;
        for (const auto& [name, n] : multi) {
            if (a != name) continue;
            if (i + n >= argc) throw UsageError(name + " needs " + std::to_string(n) + " values");
            std::string joined = name + "=";
            for (int k = 1; k <= n; ++k) joined += (k > 1 ? " " : "") + std::string(argv[i + k]);
            out.push_back(joined);
            i += n;
            folded = true;
            break;
        }
        if (!folded) out.push_back(a);
    }
    return out;
}

std::vector<double> parseNumbers(const std::string& name, const std::string& text, std::size_t n) {
    std::istringstream is(text);
    std::vector<double> v;
    std::string tok;
    while (is >> tok) {
        char* end = nullptr;
        errno = 0;
        const double x = std::strtod(tok.c_str(), &end);
        if (end == tok.c_str() || *end != '\0' || errno == ERANGE || !std::isfinite(x))
            throw UsageError(name + ": '" + tok + "' is not a finite number");
        v.push_back(x);
    }
    if (v.size() != n) throw UsageError(name + " needs " + std::to_string(n) + " numbers, got " + std::to_string(v.size()));
    return v;
}

void addLayerOptions(boost::program_options::options_description& desc) {
    namespace po = boost::program_options;
    desc.add_options()
        ("layers", po::value<int>()->default_value(10), "number of slabs n_L")
        ("axis", po::value<std::string>()->default_value("z"), "layering axis: x, y or z (gravity along it)")
        ("z-range", po::value<std::string>(), "A B: bed floor and top [m] (default box floor and max(z + r))")
        ("exclude-bottom", po::value<double>()->default_value(0.0), "height [m] of an excluded bottom boundary slab");
}

analysis::LayerBinning::Params layerParams(const boost::program_options::variables_map& vm) {
    analysis::LayerBinning::Params p;
    p.layers = vm["layers"].as<int>();
    const std::string axis = vm["axis"].as<std::string>();
    if (axis != "x" && axis != "y" && axis != "z") throw UsageError("--axis: '" + axis + "' is not x, y or z");
    p.axis = axis[0] - 'x';
    if (vm.count("z-range")) {
        const auto v = parseNumbers("--z-range", vm["z-range"].as<std::string>(), 2);
        if (!(v[1] > v[0])) throw UsageError("--z-range: top must be above the floor");
        p.floor = v[0];
        p.top = v[1];
    }
    p.excludeBottom = vm["exclude-bottom"].as<double>();
    return p;
}

void writeAtomically(const std::string& path, const std::function<void(std::ostream&)>& write) {
    StagedFiles out;
    out.stage(path, write);
    out.commit();
}

int guarded(const std::string& command, const std::function<int()>& body) {
    try {
        return body();
    } catch (const UsageError& e) {
        std::cerr << "fluidise " << command << ": " << e.what() << "\n(see fluidise " << command << " --help)\n";
        return kExitUsage;
    } catch (const boost::program_options::error& e) {
        std::cerr << "fluidise " << command << ": " << e.what() << "\n(see fluidise " << command << " --help)\n";
        return kExitUsage;
    } catch (const std::exception& e) {
        std::cerr << "fluidise " << command << ": " << e.what() << '\n';
        return kExitInput;
    }
}

bool parseCommandLine(const std::vector<std::string>& args, const boost::program_options::options_description& desc,
                      const char* positional, boost::program_options::variables_map& vm) {
    namespace po = boost::program_options;
    po::options_description all;
    all.add(desc).add_options()(positional, po::value<std::vector<std::string>>());
    po::positional_options_description pos;
    pos.add(positional, -1);
    po::store(po::command_line_parser(args).options(all).positional(pos).run(), vm);
    po::notify(vm);
    if (vm.count("help")) {
        std::cout << desc << '\n';
        return false;
    }
    return true;
}

} // namespace cli
