// SPDX-License-Identifier: MIT
/*! \file ColumnLayout.hpp
    \brief Where each quantity sits in a row of compute pair/gran/local or wall/gran/local.

LIGGGHTS 3.8 (compute_pair_gran_local.cpp) writes the requested keywords in this fixed order,
whatever order they were given in:

| keyword | cols | pair/gran/local | wall/gran/local |
|---|---|---|---|
| pos | 6 | centre of id1, centre of id2 | contact point, particle centre |
| vel | 6 | velocities of id1, id2 | wall velocity, particle velocity |
| id | 3 | id1, id2, periodic flag | mesh id, triangle id, particle id |
| force | 3 | total force on id1 (from id2) | total force on the particle |
| force_normal | 3 | its part along the centre line | its part along the wall normal |
| force_tangential | 3 | the rest | the rest |
| torque, torque_normal, torque_tangential | 3 each | | |
| history=N | N | contact history (model dependent) | |
| contactArea | 1 | | |
| delta | 1 | overlap | |
| contactPoint | 3 | (x1 r2 + x2 r1) / (r1 + r2) | not written (3 unused columns) |
| ms_id | 2 | multisphere body ids | |
| heatFlux | 1 | always the last column | |

A dump local header only names the columns c_ID[1..K], so the layout is either detected from K
(layoutForWidth) or given explicitly (parseColumnLayout). */
#pragma once

#include <optional>
#include <string>

namespace importer {

//! 0-based first column of each block, -1 when absent.
struct ColumnLayout {
    int width = 0;            //!< K, the number of columns of a row
    int pos = -1;             //!< 6 columns
    int id = -1;              //!< 3 columns
    int force = -1;           //!< 3 columns
    int forceNormal = -1;     //!< 3 columns
    int forceTangential = -1; //!< 3 columns
    int delta = -1;           //!< 1 column
    int contactPoint = -1;    //!< 3 columns
    std::string keywords;     //!< the keyword list, for messages
};

//! Parses an explicit layout: the keywords given to the compute, separated by commas and/or
//! blanks, in any order: pos vel id force force_normal force_tangential torque torque_normal
//! torque_tangential history=N contactArea delta contactPoint ms_id heatFlux. id is required,
//! and force or both force_normal and force_tangential. heatFlux cannot be combined with
//! contactPoint or ms_id (LIGGGHTS 3.8 then overwrites their last column). Throws ImportError.
ColumnLayout parseColumnLayout(const std::string& spec);

//! The layout assumed for K columns when none is given. Every supported K has pos, id and force:
//!  12 pos id force | 13 pos id force delta | 18 pos id force force_normal force_tangential |
//!  19 ... + delta | 21 ... + contactPoint | 22 ... + delta contactPoint.
//! Other K (e.g. 15, which could be "pos id force contactPoint" or "pos id force_normal
//! force_tangential") need an explicit layout.
std::optional<ColumnLayout> layoutForWidth(int k);

} // namespace importer
