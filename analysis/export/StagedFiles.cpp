// SPDX-License-Identifier: MIT
#include "export/StagedFiles.hpp"

#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>

namespace analysis {

StagedFiles::~StagedFiles() {
    if (committed_) return;
    for (const auto& f : files_) std::remove(f.first.c_str());
    std::error_code ec;
    for (auto it = createdFolders_.rbegin(); it != createdFolders_.rend(); ++it)
        if (std::filesystem::is_empty(*it, ec)) std::filesystem::remove(*it, ec);
}

void StagedFiles::createFolder(const std::string& dir) {
    namespace fs = std::filesystem;
    std::error_code ec;
    if (fs::exists(dir, ec)) {
        if (!fs::is_directory(dir, ec)) throw OutputError(dir + ": exists and is not a folder");
        return;
    }
    std::vector<fs::path> missing; // from dir up to the first existing ancestor
    for (fs::path p = fs::absolute(dir, ec); !p.empty() && !fs::exists(p, ec); p = p.parent_path()) {
        missing.push_back(p);
        if (p == p.parent_path()) break;
    }
    if (!fs::create_directories(dir, ec) && ec)
        throw OutputError(dir + ": cannot create the folder (" + ec.message() + ")");
    for (auto it = missing.rbegin(); it != missing.rend(); ++it) createdFolders_.push_back(it->string());
}

void StagedFiles::stage(const std::string& path, const std::function<void(std::ostream&)>& write) {
    const std::string tmp = path + ".tmp." + std::to_string(::getpid());
    std::ofstream os(tmp, std::ios::binary | std::ios::trunc);
    if (!os) throw OutputError(path + ": cannot write (" + std::strerror(errno) + ")");
    files_.emplace_back(tmp, path); // removed by the destructor unless committed
    write(os);
    os.flush();
    if (!os) throw OutputError(path + ": write failed");
}

void StagedFiles::commit() {
    for (const auto& [tmp, path] : files_)
        if (std::rename(tmp.c_str(), path.c_str()) != 0)
            throw OutputError(path + ": cannot rename the temporary file (" + std::strerror(errno) + ")");
    committed_ = true;
}

} // namespace analysis
