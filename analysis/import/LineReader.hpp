// SPDX-License-Identifier: MIT
/*! \file LineReader.hpp
    \brief Line-by-line text input with line numbers, reading plain or gzip-compressed files
    alike (zlib detects the format from the content, not from the name). */
#pragma once

#include <zlib.h>

#include <cstddef>
#include <string>
#include <vector>

namespace importer {

//! Reads lines of a text file (plain or .gz); every error is an ImportError "FILE:LINE: what".
//! Refuses NUL bytes, lines over kMaxLine bytes and a last line without end of line (a cut-off
//! file); strips a trailing '\r'.
class LineReader {
public:
    static constexpr std::size_t kMaxLine = 1 << 20; //!< longest accepted line [bytes]

    explicit LineReader(std::string path); //!< opens; throws ImportError when it cannot
    ~LineReader();
    LineReader(const LineReader&) = delete;
    LineReader& operator=(const LineReader&) = delete;

    //! Next line into \p line; false at end of file.
    bool next(std::string& line);
    //! Makes the next call to next() return \p line again (one line of push-back).
    void unread(std::string line);
    std::size_t lineNumber() const { return line_; } //!< number of the line last returned (1-based)
    const std::string& path() const { return path_; } //!< file name used in messages
    //! Throws ImportError "FILE:LINE: what" for the line last returned (or \p line when given).
    [[noreturn]] void fail(const std::string& what, std::size_t line = 0) const;

private:
    bool fill();

    std::string path_;
    gzFile gz_ = nullptr;
    std::vector<char> buf_;
    std::size_t pos_ = 0, end_ = 0;
    bool eof_ = false;
    std::size_t line_ = 0;
    bool pushed_ = false;
    std::string pushedLine_;
};

} // namespace importer
