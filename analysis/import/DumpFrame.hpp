// SPDX-License-Identifier: MIT
/*! \file DumpFrame.hpp
    \brief One snapshot ("frame") of a LAMMPS/LIGGGHTS text dump: dump custom (ITEM: ATOMS) or
    dump local (ITEM: ENTRIES), with the line numbers needed for messages. */
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "import/LineReader.hpp"

namespace importer {

//! Header and numeric rows of one frame.
struct DumpFrame {
    std::int64_t timestep = 0;        //!< value after ITEM: TIMESTEP
    std::size_t timestepLine = 0;     //!< line of that value
    std::vector<std::string> columns; //!< names after ITEM: ATOMS / ITEM: ENTRIES
    std::size_t headerLine = 0;       //!< line of ITEM: ATOMS / ENTRIES
    std::size_t rows = 0;             //!< number of rows (= NUMBER OF ATOMS / ENTRIES)
    std::vector<double> values;       //!< rows x columns.size(), row-major
    std::size_t firstRowLine = 0;     //!< line of row 0; row i is on line firstRowLine + i

    double at(std::size_t row, std::size_t col) const { return values[row * columns.size() + col]; }
    std::size_t lineOf(std::size_t row) const { return firstRowLine + row; } //!< line number of a row
    //! Index of column \p name, or -1.
    int find(std::string_view name) const;
};

//! Reads the next frame of \p in into \p frame; false at end of file. \p item is "ATOMS" (dump
//! custom) or "ENTRIES" (dump local). Checks the header sequence (TIMESTEP, NUMBER OF ..., BOX
//! BOUNDS + 3 lines, ATOMS/ENTRIES), that every field is a finite number, that every row has one
//! field per column and that the row count equals the declared one (a missing or extra row is an
//! error, as is a cut-off file).
bool readFrame(LineReader& in, const char* item, DumpFrame& frame);

//! Splits on blanks (space, tab).
std::vector<std::string_view> splitFields(std::string_view line);

//! Parses a whole field as a finite double; false if it is not one.
bool parseNumber(std::string_view field, double& out);

} // namespace importer
