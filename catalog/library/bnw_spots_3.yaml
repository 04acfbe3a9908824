name: bnw_spots_3
kind: library
package: sbs://bnw_spots_3.sbs
graph: bnw_spots_3
label: BnW Spots 3
category: noise
doc: "Rough black and white spots with fine grainy detail on top."
note: >-
  Follows the known structure of the node: three bands of paraboloid stamps with signed random
  amplitudes on 0.5 (our lattices: low 4 and 8 scale, mid 16 and 32 scale, high 64 and 128 scale);
  mid is add-subbed on low at 0.5, levelled to [0.136, 0.861], then high is add-subbed at 0.35.
  Stamp sizes, jitter and lattice depths are ours. Bands finer than a pixel are dropped. Legacy
  package bnw_spots_3.sbs, output BnW_Spots_3.
outputs:
  - {name: BnW_Spots_3, type: gray, doc: "The noise", aliases: [output]}
params:
  - {name: scale, type: int, default: 1, min: 1, max: 32, hard_min: 1, hard_max: 256,
     doc: "Grid subdivision: a higher value gives more, smaller features (integer, so the noise tiles)"}
  - {name: disorder, type: float, default: 0, min: 0, max: 1,
     doc: "Moves every ingredient on a closed loop by this many turns; loops at 1, used to animate"}
versions:
  - id: noise_package
    package: sbs://noise_bnw_spots_3.sbs
    source: >-
      code index file 16783489330 (Adobe-marked SBS loader: legacy_generator_map, legacy output names);
      code index file 79793595384 (JSON dump of the current Designer library: packages, ports, parameter
      ids); mit-gfx/diffmat-legacy@6868c064 diffmat/sbs/japanese_temple_parquet.sbs (dependency)
    outputs: {output: BnW_Spots_3}
  - id: legacy_disorder
    package: sbs://bnw_spots_3.sbs
    source: >-
      code index file 72639237868 (MaterialCraft sbs_adapters.rs: adapters for old and new library
      graphs); grondag/Hard-Science-Old@1217ff8e textures/procedural/Animated_Spots_3.sbs (copy of the
      graph, parameter Disorder)
    params:
      Disorder: disorder
