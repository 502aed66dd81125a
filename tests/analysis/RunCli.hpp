// SPDX-License-Identifier: MIT
/*! \file RunCli.hpp
    \brief Runs the built `fluidise` executable (path from the FLUIDISE_EXE compile definition) and
    returns its exit code, stdout and stderr. */
#pragma once

#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <sys/wait.h>
#include <unistd.h>

namespace clitest {

struct Result {
    int code = -1;
    std::string out, err;
};

inline std::string slurp(const std::string& path) {
    std::ifstream is(path);
    std::stringstream ss;
    ss << is.rdbuf();
    return ss.str();
}

//! Runs `FLUIDISE_EXE args` through the shell (args are shell-quoted by the caller) in \p dir.
inline Result run(const std::string& args, const std::string& dir = ".") {
    const std::string base = dir + "/cli-" + std::to_string(::getpid());
    const std::string cmd = "cd '" + dir + "' && '" FLUIDISE_EXE "' " + args + " > '" + base + ".out' 2> '" + base + ".err'";
    const int status = std::system(cmd.c_str());
    Result r;
    r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    r.out = slurp(base + ".out");
    r.err = slurp(base + ".err");
    std::remove((base + ".out").c_str());
    std::remove((base + ".err").c_str());
    return r;
}

} // namespace clitest
