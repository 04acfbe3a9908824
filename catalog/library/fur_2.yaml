name: fur_2
kind: library
package: sbs://fur_2.sbs
graph: fur_2
label: Fur 2
category: noise
doc: Dense short strands combed downward, a brushed fur height map.
note: >-
  The evaluation is ours (the library graph is not public): a field of thin straight strands
  rooted at jittered points of a periodic lattice, each with a random direction around a main
  angle, a random length, a random brightness and a linear cross profile, combined by max; it
  tiles and is seeded. Here: a 32 x 32 lattice, two strands per cell 2 cells long, half width 0.08 cell, pointing down within 0.06 turn, fading from root to tip. The look is matched in kind only; the exposed parameters of
  Substance's node are not implemented (identifiers unknown) and the output name Fur_2
  comes from the corpus instance.
outputs:
  - {name: Fur_2, type: gray, doc: "The strands"}
versions:
  - id: noise_package
    package: sbs://noise_fur_2.sbs
    source: >-
      code index file 16783489330 (Adobe-marked SBS loader: legacy_generator_map, legacy output names)
    outputs: {output: Fur_2}
