// SPDX-License-Identifier: MIT
#include "import/DumpFrame.hpp"

#include <charconv>
#include <cmath>
#include <limits>

namespace importer {

namespace {

constexpr std::size_t kMaxReserve = 1 << 20; // values reserved ahead of reading (not trusting the header)

std::string quoted(std::string_view s) {
    constexpr std::size_t kShown = 40;
    return "'" + std::string(s.substr(0, kShown)) + (s.size() > kShown ? "...'" : "'");
}

// Reads the next line or fails with "truncated: expected WHAT".
std::string expectLine(LineReader& in, const std::string& what) {
    std::string line;
    if (!in.next(line)) in.fail("truncated file: expected " + what, in.lineNumber() + 1);
    return line;
}

// Reads an "ITEM: NAME..." line and checks it starts with the given item.
std::string expectItem(LineReader& in, const std::string& item) {
    const std::string line = expectLine(in, "'ITEM: " + item + "'");
    if (line.rfind("ITEM: " + item, 0) != 0) in.fail("expected 'ITEM: " + item + "', found " + quoted(line));
    return line;
}

std::int64_t expectCount(LineReader& in, const std::string& what) {
    const std::string line = expectLine(in, what);
    const auto f = splitFields(line);
    double v = 0;
    if (f.size() != 1 || !parseNumber(f[0], v) || v != std::floor(v) || v < 0 || v > 9.007199254740992e15)
        in.fail("expected " + what + " (one non-negative integer), found " + quoted(line));
    return static_cast<std::int64_t>(v);
}

} // namespace

int DumpFrame::find(std::string_view name) const {
    for (std::size_t i = 0; i < columns.size(); ++i)
        if (columns[i] == name) return static_cast<int>(i);
    return -1;
}

std::vector<std::string_view> splitFields(std::string_view line) {
    std::vector<std::string_view> out;
    std::size_t i = 0;
    while (i < line.size()) {
        while (i < line.size() && (line[i] == ' ' || line[i] == '\t')) ++i;
        const std::size_t start = i;
        while (i < line.size() && line[i] != ' ' && line[i] != '\t') ++i;
        if (i > start) out.push_back(line.substr(start, i - start));
    }
    return out;
}

bool parseNumber(std::string_view field, double& out) {
    if (!field.empty() && field[0] == '+') field.remove_prefix(1);
    if (field.empty() || field[0] == '+') return false;
    const auto [ptr, ec] = std::from_chars(field.data(), field.data() + field.size(), out);
    return ec == std::errc() && ptr == field.data() + field.size() && std::isfinite(out);
}

bool readFrame(LineReader& in, const char* item, DumpFrame& frame) {
    std::string line;
    do { // blank lines between frames and at the end are tolerated
        if (!in.next(line)) return false;
    } while (splitFields(line).empty());
    if (line.rfind("ITEM: TIMESTEP", 0) != 0) in.fail("expected 'ITEM: TIMESTEP', found " + quoted(line));
    frame.timestep = expectCount(in, "the timestep");
    frame.timestepLine = in.lineNumber();
    const std::string what = std::string(item) == "ATOMS" ? "ATOMS" : "ENTRIES";
    expectItem(in, "NUMBER OF " + what);
    const std::int64_t declared = expectCount(in, "the number of " + std::string(what == "ATOMS" ? "atoms" : "entries"));
    expectItem(in, "BOX BOUNDS");
    for (int a = 0; a < 3; ++a) {
        const std::string b = expectLine(in, "a BOX BOUNDS line");
        const auto f = splitFields(b);
        double v = 0;
        if (f.size() < 2 || f.size() > 3 || !parseNumber(f[0], v) || !parseNumber(f[1], v))
            in.fail("expected two or three box bounds, found " + quoted(b));
    }
    const std::string header = expectItem(in, what);
    frame.headerLine = in.lineNumber();
    frame.columns.clear();
    for (auto f : splitFields(std::string_view(header).substr(6 + what.size()))) frame.columns.emplace_back(f);
    if (frame.columns.empty()) in.fail("no column names after 'ITEM: " + what + "'");
    for (std::size_t i = 0; i < frame.columns.size(); ++i)
        for (std::size_t j = 0; j < i; ++j)
            if (frame.columns[i] == frame.columns[j]) in.fail("column " + quoted(frame.columns[i]) + " appears twice");
    const std::size_t k = frame.columns.size();
    frame.values.clear();
    frame.values.reserve(std::min<std::size_t>(static_cast<std::size_t>(declared) * k, kMaxReserve));
    frame.rows = 0;
    frame.firstRowLine = in.lineNumber() + 1;
    const auto rowsMsg = [&](std::int64_t got) {
        return "expected " + std::to_string(declared) + " rows (NUMBER OF " + what + "), found " + std::to_string(got);
    };
    for (std::int64_t r = 0; r < declared; ++r) {
        if (!in.next(line)) in.fail("truncated file: " + rowsMsg(r), in.lineNumber() + 1);
        if (line.rfind("ITEM:", 0) == 0) in.fail(rowsMsg(r) + " before this line");
        const auto f = splitFields(line);
        if (f.size() != k)
            in.fail("expected " + std::to_string(k) + " fields, found " + std::to_string(f.size()));
        for (std::size_t c = 0; c < k; ++c) {
            double v = 0;
            if (!parseNumber(f[c], v))
                in.fail("column " + std::to_string(c + 1) + " (" + frame.columns[c] + "): not a finite number: " +
                        quoted(f[c]));
            frame.values.push_back(v);
        }
        ++frame.rows;
    }
    // the frame must be followed by the end of the file or by the next frame
    while (in.next(line)) {
        if (splitFields(line).empty()) continue;
        if (line.rfind("ITEM:", 0) != 0) in.fail("more rows than " + std::to_string(declared) + " (NUMBER OF " + what + ")");
        in.unread(line);
        break;
    }
    return true;
}

} // namespace importer
