name: fibers_2
kind: library
package: sbs://fibers_2.sbs
graph: fibers_2
label: Fibers 2
category: noise
doc: Dense long fibres running mostly horizontally, like brushed or combed material.
note: >-
  The evaluation is ours (the library graph is not public): a field of thin straight strands
  rooted at jittered points of a periodic lattice, each with a random direction around a main
  angle, a random length, a random brightness and a linear cross profile, combined by max; it
  tiles and is seeded. Here: a 16 x 16 lattice, three strands per cell 4 cells long, half width 0.05 cell, horizontal within 0.04 turn, not tapered. The look is matched in kind only; the exposed parameters of
  Substance's node are not implemented (identifiers unknown) and the output name Fibers_2 is
  [uncertain].
outputs:
  - {name: Fibers_2, type: gray, doc: "The strands"}
versions:
  - id: pattern_package
    package: sbs://pattern_fibers_2.sbs
    source: >-
      code index file 16783489330 (Adobe-marked SBS loader: legacy_generator_map, legacy output names)
    outputs: {output: Fibers_2}
  - id: legacy_output
    package: sbs://fibers_2.sbs
    source: >-
      code index file 16783489330 (Adobe-marked SBS loader: legacy_generator_map, legacy output names)
    outputs: {Fiber: Fibers_2}
