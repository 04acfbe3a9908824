name: fur_3
kind: library
package: sbs://fur_3.sbs
graph: fur_3
label: Fur 3
category: noise
doc: Long thin strands laid diagonally, a sleek fur height map.
note: >-
  The evaluation is ours (the library graph is not public): a field of thin straight strands
  rooted at jittered points of a periodic lattice, each with a random direction around a main
  angle, a random length, a random brightness and a linear cross profile, combined by max; it
  tiles and is seeded. Here: a 24 x 24 lattice, three strands per cell 3 cells long, half width 0.06 cell, at 45 degrees within 0.1 turn, fading from root to tip. The look is matched in kind only; the exposed parameters of
  Substance's node are not implemented (identifiers unknown) and the output name Fur_3 is
  [uncertain].
outputs:
  - {name: Fur_3, type: gray, doc: "The strands"}
versions:
  - id: noise_package
    package: sbs://noise_fur_3.sbs
    source: >-
      code index file 16783489330 (Adobe-marked SBS loader: legacy_generator_map, legacy output names);
      mit-gfx/diffmat-legacy@6868c064 diffmat/sbs/japanese_temple_parquet.sbs (dependency)
    outputs: {output: Fur_3}
