name: moisture_noise
kind: library
package: sbs://noise_moisture_noise.sbs
graph: moisture_noise
label: Moisture Noise 1
category: noise
doc: A rich, spongy noise of discs of varying hardness and size that add to or subtract from a base gray.
note: >-
  The algorithm is ours (Substance's exact one is not public). As documented: starting from 50%
  gray, four octaves (lattices scale x 2^(d+1)) of discs with random radius (0.3..0.9 cell),
  random hardness and a random signed amplitude are added; pattern_size stretches the discs,
  pattern_angle (+ a random part of up to plus or minus pattern_angle_random turns) turns them,
  global_opacity scales everything (0 gives flat gray). Disorder turns the displacement of every
  disc (loops at 1). The legacy package moisture_noise.sbs outputs Moisture_Noise; all
  identifiers but scale/disorder and all defaults are reconstructed from the documentation
  labels [uncertain].
outputs:
  - {name: output, type: gray, doc: "The noise", aliases: [Moisture_Noise]}
params:
  - {name: scale, type: int, default: 4, min: 1, max: 32, hard_min: 1, hard_max: 256,
     doc: "Grid subdivision of the coarsest octave: a higher value gives smaller, denser discs"}
  - {name: disorder, type: float, default: 0, min: 0, max: 1,
     doc: "Turns the displacement of every disc by this many turns; loops at 1"}
  - {name: pattern_size, type: float2, default: [1, 1], min: 0.1, max: 2,
     doc: "Width and height multipliers of the discs (1 is their scattering size)"}
  - {name: pattern_angle, type: float, default: 0, min: 0, max: 1,
     doc: "Direction of the (stretched) discs in turns, from horizontal right"}
  - {name: pattern_angle_random, type: float, default: 0, min: 0, max: 1,
     doc: "Random variation of each disc's angle, up to plus or minus this many turns"}
  - {name: global_opacity, type: float, default: 1, min: 0, max: 1,
     doc: "Strength of the discs: 0 leaves a flat base gray, 1 the full additions and subtractions"}
versions:
  - id: legacy_package
    package: sbs://moisture_noise.sbs
    source: >-
      code index file 16783489330 (Adobe-marked SBS loader: legacy_generator_map, legacy output names);
      grondag/Hard-Science-Old@aba48e58
      textures/procedural/scratch/PW_ConcreteWall001/PW_ConcreteWall001.sbs (format 1.1.0.15151, instance
      parameters and outputs); grondag/Hard-Science-Old@1217ff8e textures/procedural/stone.sbs
      (1.1.0.15151)
    outputs: {Moisture_Noise: output}
    params:
      Disorder: disorder
      Pattern_size_width:
        type: float
        default: 100
        ignored: "percent width of the discs; pattern_size is one float2, no per-component map"
      Pattern_size_height:
        type: float
        default: 100
        ignored: "percent height of the discs; see Pattern_size_width"
