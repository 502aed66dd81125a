// SPDX-License-Identifier: MIT
/*! \file StagedFiles.hpp
    \brief All-or-nothing output of several files: written under temporary names, renamed at the end. */
#pragma once

#include <functional>
#include <ostream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace analysis {

//! A file or folder that cannot be written; the message names it.
class OutputError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

//! stage() writes each file to a temporary name in its folder, commit() renames them all into place.
//! Until commit(), the destination files are untouched; a StagedFiles destroyed without commit() (an
//! error) removes its temporaries, and the folders it was asked to create if they are then empty.
//! Errors throw OutputError naming the file.
class StagedFiles {
public:
    StagedFiles() = default;
    ~StagedFiles();
    StagedFiles(const StagedFiles&) = delete;
    StagedFiles& operator=(const StagedFiles&) = delete;

    //! Creates folder \p dir and its missing parents (removed again, when empty, unless committed).
    //! Throws OutputError when \p dir exists and is not a folder or cannot be created.
    void createFolder(const std::string& dir);
    //! Writes \p path's future content to its temporary file.
    void stage(const std::string& path, const std::function<void(std::ostream&)>& write);
    //! Renames every staged file into place, in staging order.
    void commit();

private:
    std::vector<std::pair<std::string, std::string>> files_; //!< (temporary, destination)
    std::vector<std::string> createdFolders_;                //!< deepest last
    bool committed_ = false;
};

} // namespace analysis
