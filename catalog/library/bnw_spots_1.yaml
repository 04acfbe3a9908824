name: bnw_spots_1
kind: library
package: sbs://noise_bnw_spots_1.sbs
graph: bnw_spots_1
label: BnW Spots 1
category: noise
doc: A rough black-and-white spots noise; Roughness balances large spots against fine speckles.
note: >-
  The algorithm is ours (Substance's exact one is not public). It matches the documented
  behaviour: a fractal stack of paraboloid ingredients with signed random amplitudes (octaves 2..7
  of lattices scale x 2^d, weighted by roughness^d) split into mostly black and white areas by a
  steep Levels around 0.5. Scale is an integer subdivision; Disorder turns the displacement of
  every ingredient. The legacy package bnw_spots_1.sbs outputs BnW_Spots. Identifiers of Roughness
  and its default are reconstructed from the documentation [uncertain].
outputs:
  - {name: output, type: gray, doc: "The noise", aliases: [BnW_Spots]}
params:
  - {name: scale, type: int, default: 1, min: 1, max: 32, hard_min: 1, hard_max: 256,
     doc: "Grid subdivision of the lowest octave: a higher value gives smaller, denser spots"}
  - {name: disorder, type: float, default: 0, min: 0, max: 1,
     doc: "Turns the displacement of every ingredient by this many turns; loops at 1"}
  - {name: roughness, type: float, default: 0.5, min: 0, max: 1, hard_min: 0,
     doc: "Balance of the octaves: a higher value gives rougher spot edges and more speckles"}
versions:
  - id: legacy_package
    package: sbs://bnw_spots_1.sbs
    source: >-
      code index file 16783489330 (Adobe-marked SBS loader: legacy_generator_map, legacy output names);
      grondag/Hard-Science-Old@1217ff8e textures/procedural/stone.sbs
    outputs: {BnW_Spots: output}
    params:
      Disorder: disorder
