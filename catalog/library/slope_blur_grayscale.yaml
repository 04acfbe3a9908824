name: slope_blur_grayscale
kind: library
package: sbs://slope_blur_grayscale.sbs
graph: slope_blur_grayscale
label: Slope Blur Grayscale
category: filter
doc: Smears the image along the slopes of the Effect map (like a heightmap); min eats away, max smears white.
note: >-
  As diffmat reconstructs it (library_nodes.md §3): the displacement is the backward-difference
  gradient of Effect times Intensity / Samples in atomic Warp units (Intensity / 256 x N^2 x
  delta pixels); the source is warped by it Samples times in succession (copy k warped k
  times) and the copies are combined by their mean (blur), max or min. The mode enum stores the
  Blend mode numbers of this graph version ([5, 6, 7]). Intensity 0 or no Effect passes the source
  through. Wraps at the borders.
inputs:
  - {name: Source, type: gray, primary: true, doc: "Image to blur; unconnected reads as black"}
  - {name: Effect, type: gray, doc: "Slope map: the blur follows its gradient; unconnected means no blur"}
outputs:
  - {name: Slope_Blur, type: gray, doc: "The blurred image"}
params:
  - {name: Samples, type: int, default: 8, min: 1, max: 32, hard_min: 1, hard_max: 64,
     doc: "Number of warp steps; more gives a smoother, longer-converging smear"}
  - {name: mode, type: int, enum: [max, min, blur], enum_values: [5, 6, 7], default: 7,
     doc: "How the warped copies combine: blur averages, max keeps the brightest, min the darkest"}
  - {name: Intensity, type: float, default: 10, min: 0, max: 16,
     doc: "Total smear length along the slopes (atomic Warp units); negative goes down the slope"}
versions:
  - id: shared_package
    package: sbs://slope_blur.sbs
    source: >-
      grondag/Hard-Science-Old@aba48e58
      textures/procedural/scratch/PW_ConcreteWall001/PW_ConcreteWall001.sbs (format 1.1.0.15151, instance
      parameters and outputs)
