name: clouds_2
kind: library
package: sbs://noise_clouds_2.sbs
graph: clouds_2
label: Clouds 2
category: noise
doc: Rough, detailed fractal clouds; a multi-octave grayscale noise with creased detail around 50% gray.
note: >-
  The algorithm is ours (Substance's exact one is not public). It follows what is known of the
  node: a fractal stack of pyramid stamps (one cell radius, so each octave is a creased
  bilinear-like value noise) at octaves 2..8 of lattices scale x 2^d with roughness 0.66, then a
  contrast expansion. Scale is an integer subdivision; Disorder turns the displacement of every
  ingredient. Octaves finer than a pixel are skipped. Legacy package clouds_2.sbs (output Clouds).
outputs:
  - {name: output, type: gray, doc: "The noise", aliases: [Clouds]}
params:
  - {name: scale, type: int, default: 1, min: 1, max: 32, hard_min: 1, hard_max: 256,
     doc: "Grid subdivision of the lowest octave: a higher value gives a denser noise"}
  - {name: disorder, type: float, default: 0, min: 0, max: 1,
     doc: "Turns the displacement of every ingredient by this many turns; loops at 1"}
versions:
  - id: legacy_package
    package: sbs://clouds_2.sbs
    source: >-
      code index file 16783489330 (Adobe-marked SBS loader: legacy_generator_map, legacy output names);
      grondag/Hard-Science-Old@aba48e58
      textures/procedural/scratch/PW_ConcreteWall001/PW_ConcreteWall001.sbs (format 1.1.0.15151, instance
      parameters and outputs)
    outputs: {Clouds_2: output}
    params:
      Disorder: disorder
