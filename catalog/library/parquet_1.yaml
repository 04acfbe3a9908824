name: parquet_1
kind: library
package: sbs://parquet_1.sbs
graph: parquet_1
label: Parquet 1
category: pattern
doc: A herringbone parquet of bevelled planks plank_ratio times longer than wide, each plank with its own brightness.
note: >-
  The evaluation is ours (the library graph is not documented or public): on a lattice of
  2 plank_ratio x Tiling plank widths per side, cell (i, j) belongs to a horizontal plank when
  (i - j) mod (2 plank_ratio) < plank_ratio and to a vertical plank otherwise, which is the
  herringbone of 1 x plank_ratio planks (period 2 plank_ratio along both axes, so it tiles);
  each plank loses gap of its width at its borders, rises over a smoothstep bevel of bevel x
  half its width and is dimmed by up to luminance_random with a draw keyed by the plank. The
  package, the output name, the herringbone layout, every parameter identifier and every
  default are [uncertain].
outputs:
  - {name: output, type: gray, doc: "The planks"}
params:
  - {name: Tiling, type: int, default: 2, min: 1, max: 16, hard_min: 1, hard_max: 64,
     doc: "Number of herringbone repeats along each side"}
  - {name: plank_ratio, type: int, default: 4, min: 1, max: 8, hard_min: 1, hard_max: 16,
     doc: "Plank length in plank widths"}
  - {name: gap, type: float, default: 0.1, min: 0, max: 0.9,
     doc: "Gap between planks as a fraction of the plank width"}
  - {name: bevel, type: float, default: 0.3, min: 0, max: 1,
     doc: "Rounded edge of every plank as a fraction of half its width (0: sharp)"}
  - {name: luminance_random, type: float, default: 0.6, min: 0, max: 1,
     doc: "Random dimming of each plank (fraction)"}
versions:
  - id: designer_ids
    package: sbs://parquet_1.sbs
    source: >-
      code index file 72639237868 (MaterialCraft sbs_adapters.rs: adapters for old and new library graphs)
    params:
      Luminance_Variation: luminance_random
