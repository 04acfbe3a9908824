name: fur_1
kind: library
package: sbs://fur_1.sbs
graph: fur_1
label: Fur 1
category: noise
doc: Dense short tangled strands in every direction, a fur or fuzz height map.
note: >-
  The evaluation is ours (the library graph is not public): a field of thin straight strands
  rooted at jittered points of a periodic lattice, each with a random direction around a main
  angle, a random length, a random brightness and a linear cross profile, combined by max; it
  tiles and is seeded. Here: a 32 x 32 lattice, two strands per cell 1.5 cells long (up to half shorter), half width 0.08 cell, any direction, fading from root to tip. The look is matched in kind only; the exposed parameters of
  Substance's node are not implemented (identifiers unknown) and the output name Fur_1 is
  [uncertain].
outputs:
  - {name: Fur_1, type: gray, doc: "The strands"}
versions:
  - id: noise_package
    package: sbs://noise_fur_1.sbs
    source: >-
      code index file 16783489330 (Adobe-marked SBS loader: legacy_generator_map, legacy output names)
    outputs: {output: Fur_1}
  - id: legacy_output
    package: sbs://fur_1.sbs
    source: >-
      code index file 16783489330 (Adobe-marked SBS loader: legacy_generator_map, legacy output names)
    outputs: {Fur: Fur_1}
