name: fractal_sum_base
kind: library
package: sbs://noise_fractal_sum_base.sbs
graph: fractal_sum_base
label: Fractal Sum Base
category: noise
doc: A customisable fractal noise with an adjustable range (min/max level) and balance (roughness) of octaves.
note: >-
  The algorithm is ours (Substance's exact one is not public). As documented, octaves min_level..
  max_level (lattices of 2^d cells) are added, octave d weighted by roughness^(d-min) normalised
  to a sum of 1, so a higher roughness shows more of the fine octaves. Ingredients are bell
  stamps of radius 1.5 cells with random [0, 1] amplitudes; the sum is normalised to a mean of
  0.5 with its deviations tripled, then multiplied by global_opacity (0 is black, above about 1
  areas burn to white); contrast narrows a Levels window around 0.5. Octaves finer than a
  pixel are skipped. The parameter identifiers and defaults are reconstructed from the
  documentation labels [uncertain]; the legacy package fractal_sum_base.sbs outputs
  Fractal_Sum_Base.
outputs:
  - {name: output, type: gray, doc: "The noise", aliases: [Fractal_Sum_Base]}
params:
  - {name: roughness, type: float, default: 0.5, min: 0, max: 1, hard_min: 0,
     doc: "Balance of the octaves: a higher value makes the high-frequency octaves more visible"}
  - {name: min_level, type: int, default: 0, min: 0, max: 12, hard_min: 0, hard_max: 12,
     doc: "Lowest octave used (lattice of 2^level cells): higher gives a higher base frequency"}
  - {name: max_level, type: int, default: 8, min: 0, max: 12, hard_min: 0, hard_max: 12,
     doc: "Highest octave used (lattice of 2^level cells): higher adds finer detail"}
  - {name: disorder, type: float, default: 0, min: 0, max: 1,
     doc: "Turns the displacement of every ingredient by this many turns; loops at 1"}
  - {name: contrast, type: float, default: 0, min: 0, max: 1,
     doc: "Contrast of the final result: narrows the Levels window around 0.5"}
  - {name: global_opacity, type: float, default: 1, min: 0, max: 2, hard_min: 0,
     doc: "Opacity of the summed octaves; high values burn areas to white"}
versions:
  - id: legacy_package
    package: sbs://fractal_sum_base.sbs
    source: >-
      code index file 16783489330 (Adobe-marked SBS loader: legacy_generator_map, legacy output names);
      grondag/Hard-Science-Old@aba48e58
      textures/procedural/scratch/PW_ConcreteWall001/PW_ConcreteWall001.sbs (format 1.1.0.15151, instance
      parameters and outputs); grondag/Hard-Science-Old@1217ff8e textures/procedural/stone.sbs
      (1.1.0.15151); code index file 72639237868 (MaterialCraft sbs_adapters.rs: adapters for old and new
      library graphs)
    outputs: {Fractal_Sum_Base: output}
    params:
      Roughness: roughness
      MinLevel: min_level
      MaxLevel: max_level
      GlobalOpacity: global_opacity
      Disorder: disorder
