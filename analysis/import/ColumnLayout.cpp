// SPDX-License-Identifier: MIT
#include "import/ColumnLayout.hpp"

#include <array>
#include <cstdlib>

#include "import/LiggghtsReader.hpp"

namespace importer {

namespace {

// LIGGGHTS 3.8 output order (heatFlux handled apart: it is always last).
struct Block {
    const char* name;
    int width; // 0: history, width given as history=N
};
constexpr std::array<Block, 14> kOrder{{{"pos", 6},
                                        {"vel", 6},
                                        {"id", 3},
                                        {"force", 3},
                                        {"force_normal", 3},
                                        {"force_tangential", 3},
                                        {"torque", 3},
                                        {"torque_normal", 3},
                                        {"torque_tangential", 3},
                                        {"history", 0},
                                        {"contactArea", 1},
                                        {"delta", 1},
                                        {"contactPoint", 3},
                                        {"ms_id", 2}}};

[[noreturn]] void bad(const std::string& spec, const std::string& what) {
    throw ImportError("pair/wall column layout \"" + spec + "\": " + what);
}

} // namespace

ColumnLayout parseColumnLayout(const std::string& spec) {
    std::array<bool, kOrder.size()> given{};
    int history = 0;
    bool heat = false;
    std::string token;
    const auto take = [&](const std::string& t) {
        if (t.empty()) return;
        std::string name = t;
        if (t.rfind("history=", 0) == 0) {
            char* end = nullptr;
            const long n = std::strtol(t.c_str() + 8, &end, 10);
            if (*end != '\0' || t.size() == 8 || n < 1 || n > 1000) bad(spec, "history=N needs 1 <= N <= 1000");
            history = static_cast<int>(n);
            name = "history";
        } else if (t == "history") {
            bad(spec, "give the number of history values as history=N");
        }
        if (name == "heatFlux") {
            if (heat) bad(spec, "keyword heatFlux given twice");
            heat = true;
            return;
        }
        for (std::size_t b = 0; b < kOrder.size(); ++b)
            if (name == kOrder[b].name) {
                if (given[b]) bad(spec, "keyword " + name + " given twice");
                given[b] = true;
                return;
            }
        bad(spec, "unknown keyword '" + t + "'");
    };
    for (char ch : spec) {
        if (ch == ',' || ch == ' ' || ch == '\t') {
            take(token);
            token.clear();
        } else {
            token += ch;
        }
    }
    take(token);

    ColumnLayout l;
    int col = 0;
    for (std::size_t b = 0; b < kOrder.size(); ++b) {
        if (!given[b]) continue;
        const std::string name = kOrder[b].name;
        if (name == "pos") l.pos = col;
        if (name == "id") l.id = col;
        if (name == "force") l.force = col;
        if (name == "force_normal") l.forceNormal = col;
        if (name == "force_tangential") l.forceTangential = col;
        if (name == "delta") l.delta = col;
        if (name == "contactPoint") l.contactPoint = col;
        col += kOrder[b].width ? kOrder[b].width : history;
        l.keywords += (l.keywords.empty() ? "" : " ") + (name == "history" ? "history=" + std::to_string(history) : name);
    }
    if (heat) {
        if (l.contactPoint >= 0 || given[kOrder.size() - 1])
            bad(spec, "heatFlux with contactPoint or ms_id is not supported (LIGGGHTS 3.8 overwrites their last column)");
        ++col;
        l.keywords += " heatFlux";
    }
    l.width = col;
    if (l.id < 0) bad(spec, "keyword id is required");
    if (l.force < 0 && (l.forceNormal < 0 || l.forceTangential < 0))
        bad(spec, "force, or both force_normal and force_tangential, are required");
    return l;
}

std::optional<ColumnLayout> layoutForWidth(int k) {
    switch (k) {
    case 12: return parseColumnLayout("pos id force");
    case 13: return parseColumnLayout("pos id force delta");
    case 18: return parseColumnLayout("pos id force force_normal force_tangential");
    case 19: return parseColumnLayout("pos id force force_normal force_tangential delta");
    case 21: return parseColumnLayout("pos id force force_normal force_tangential contactPoint");
    case 22: return parseColumnLayout("pos id force force_normal force_tangential delta contactPoint");
    default: return std::nullopt;
    }
}

} // namespace importer
