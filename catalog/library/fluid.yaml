name: fluid
kind: library
package: sbs://noise_fluid.sbs
graph: fluid
label: Fluid
category: noise
doc: "Swirling, folded flow lines like stirred paint or smoke."
note: >-
  The algorithm is ours (Substance's graph for it is not public). A value-noise fractal warped
  twice by others (q = f(p), r = f(p + a q), out = f(p + a r), a = 0.6 / scale UV). The parameters
  are reconstructed [uncertain].
outputs:
  - {name: output, type: gray, doc: "The noise"}
params:
  - {name: scale, type: int, default: 1, min: 1, max: 32, hard_min: 1, hard_max: 256,
     doc: "Grid subdivision: a higher value gives more, smaller features (integer, so the noise tiles)"}
  - {name: disorder, type: float, default: 0, min: 0, max: 1,
     doc: "Moves every ingredient on a closed loop by this many turns; loops at 1, used to animate"}
versions:
  - id: legacy_package
    package: sbs://fluid.sbs
    source: >-
      code index file 16783489330 (Adobe-marked SBS loader: legacy_generator_map, legacy output names);
      code index file 72639237868 (MaterialCraft sbs_adapters.rs: adapters for old and new library graphs)
    outputs: {Fluid: output}
    params:
      Disorder: disorder
