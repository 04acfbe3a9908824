name: perlin_noise_1
kind: library
package: sbs://perlin_noise_1.sbs
graph: perlin_noise_1
label: Perlin Noise 1
category: noise
doc: "A smooth, single-octave grayscale noise centred on 50% gray (legacy Perlin Noise package)."
note: >-
  The legacy graph identifier of Perlin Noise: executes the perlin_noise implementation (see its
  note). Both perlin_noise_1 and perlin_noise_2 became noise_perlin_noise.sbs:perlin_noise in
  newer libraries. Legacy package perlin_noise_1.sbs, output Noise; the parameters are assumed to
  be those of perlin_noise [uncertain].
outputs:
  - {name: Noise, type: gray, doc: "The noise", aliases: [output]}
params:
  - {name: scale, type: int, default: 32, min: 0, max: 256, hard_min: 0, hard_max: 1024,
     doc: "Grid subdivision: a higher value gives more, smaller features (integer, so the noise tiles)"}
  - {name: disorder, type: float, default: 0, min: 0, max: 1,
     doc: "Moves every ingredient on a closed loop by this many turns; loops at 1, used to animate"}
versions:
  - id: legacy_disorder
    package: sbs://perlin_noise_1.sbs
    source: >-
      code index file 72639237868 (MaterialCraft sbs_adapters.rs: adapters for old and new library
      graphs); grondag/Hard-Science-Old@1217ff8e textures/procedural/stone.sbs (1.1.0.15151)
    params:
      Disorder: disorder
