// SPDX-License-Identifier: MIT
#include "CliSupport.hpp"

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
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

void writeAtomically(const std::string& path, const std::function<void(std::ostream&)>& write) {
    const std::string tmp = path + ".tmp." + std::to_string(::getpid());
    {
        std::ofstream os(tmp, std::ios::binary | std::ios::trunc);
        if (!os) throw InputError(path + ": cannot write (" + std::strerror(errno) + ")");
        try {
            write(os);
            os.flush();
        } catch (...) {
            os.close();
            std::remove(tmp.c_str());
            throw;
        }
        if (!os) {
            std::remove(tmp.c_str());
            throw InputError(path + ": write failed");
        }
    }
    if (std::rename(tmp.c_str(), path.c_str()) != 0) {
        const std::string why = std::strerror(errno);
        std::remove(tmp.c_str());
        throw InputError(path + ": cannot rename the temporary file (" + why + ")");
    }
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
