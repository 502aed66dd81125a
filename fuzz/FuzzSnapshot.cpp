// SPDX-License-Identifier: MIT
// libFuzzer target: snapshot::readSnapshot on hostile bytes, written to a temporary file (the
// HDF5 library reads from a path). Only snapshot::SnapshotError may escape; anything else is a
// bug (crash report). Seed: fuzz/corpus/snapshot/ (a valid two-particle snapshot).
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "snapshot/SnapshotIO.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    static const std::string path = "/tmp/fluidise-fuzz-" + std::to_string(static_cast<long>(getpid())) + ".h5";
    FILE* f = std::fopen(path.c_str(), "wb");
    if (!f) std::abort();
    if (size && std::fwrite(data, 1, size, f) != size) std::abort();
    std::fclose(f);
    try {
        snapshot::readSnapshot(path);
    } catch (const snapshot::SnapshotError&) {
    }
    return 0;
}
