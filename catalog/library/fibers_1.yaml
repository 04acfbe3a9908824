name: fibers_1
kind: library
package: sbs://fibers_1.sbs
graph: fibers_1
label: Fibers 1
category: noise
doc: Sparse long thin fibres in random directions, like paper or felt fibres.
note: >-
  The evaluation is ours (the library graph is not public): a field of thin straight strands
  rooted at jittered points of a periodic lattice, each with a random direction around a main
  angle, a random length, a random brightness and a linear cross profile, combined by max; it
  tiles and is seeded. Here: an 8 x 8 lattice, three strands per cell 2.5 cells long, half width 0.03 cell, any direction, not tapered. The look is matched in kind only; the exposed parameters of
  Substance's node are not implemented (identifiers unknown) and the output name Fibers_1 is
  [uncertain].
outputs:
  - {name: Fibers_1, type: gray, doc: "The strands"}
versions:
  - id: pattern_package
    package: sbs://pattern_fibers_1.sbs
    source: >-
      code index file 16783489330 (Adobe-marked SBS loader: legacy_generator_map, legacy output names)
    outputs: {output: Fibers_1}
  - id: legacy_output
    package: sbs://fibers_1.sbs
    source: >-
      code index file 16783489330 (Adobe-marked SBS loader: legacy_generator_map, legacy output names)
    outputs: {Rope: Fibers_1}
