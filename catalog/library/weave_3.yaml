name: weave_3
kind: library
package: sbs://pattern_weave_3.sbs
graph: weave_3
label: Weave 3
category: pattern
doc: A 2/2 twill weave height map (threads floating over two and under two, stepping one thread per row into diagonal ribs) whose stitches Disorder shifts and flattens at random.
note: >-
  The evaluation is ours (Weave 3 is not in Adobe's node documentation): a 4 Tiling x 4 Tiling
  thread lattice where the vertical thread is on top at crossing (i, j) when (i + j) mod 4 < 2;
  every float (two crossings long) is a pillow (exponent 0.45) inside its slot minus gaps of
  0.16 thread across and 0.16 crossing at its ends. Disorder / 100 lowers each float by up to
  that fraction and shifts it along its length by up to half that (Weave 2's rule).
  Rotate_45_Degrees lays the lattice along the diagonals. The twill layout, the package name,
  the identifiers (those of Weave 2) and the defaults are [uncertain]; Non Square Expansion is
  not implemented.
outputs:
  - {name: output, type: gray, doc: "The weave height"}
params:
  - {name: Tiling, type: int, default: 4, min: 1, max: 16, hard_min: 1, hard_max: 256,
     doc: "Number of 4 x 4 twill units along each side"}
  - {name: Disorder, type: float, default: 0, min: 0, max: 100,
     doc: "Random shift and flattening of each float, in percent"}
  - {name: Rotate_45_Degrees, type: bool, default: false,
     doc: "Turns the weave by 45 degrees (threads along the diagonals)"}
