#!/bin/sh
# SPDX-License-Identifier: MIT
# Writes an ASCII STL open-top box (floor + 4 side walls) for LIGGGHTS mesh walls.
# usage: make_walls.sh LX LY HEIGHT OUT.stl   (metres; box [-LX/2,LX/2] x [-LY/2,LY/2] x [0,HEIGHT])
# Triangles (= LIGGGHTS triangle ids, mesh 0): 0,1 floor | 2,3 x- | 4,5 x+ | 6,7 y- | 8,9 y+.
set -eu
[ $# -eq 4 ] || { echo "usage: $0 LX LY HEIGHT OUT.stl" >&2; exit 2; }
awk -v lx="$1" -v ly="$2" -v h="$3" 'BEGIN {
  x0 = -lx / 2; x1 = lx / 2; y0 = -ly / 2; y1 = ly / 2; z0 = 0; z1 = h
  # each quad a,b,c,d counter-clockwise seen from inside the box, with its inward normal
  q[0] = x0" "y0" "z0"|"x1" "y0" "z0"|"x1" "y1" "z0"|"x0" "y1" "z0"|0 0 1"
  q[1] = x0" "y0" "z0"|"x0" "y1" "z0"|"x0" "y1" "z1"|"x0" "y0" "z1"|1 0 0"
  q[2] = x1" "y0" "z0"|"x1" "y0" "z1"|"x1" "y1" "z1"|"x1" "y1" "z0"|-1 0 0"
  q[3] = x0" "y0" "z0"|"x0" "y0" "z1"|"x1" "y0" "z1"|"x1" "y0" "z0"|0 1 0"
  q[4] = x0" "y1" "z0"|"x1" "y1" "z0"|"x1" "y1" "z1"|"x0" "y1" "z1"|0 -1 0"
  print "solid box"
  for (i = 0; i < 5; i++) {
    split(q[i], v, "|")
    tri[0] = v[1] "|" v[2] "|" v[3]; tri[1] = v[1] "|" v[3] "|" v[4]
    for (t = 0; t < 2; t++) {
      split(tri[t], p, "|")
      print " facet normal " v[5]; print "  outer loop"
      for (k = 1; k <= 3; k++) { split(p[k], c, " "); printf "   vertex %.9g %.9g %.9g\n", c[1], c[2], c[3] }
      print "  endloop"; print " endfacet"
    }
  }
  print "endsolid box"
}' > "$4"
