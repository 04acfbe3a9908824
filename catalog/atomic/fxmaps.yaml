name: fxmaps
kind: atomic
filter: fxmaps
label: FX-Map
category: function
doc: Draws patterns (shapes or input images) over a quadtree of Quadrant, Switch and Iterate nodes whose parameters are function graphs.
mode: {param: colorswitch}
note: >-
  The tree (Node::fxmap) is walked depth-first from the root: a Quadrant at depth d draws its
  pattern centred at its accumulated branch offset plus its pattern offset, size patternsize x 2^-d,
  then visits its four children (top-left, top-right, bottom-left, bottom-right) one level deeper;
  a Switch follows output1 when `switch` is true, else output0; an Iterate visits output0 once
  ($number 0), then output1 numberadded times ($number 0..N-1). Dynamic parameters are compiled
  once and evaluated per element with $pos, $depth, $depthpow2 and $number. Pattern formulas,
  child placement, the per-depth opacity r^d / sum_k r^k (r = hurst, k = 0..deepest quadrant
  level) and blending follow the research reimplementation DiffMat, not Adobe documentation
  [uncertain]. Colour mode blends the four channels independently with the pattern value times
  the RGBA opacity; copy replaces within the pattern square [uncertain]. Patterns wrap around the
  borders; culling skips patterns whose centre lies outside the image [uncertain]. renderroi and
  tilingroi are kept for round trips and not applied. Image inputs inputpattern:1.. are named
  after the pixel processor's input:1.. [uncertain]. Limits: 1,048,576 iterations per Iterate and
  4,194,304 visited elements per execution; beyond them the node fails.
# its quadtree is not one node definition line (docs/constrained_decoding.md)
generate: no
inputs:
  - {name: background, type: variant, primary: true,
     doc: "Image the patterns are drawn over; unconnected: the background colour"}
  - {name: inputpattern, type: variant, doc: "Image drawn by the Image pattern with image index 0"}
  - {name: "inputpattern:1", type: variant, doc: "Image drawn by the Image pattern with image index 1"}
  - {name: "inputpattern:2", type: variant, doc: "Image drawn by the Image pattern with image index 2"}
  - {name: "inputpattern:3", type: variant, doc: "Image drawn by the Image pattern with image index 3"}
  - {name: "inputpattern:4", type: variant, doc: "Image drawn by the Image pattern with image index 4"}
  - {name: "inputpattern:5", type: variant, doc: "Image drawn by the Image pattern with image index 5"}
  - {name: "inputpattern:6", type: variant, doc: "Image drawn by the Image pattern with image index 6"}
  - {name: "inputpattern:7", type: variant, doc: "Image drawn by the Image pattern with image index 7"}
outputs:
  - {name: output, type: variant}
params:
  - {name: colorswitch, type: bool, default: true,
     doc: "Color (true) or grayscale (false) output; gray uses the first component of colours"}
  - {name: background, type: float4, default: [0, 0, 0, 0], min: 0, max: 1,
     doc: "Colour the patterns are drawn over when the background input is unconnected"}
  - {name: renderroi, type: float4, default: [0, 1, 0, 1],
     doc: "Render region (x min, x max, y min, y max); kept for round trips, not applied"}
  - {name: tilingroi, type: float4, default: [0, 1, 0, 1],
     doc: "Tile region (x min, x max, y min, y max); kept for round trips, not applied"}
  - {name: culling, type: bool, default: false,
     doc: "Skip patterns whose centre lies outside the image instead of wrapping them in"}
  - {name: hurst, type: float, default: 1, min: 0, max: 1, hard_min: 0,
     doc: "Roughness: the opacity of depth d is r^d normalised over all depths (1: equal weights)"}
  - {name: opacitymult, type: float, default: 1, min: 0, max: 1,
     doc: "Global opacity multiplied into every pattern"}
