// SPDX-License-Identifier: MIT
#include "import/LineReader.hpp"

#include <cerrno>
#include <cstring>

#include "import/LiggghtsReader.hpp"

namespace importer {

LineReader::LineReader(std::string path) : path_(std::move(path)), buf_(1 << 16) {
    errno = 0;
    gz_ = gzopen(path_.c_str(), "rb");
    if (!gz_) throw ImportError(path_ + ":0: cannot open: " + (errno ? std::strerror(errno) : "out of memory"));
}

LineReader::~LineReader() {
    if (gz_) gzclose(gz_);
}

void LineReader::fail(const std::string& what, std::size_t line) const {
    throw ImportError(path_ + ":" + std::to_string(line ? line : line_) + ": " + what);
}

bool LineReader::fill() {
    if (eof_) return false;
    const int n = gzread(gz_, buf_.data(), static_cast<unsigned>(buf_.size()));
    if (n < 0) {
        int err = 0;
        const char* msg = gzerror(gz_, &err);
        fail(std::string("read error: ") + (err == Z_ERRNO ? std::strerror(errno) : msg), line_ + 1);
    }
    if (n == 0) {
        int err = 0;
        const char* msg = gzerror(gz_, &err);
        if (err != Z_OK && err != Z_STREAM_END) fail(std::string("read error: ") + msg, line_ + 1);
        eof_ = true;
        return false;
    }
    pos_ = 0;
    end_ = static_cast<std::size_t>(n);
    return true;
}

void LineReader::unread(std::string line) {
    pushedLine_ = std::move(line);
    pushed_ = true;
    --line_;
}

bool LineReader::next(std::string& line) {
    if (pushed_) {
        pushed_ = false;
        ++line_;
        line = std::move(pushedLine_);
        return true;
    }
    line.clear();
    bool any = false;
    for (;;) {
        if (pos_ == end_ && !fill()) {
            if (!any) return false;
            fail("last line has no end of line (truncated file?)", line_ + 1);
        }
        any = true;
        const char* start = buf_.data() + pos_;
        const void* nl = std::memchr(start, '\n', end_ - pos_);
        const std::size_t n = nl ? static_cast<std::size_t>(static_cast<const char*>(nl) - start) : end_ - pos_;
        if (std::memchr(start, '\0', n)) fail("NUL byte: not a text file", line_ + 1);
        if (line.size() + n > kMaxLine) fail("line longer than " + std::to_string(kMaxLine) + " bytes", line_ + 1);
        line.append(start, n);
        pos_ += n;
        if (nl) {
            ++pos_;
            ++line_;
            if (!line.empty() && line.back() == '\r') line.pop_back();
            return true;
        }
    }
}

} // namespace importer
