name: clouds_1
kind: library
package: sbs://noise_clouds_1.sbs
graph: clouds_1
label: Clouds 1
category: noise
doc: Soft, large fractal clouds; a smooth multi-octave grayscale noise around 50% gray.
note: >-
  The algorithm is ours (Substance's exact one is not public). It matches the documented
  behaviour: a fractal stack of smooth ingredients (bell stamps two cells wide, octaves 1..7 of
  lattices scale x 2^d, roughness 0.55), Scale as an integer subdivision, Disorder turning the
  displacement of every ingredient. Octaves finer than a pixel are skipped. The legacy package is
  clouds_1.sbs (output Clouds). The v2 parameters (disorder speed, anisotropy, tile offset,
  non-square expansion) are not implemented [uncertain identifiers and defaults].
outputs:
  - {name: output, type: gray, doc: "The noise", aliases: [Clouds]}
params:
  - {name: scale, type: int, default: 1, min: 1, max: 32, hard_min: 1, hard_max: 256,
     doc: "Grid subdivision of the lowest octave: a higher value gives a denser noise"}
  - {name: disorder, type: float, default: 0, min: 0, max: 1,
     doc: "Turns the displacement of every ingredient by this many turns; loops at 1"}
versions:
  - id: legacy_package
    package: sbs://clouds_1.sbs
    source: >-
      code index file 16783489330 (Adobe-marked SBS loader: legacy_generator_map, legacy output names);
      grondag/Hard-Science-Old@aba48e58
      textures/procedural/scratch/PW_ConcreteWall001/PW_ConcreteWall001.sbs (format 1.1.0.15151, instance
      parameters and outputs)
    outputs: {Clouds: output}
    params:
      Disorder: disorder
