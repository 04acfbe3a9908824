name: directional_noise
kind: library
package: sbs://noise_directional_noise_1.sbs
graph: directional_noise_1
label: Directional Noise 1
category: noise
doc: A streaky noise of elongated ingredients all pointing along an angle (in turns from horizontal right).
note: >-
  The algorithm is ours (Substance's exact one is not public). It implements the documented
  parameters: three octaves (lattices scale x 2^d, weights 0.6^d) of bells elongated 8:1 and
  turned by angle plus a per-ingredient random part of up to plus or minus angle_random turns,
  with signed random amplitudes around 0.5; Disorder turns the small displacement of every
  ingredient (loops at 1). Angles turn counter-clockwise on screen. Identifiers come from the
  corpus (scale, disorder, angle, angle_random); defaults are reconstructed [uncertain]. The
  older graph name directionnal_noise is not mapped here.
outputs:
  - {name: output, type: gray, doc: "The noise"}
params:
  - {name: scale, type: int, default: 8, min: 1, max: 64, hard_min: 1, hard_max: 256,
     doc: "Grid subdivision: a higher value gives more, shorter streaks"}
  - {name: disorder, type: float, default: 0, min: 0, max: 1,
     doc: "Turns the displacement of every ingredient by this many turns; loops at 1"}
  - {name: angle, type: float, default: 0, min: 0, max: 1,
     doc: "Direction of the streaks in turns, from horizontal right"}
  - {name: angle_random, type: float, default: 0, min: 0, max: 1,
     doc: "Random variation of each streak's direction, up to plus or minus this many turns"}
