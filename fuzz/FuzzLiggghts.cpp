// SPDX-License-Identifier: MIT
// libFuzzer target: the LIGGGHTS importer on hostile input. The first byte picks the role of the
// rest: 0 atoms dump, 1 pairs dump, 2 walls dump, 3 walls STL, 4 pairColumns keyword list; the
// other inputs are small valid files (timestep 100), so that every role reaches deep code.
// Only importer::ImportError may escape readLiggghts; anything else is a bug (crash report).
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <string>

#include "import/LiggghtsReader.hpp"

namespace {

std::string tempPath(const char* name) {
    return "/tmp/fluidise-fuzz-" + std::to_string(static_cast<long>(getpid())) + "-" + name;
}

void put(const std::string& path, const char* data, std::size_t size) {
    FILE* f = std::fopen(path.c_str(), "wb");
    if (!f) std::abort();
    if (size && std::fwrite(data, 1, size, f) != size) std::abort();
    std::fclose(f);
}

void put(const std::string& path, const std::string& text) { put(path, text.data(), text.size()); }

std::string head(std::size_t n, const char* item, const std::string& cols) {
    return "ITEM: TIMESTEP\n100\nITEM: NUMBER OF " + std::string(item) + "\n" + std::to_string(n) +
           "\nITEM: BOX BOUNDS ff ff ff\n-1 1\n-1 1\n-1 1\nITEM: " +
           (std::string(item) == "ATOMS" ? "ATOMS " : "ENTRIES ") + cols + "\n";
}

std::string local(int k) {
    std::string s;
    for (int i = 1; i <= k; ++i) s += "c_l[" + std::to_string(i) + "] ";
    return s;
}

const std::string kAtoms = head(2, "ATOMS", "id type x y z radius vx vy vz omegax omegay omegaz") +
                           "1 1 0 0 5e-4 5e-4 0 0 0 0 0 0\n2 1 9.5e-4 0 5e-4 5e-4 0 0 0 0 0 0\n";
const std::string kPairs = head(1, "ENTRIES", local(22)) +
                           "0 0 5e-4 9.5e-4 0 5e-4 1 2 0 -2e-3 1e-4 0 -2e-3 0 0 0 1e-4 0 5e-5 4.75e-4 0 5e-4\n";
const std::string kWalls = head(1, "ENTRIES", local(19)) + "0 0 0 0 0 5e-4 0 1 1 1e-5 0 3e-3 0 0 3e-3 1e-5 0 0 2e-6\n";
const std::string kStl = "solid b\n vertex -1 -1 0\n vertex 1 1 2\n vertex 1 -1 0\nendsolid b\n";

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    if (size < 1) return 0;
    const int role = data[0] % 5;
    const char* body = reinterpret_cast<const char*>(data + 1);
    const std::size_t n = size - 1;
    static const std::string atoms = tempPath("atoms"), pairs = tempPath("pairs"), walls = tempPath("walls"),
                             stl = tempPath("stl");
    put(atoms, kAtoms);
    put(pairs, kPairs);
    put(walls, kWalls);
    put(stl, kStl);
    importer::LiggghtsOptions o;
    o.atomsPath = atoms;
    o.pairsPath = pairs;
    o.wallsPath = walls;
    o.wallsStlPath = stl;
    o.friction = 0.3;
    switch (role) {
    case 0: put(atoms, body, n); break;
    case 1: put(pairs, body, n); break;
    case 2: put(walls, body, n); break;
    case 3: put(stl, body, n); break;
    default: o.pairColumns.assign(body, n); break;
    }
    try {
        importer::readLiggghts(o);
    } catch (const importer::ImportError&) {
    }
    return 0;
}
