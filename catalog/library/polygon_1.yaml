name: polygon_1
kind: library
package: sbs://pattern_polygon_1.sbs
graph: polygon_1
label: Polygon 1
category: pattern
doc: A regular polygon assembled from triangular slices that can be resized and exploded apart.
note: >-
  The construction is ours, written from the documented behaviour: Sides slices, each a triangle
  with its apex at the centre and its base on one polygon edge (the first edge at the top);
  TriangleSize scales each slice's base width (x) and height (y), so only (1, 1) joins them
  exactly; Explode pushes every slice outward along its bisector by that fraction of the
  circumradius; Scale is the circumradius relative to half the image. Edges are antialiased over
  one pixel; a polygon larger than the image wraps. Sides, Explode, TriangleSize and Scale are
  the corpus identifiers; the defaults are reconstructed [uncertain], and the documented rotation,
  gradient and tiling options are not implemented (identifiers unknown).
outputs:
  - {name: output, type: gray, doc: "The polygon"}
params:
  - {name: Sides, type: int, default: 6, min: 3, max: 32, hard_min: 3, hard_max: 256,
     doc: "Number of sides (and slices)"}
  - {name: Explode, type: float, default: 0, min: 0, max: 1,
     doc: "Pushes the slices apart, as a fraction of the circumradius"}
  - {name: TriangleSize, type: float2, default: [1, 1], min: 0, max: 2,
     doc: "Width and height multipliers of every slice; (1, 1) joins them into the polygon"}
  - {name: Scale, type: float, default: 1, min: 0, max: 2,
     doc: "Size of the polygon: its circumradius relative to half the image"}
versions:
  - id: legacy_package
    package: sbs://polygon_1.sbs
    source: >-
      code index file 16783489330 (Adobe-marked SBS loader: legacy_generator_map, legacy output names)
    outputs: {Polygon: output}
